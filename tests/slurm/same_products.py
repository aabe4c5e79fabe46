"""Whether two product folders of one campaign hold the same files, byte for byte.

    same_products.py A B

Every run.json (a dive's, the merge's) is compared without its start and finish times, the
only content that differs between two runs of the same inputs. Exits 1 naming each
difference; 0 when none, after printing how many files were compared.
"""

import json
import pathlib
import sys

TIMES = {"started_utc", "finished_utc"}
# What a 4-dive campaign must hold: the comparison of two empty or partial trees proves
# nothing.
REQUIRED = [f"D0{k}/{name}" for k in (1, 2, 3, 4)
            for name in ("run.json", "params.json", "processed.csv")] + [
    "campaign/run.json", "campaign/processed.csv", "campaign/crossovers.csv",
    "campaign/crossovers_summary.json", "campaign/mosaic.tif"]


def without_times(value):
    if isinstance(value, dict):
        return {k: without_times(v) for k, v in value.items() if k not in TIMES}
    if isinstance(value, list):
        return [without_times(v) for v in value]
    return value


def files(root):
    return sorted(str(p.relative_to(root)) for p in root.rglob("*") if p.is_file())


def main():
    a, b = pathlib.Path(sys.argv[1]), pathlib.Path(sys.argv[2])
    names_a, names_b = files(a), files(b)
    problems = [f"missing from {a}: {n}" for n in REQUIRED if n not in names_a]
    problems += [f"only in {a}: {n}" for n in sorted(set(names_a) - set(names_b))]
    problems += [f"only in {b}: {n}" for n in sorted(set(names_b) - set(names_a))]
    same = 0
    for name in sorted(set(names_a) & set(names_b)):
        fa, fb = a / name, b / name
        if fa.name == "run.json":
            ja, jb = (json.loads(f.read_text()) for f in (fa, fb))
            if ja.get("status") != "complete":
                problems.append(f"{fa}: status {ja.get('status')!r}, not 'complete'")
            equal = without_times(ja) == without_times(jb)
        else:
            equal = fa.read_bytes() == fb.read_bytes()
        if equal:
            same += 1
        else:
            problems.append(f"differ: {name}")
    for p in problems:
        print(p)
    print(f"{same} of {len(names_a)} product files identical")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
