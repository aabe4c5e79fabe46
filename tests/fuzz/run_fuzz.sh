#!/bin/sh
# Builds fuzz_csv_reader in its own clang build and fuzzes it for SECONDS; fails on any crash,
# sanitizer report or timeout. Usage: run_fuzz.sh SRC_DIR BUILD_DIR SECONDS
set -eu
if [ $# -ne 3 ]; then
  echo "usage: $0 SRC_DIR BUILD_DIR SECONDS" >&2
  exit 2
fi
src=$1
build=$2
seconds=$3

CC=clang CXX=clang++ cmake -S "$src" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DAUVMAG_CORE_ONLY=ON -DAUVMAG_FUZZ=ON >"$build.configure.log" 2>&1 ||
  { cat "$build.configure.log" >&2; exit 1; }
cmake --build "$build" --target fuzz_csv_reader -j2

# New inputs go to a scratch corpus; the committed seeds stay as they are.
work="$build/fuzz-corpus"
mkdir -p "$work" "$build/fuzz-artifacts"
"$build/tests/fuzz/fuzz_csv_reader" -max_len=4096 -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 \
  -print_final_stats=1 -artifact_prefix="$build/fuzz-artifacts/" \
  "$work" "$src/tests/fuzz/corpus"
