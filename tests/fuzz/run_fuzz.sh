#!/bin/sh
# Builds a libFuzzer target in its own clang build and fuzzes it for SECONDS; fails on any
# crash, sanitizer report or timeout.
# Usage: run_fuzz.sh SRC_DIR BUILD_DIR SECONDS [TARGET]  (TARGET: fuzz_csv_reader, the default,
# or fuzz_json_inputs; its seeds are tests/fuzz/corpus or tests/fuzz/corpus_json)
set -eu
if [ $# -lt 3 ] || [ $# -gt 4 ]; then
  echo "usage: $0 SRC_DIR BUILD_DIR SECONDS [TARGET]" >&2
  exit 2
fi
src=$1
build=$2
seconds=$3
target=${4:-fuzz_csv_reader}
case $target in
  fuzz_csv_reader) seeds="$src/tests/fuzz/corpus" ;;
  fuzz_json_inputs) seeds="$src/tests/fuzz/corpus_json" ;;
  *) echo "unknown fuzz target $target" >&2; exit 2 ;;
esac

CC=clang CXX=clang++ cmake -S "$src" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DAUVMAG_CORE_ONLY=ON -DAUVMAG_FUZZ=ON >"$build.configure.log" 2>&1 ||
  { cat "$build.configure.log" >&2; exit 1; }
cmake --build "$build" --target "$target" -j2

# New inputs go to a scratch corpus; the committed seeds stay as they are.
work="$build/fuzz-corpus-$target"
mkdir -p "$work" "$build/fuzz-artifacts"
"$build/tests/fuzz/$target" -max_len=4096 -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 \
  -print_final_stats=1 -artifact_prefix="$build/fuzz-artifacts/" \
  "$work" "$seeds"
