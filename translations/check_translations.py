#!/usr/bin/env python3
"""translations/fr_complete: the committed .ts file must be complete and current.

Runs lupdate over today's sources into a copy of the committed file and fails when any message
is untranslated (type="unfinished"), vanished or obsolete, or is in the sources but not in the
committed file. It also checks every translation keeps the source's %1..%99 and %n
placeholders, its accelerator (&) and, for %n messages, has one form per plural of the
language.

Usage: check_translations.py --lupdate LUPDATE --ts FILE.ts --work DIR SOURCE_DIR...
"""
import argparse
import re
import shutil
import subprocess
import sys
import xml.etree.ElementTree as ET
from pathlib import Path

PLURAL_FORMS = {"fr": 2, "de": 2, "es": 2, "it": 2, "pt": 2}
PLACEHOLDER = re.compile(r"%(?:n|L?[1-9][0-9]?)")
ACCELERATOR = re.compile(r"&(?!&)(?=\S)")


def messages(ts_path):
    """(context, source, comment) -> <message> element, and the file's language."""
    root = ET.parse(ts_path).getroot()
    found = {}
    for context in root.findall("context"):
        name = context.findtext("name")
        for message in context.findall("message"):
            key = (name, message.findtext("source"), message.findtext("comment") or "")
            found[key] = message
    return found, (root.get("language") or "").split("_")[0]


def describe(key):
    context, source, comment = key
    return f"[{context}] {source!r}" + (f" ({comment})" if comment else "")


def problems_of(key, message, plural_forms):
    translation = message.find("translation")
    kind = translation.get("type")
    if kind in ("unfinished", "vanished", "obsolete"):
        return [f"{kind}: {describe(key)}"]
    source = key[1]
    if message.get("numerus") == "yes":
        forms = [f.text or "" for f in translation.findall("numerusform")]
        if len(forms) != plural_forms:
            return [f"{len(forms)} plural forms instead of {plural_forms}: {describe(key)}"]
    else:
        forms = [translation.text or ""]
    found = []
    for form in forms:
        if not form.strip():
            found.append(f"empty translation: {describe(key)}")
        elif sorted(PLACEHOLDER.findall(form)) != sorted(PLACEHOLDER.findall(source)):
            found.append(f"placeholders differ in {form!r}: {describe(key)}")
        elif bool(ACCELERATOR.search(source)) != (len(ACCELERATOR.findall(form)) == 1):
            found.append(f"accelerator (&) lost or doubled in {form!r}: {describe(key)}")
    return found


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--lupdate", required=True)
    parser.add_argument("--ts", required=True, type=Path)
    parser.add_argument("--work", required=True, type=Path)
    parser.add_argument("sources", nargs="+")
    args = parser.parse_args()

    committed, language = messages(args.ts)
    plural_forms = PLURAL_FORMS.get(language, 2)
    problems = []
    for key, message in committed.items():
        problems += problems_of(key, message, plural_forms)

    args.work.mkdir(parents=True, exist_ok=True)
    current_ts = args.work / args.ts.name
    shutil.copyfile(args.ts, current_ts)
    run = subprocess.run([args.lupdate, "-silent", "-locations", "none", *args.sources,
                          "-ts", str(current_ts)], capture_output=True, text=True)
    if run.returncode != 0:
        print(run.stdout, run.stderr, sep="\n")
        sys.exit(f"lupdate failed ({run.returncode})")
    current, _ = messages(current_ts)
    for key in sorted(set(current) - set(committed), key=describe):
        problems.append(f"new in the sources: {describe(key)}")
    for key, message in current.items():
        kind = message.find("translation").get("type")
        if key in committed and kind in ("vanished", "obsolete"):
            problems.append(f"no longer in the sources: {describe(key)}")

    print(f"{args.ts.name}: {len(committed)} messages committed, {len(current)} in lupdate's copy "
          f"({current_ts})")
    if problems:
        print(f"{len(problems)} problem(s):")
        for p in problems:
            print("  " + p)
        print("Refresh with (from the source folder):\n  lupdate -locations relative -no-obsolete "
              "app/workstation widgets -ts translations/auvmag_fr.ts\nthen translate the new "
              "entries (linguist translations/auvmag_fr.ts).")
        sys.exit(1)
    print("complete and current")


if __name__ == "__main__":
    main()
