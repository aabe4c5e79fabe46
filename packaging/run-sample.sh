#!/usr/bin/env bash
# The main job on the bundled sample dive (resources/sample): what the README's first command
# runs after building. Usage: packaging/run-sample.sh [BUILD_DIR]
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-$here/build}
auvmag=$build/app/cli/auvmag
sample=$here/resources/sample

echo "== auvmag info (two streams: magnetometer 10 Hz, navigation 5 Hz)"
"$auvmag" info "$sample/mag.csv" "$sample/nav.csv"
echo
echo "== auvmag igrf at the survey's centre, 30 m deep, at the start of the dive"
echo "   north east down total (nT)"
"$auvmag" igrf 43.0505 5.9518 -30 2024-05-01T09:00:00Z
