#!/usr/bin/env bash
# The issue-16 figures for large surveys, as whole commands: an 11.0 M-sample dive (900 lines of
# 1.7 km, 2.5 m apart, 3.8 km², 13 days at 10 Hz) through info, calibrate, process, crossovers,
# grid and run, and a campaign of 12 dives of 1,022,087 samples each through `run campaign.json`
# (each dive gridded, then the merge levels the campaign and grids the mosaic).
# Each line gives wall and CPU (user + system) seconds, the peak resident memory and the bytes a
# sample of it, beside the issue's target. The data are simulated into WORK_DIR on the first run
# (about 2 minutes of CPU and 14 GB of disk) and reused after; the products are written anew.
#
# Usage: bench_large.sh [BUILD_DIR [WORK_DIR]]   (defaults: build, BUILD_DIR/bench-work/large)
# LINES=N DIVE_LINES=M (defaults 900 and 80) make smaller surveys, to try the script.
set -euo pipefail
BUILD=${1:-build}
WORK=${2:-$BUILD/bench-work/large}
AUVMAG=$(cd "$BUILD/app/cli" && pwd)/auvmag
[[ -x $AUVMAG ]] || { echo "build the auvmag target in $BUILD" >&2; exit 2; }
command -v /usr/bin/time >/dev/null || { echo "needs /usr/bin/time (Debian's time)" >&2; exit 2; }
mkdir -p "$WORK"
WORK=$(cd "$WORK" && pwd)

# fom_of DIR: the FoM interval "START/END" the simulator wrote into DIR/truth.json.
fom_of() {
  python3 -c 'import json,sys; f=json.load(open(sys.argv[1]))["foms"][0]; print(f["start"]+"/"+f["end"])' \
    "$1/truth.json"
}

# simulate DIR ARGS...: the dive, unless DIR already holds a complete one.
simulate() {
  local dir=$1
  shift
  [[ -f $dir/truth.json ]] && return 0
  rm -rf "$dir"
  "$AUVMAG" -q simulate --preset nemosens "$@" --out "$dir" >/dev/null
}

LINES=${LINES:-900}
DIVE_LINES=${DIVE_LINES:-80}
BIG=$WORK/big$LINES
CAMP=$WORK/campaign$DIVE_LINES
simulate "$BIG" --seed 7 --lines "$LINES" --line-length 1700 --line-spacing 2.5 --tie-lines 6
for k in 01 02 03 04 05 06 07 08 09 10 11 12; do
  simulate "$CAMP/d$k" --seed "1$k" --lines "$DIVE_LINES" --line-length 1700 --tie-lines 6 \
    --start "2024-06-${k}T06:00:00Z"
done
SAMPLES=$(($(grep -vc '^#' "$BIG/log.csv") - 1))
FOM=$(fom_of "$BIG")

printf '{"survey": {"name": "bench_large"}, "logs": ["%s"], "calibration": {"foms": ["%s"]}, "outputs": {"dir": "out"}}\n' \
  "$BIG/log.csv" "$FOM" >"$WORK/project.json"
{
  printf '{"survey": {"name": "bench_large campaign"}, "defaults": {"grid": {"cell_m": 1.5}}, "dives": ['
  sep=""
  for k in 01 02 03 04 05 06 07 08 09 10 11 12; do
    printf '%s{"name": "D%s", "logs": ["%s"], "calibration": {"foms": ["%s"]}}' "$sep" "$k" \
      "$CAMP/d$k/log.csv" "$(fom_of "$CAMP/d$k")"
    sep=", "
  done
  printf '], "levelling": {"model": "constant"}, "grid": {"cell_m": 1.5}}\n'
} >"$CAMP/campaign.json"
CAMPAIGN_SAMPLES=0
for k in 01 02 03 04 05 06 07 08 09 10 11 12; do
  CAMPAIGN_SAMPLES=$((CAMPAIGN_SAMPLES + $(grep -vc '^#' "$CAMP/d$k/log.csv") - 1))
done

# measure LABEL SAMPLES TARGET COMMAND...: one line of the table (the command's output goes to
# WORK/LABEL.out; a failing command stops the benchmark).
measure() {
  local label=$1 samples=$2 target=$3
  shift 3
  local out=$WORK/${label// /_}
  /usr/bin/time -f '%e %U %S %M' -o "$out.time" "$@" >"$out.out" 2>&1 ||
    { echo "$label failed: see $out.out" >&2; exit 1; }
  read -r wall user sys peak_kB <"$out.time"
  printf '  %-26s %8.2f %8.2f %9.0f %8.0f   %s\n' "$label" "$wall" "$(echo "$user + $sys" | bc -l)" \
    "$(echo "$peak_kB / 1024" | bc -l)" "$(echo "$peak_kB * 1024 / $samples" | bc -l)" "$target"
}

echo "load: $(uptime | sed 's/.*load average/load average/')"
echo "dive: $SAMPLES samples; campaign: 12 dives, $CAMPAIGN_SAMPLES samples"
echo
printf '  %-26s %8s %8s %9s %8s   %s\n' command wall_s cpu_s peak_MB B/sample "issue's target"
measure info "$SAMPLES" "<= 60 B a sample" "$AUVMAG" info "$BIG/log.csv"
measure calibrate "$SAMPLES" "" "$AUVMAG" -q calibrate "$BIG/log.csv" --fom "$FOM" \
  --out "$WORK/params.json"
rm -rf "$WORK/process"
mkdir -p "$WORK/process"
measure process "$SAMPLES" "< 15 s wall, < 1 GB" "$AUVMAG" -q process "$BIG/log.csv" \
  --params "$WORK/params.json" --out "$WORK/process/processed.csv"
measure crossovers "$SAMPLES" "" "$AUVMAG" -q crossovers "$WORK/process/processed.csv" \
  --out "$WORK/process/crossovers.csv"
measure "grid --cell 1.5" "$SAMPLES" "< 30 s wall" "$AUVMAG" -q grid "$WORK/process/processed.csv" \
  --cell 1.5 --out "$WORK/process/anomaly.tif"
rm -rf "$WORK/out"
measure run "$SAMPLES" "< 60 s wall, < 1.5 GB" "$AUVMAG" -q run "$WORK/project.json"
rm -rf "$CAMP/out"
measure "run campaign.json" "$CAMPAIGN_SAMPLES" "< 90 s wall" "$AUVMAG" -q run "$CAMP/campaign.json" \
  --threads 2
