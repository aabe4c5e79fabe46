#!/usr/bin/env bash
# Start-up of the command line and a whole `auvmag calibrate` against the whole scipy script
# (tests/core/calibration/reference_fit.py, Debian's python3-scipy) on the same samples.
#  - the shared libraries each program loads (ldd);
#  - `auvmag --version` (the front alone), `auvmag igrf` (the front, then auvmag-core), and a
#    program that loads GDAL and Qt as the single `auvmag` did (auvmag-report --version);
#  - the nemosens preset's dive (36,534 rows at 10 Hz, with f_ref) calibrated on its figure-8
#    (2,095 samples) against f_ref: `auvmag -q calibrate` (read the log, fit, write params.json)
#    against `python3 reference_fit.py` on those samples (interpreter, imports, CSV read, fit);
#  - where auvmag's time goes: the same command on a log of the figure-8's rows alone (start-up,
#    fit, FoM quality and params.json, hardly any read), and with --out /dev/null (no fsync of
#    params.json and its folder).
# Times are the mean of a batch of runs, wall clock and CPU (user + system), each the best of
# BATCHES batches (on a shared machine the best batch is the least disturbed, and CPU time
# hardly depends on the load). OLD=path/to/an/older/auvmag adds its
# figures beside; PYTHON=... names the interpreter with scipy (default /usr/bin/python3).
#
# Usage: bench_startup.sh [BUILD_DIR [RUNS_PER_BATCH [BATCHES]]]   (defaults: build 100 5)
set -euo pipefail
BUILD=${1:-build}
RUNS=${2:-100}
BATCHES=${3:-5}
HERE=$(cd "$(dirname "$0")" && pwd)
CLI=$BUILD/app/cli
AUVMAG=$CLI/auvmag
PEER=$HERE/../core/calibration/reference_fit.py
WORK=$BUILD/bench-work/startup
# Debian's interpreter, which python3-scipy installs into (as bench_calibration_fit).
PYTHON=${PYTHON:-/usr/bin/python3}
[[ -x $AUVMAG && -x $CLI/auvmag-core ]] || { echo "build the auvmag target in $BUILD" >&2; exit 2; }
"$PYTHON" -c 'import scipy' 2>/dev/null || { echo "no scipy for $PYTHON (python3-scipy)" >&2; exit 2; }
mkdir -p "$WORK"

# children_cpu_s: user + system CPU seconds of this shell's finished children (bash `times`,
# redirected rather than piped: a pipe would run it in a subshell without those children).
children_cpu_s() {
  times >"$WORK/times"
  tail -1 "$WORK/times" | sed 's/m/*60+/g; s/s//g; s/ /+/' | bc -l
}

# best_ms RUNS BATCHES COMMAND...: "WALL CPU", the mean wall and CPU (user + system) time of
# COMMAND in milliseconds, each the best of the batches.
best_ms() {
  local runs=$1 batches=$2 wall="" cpu="" b i t0 t1 c0 c1 w c
  shift 2
  for ((b = 0; b < batches; ++b)); do
    children_cpu_s >"$WORK/cpu"
    c0=$(<"$WORK/cpu")
    t0=$(date +%s%N)
    for ((i = 0; i < runs; ++i)); do "$@" >/dev/null 2>&1; done
    t1=$(date +%s%N)
    children_cpu_s >"$WORK/cpu"
    c1=$(<"$WORK/cpu")
    w=$(echo "($t1 - $t0) / $runs / 1000000" | bc -l)
    c=$(echo "($c1 - $c0) * 1000 / $runs" | bc -l)
    if [[ -z $wall ]] || (($(echo "$w < $wall" | bc -l))); then wall=$w; fi
    if [[ -z $cpu ]] || (($(echo "$c < $cpu" | bc -l))); then cpu=$c; fi
  done
  printf '%.2f %.2f' "$wall" "$cpu"
}

# row LABEL "WALL CPU": one line of the table.
row() {
  local times=($2)
  printf '  %-46s %9s %9s\n' "$1" "${times[0]}" "${times[1]}"
}

# ratio "WALL CPU" "WALL CPU": how many times the first the second takes.
ratio() {
  local a=($1) b=($2)
  printf '%.1fx wall, %.1fx CPU' "$(echo "${a[0]} / ${b[0]}" | bc -l)" \
    "$(echo "${a[1]} / ${b[1]}" | bc -l)"
}

echo "load: $(uptime | sed 's/.*load average/load average/')"
echo
echo "libraries loaded (ldd):"
for p in auvmag auvmag-core auvmag-maps auvmag-report; do
  printf '  %-14s %3d\n' "$p" "$(ldd "$CLI/$p" | wc -l)"
done
[[ -n ${OLD:-} ]] && printf '  %-14s %3d\n' "OLD auvmag" "$(ldd "$OLD" | wc -l)"

echo
echo "start-up, ms per run:                             wall       CPU"
front=$(best_ms "$RUNS" "$BATCHES" "$AUVMAG" --version)
igrf=$(best_ms "$RUNS" "$BATCHES" "$AUVMAG" igrf 43.05 5.95 -60 2024-05-01)
heavy=$(best_ms "$((RUNS / 4))" "$BATCHES" "$CLI/auvmag-report" --version)
row "auvmag --version (the front)" "$front"
row "auvmag igrf (front + auvmag-core)" "$igrf"
row "auvmag-report --version (loads GDAL and Qt)" "$heavy"
if [[ -n ${OLD:-} ]]; then
  old=$(best_ms "$((RUNS / 4))" "$BATCHES" "$OLD" --version)
  row "OLD auvmag --version" "$old"
  echo "  the front against OLD: $(ratio "$old" "$front")"
fi

DIVE=$WORK/nemosens
if [[ ! -f $DIVE/fom_rows.csv ]]; then
  "$AUVMAG" -q simulate --preset nemosens --seed 7 --f-ref --out "$DIVE" >/dev/null
  # The figure-8's rows, as the peer reads them (mag_x,mag_y,mag_z,f_ref) and as a log.
  "$PYTHON" - "$DIVE" <<'EOF'
import csv, json, sys
dive = sys.argv[1]
fom = json.load(open(f"{dive}/truth.json"))["foms"][0]
with open(f"{dive}/log.csv") as f, open(f"{dive}/samples.csv", "w") as out, \
        open(f"{dive}/fom_rows.csv", "w") as rows_out:
    lines = [line for line in f if not line.startswith("#")]
    out.write("mag_x,mag_y,mag_z,f_ref\n")
    rows_out.write(lines[0])
    for line, r in zip(lines[1:], csv.DictReader(lines)):
        if fom["start"] <= r["time"] <= fom["end"]:
            out.write(f'{r["mag_x"]},{r["mag_y"]},{r["mag_z"]},{r["f_ref"]}\n')
            rows_out.write(line)
with open(f"{dive}/fom.txt", "w") as out:
    out.write(f'{fom["start"]}/{fom["end"]}\n')
EOF
fi
FOM=$(cat "$DIVE/fom.txt")
ROWS=$(($(grep -vc '^#' "$DIVE/log.csv") - 1))
SAMPLES=$(($(wc -l <"$DIVE/samples.csv") - 1))
calibrate=(-q calibrate "$DIVE/log.csv" --fom "$FOM" --reference column --out "$DIVE/params.json")
"$AUVMAG" "${calibrate[@]}" >/dev/null
CAL_RUNS=$(((RUNS + 9) / 10))
ours=$(best_ms "$CAL_RUNS" "$BATCHES" "$AUVMAG" "${calibrate[@]}")
rows_only=$(best_ms "$CAL_RUNS" "$BATCHES" "$AUVMAG" -q calibrate "$DIVE/fom_rows.csv" --fom "$FOM" \
  --reference column --out "$DIVE/params_fom_rows.json")
no_sync=$(best_ms "$CAL_RUNS" "$BATCHES" "$AUVMAG" -q calibrate "$DIVE/log.csv" --fom "$FOM" \
  --reference column --out /dev/null)
peer=$(best_ms 2 "$BATCHES" "$PYTHON" "$PEER" "$DIVE/samples.csv")
echo
echo "calibrate, $ROWS-row log, $SAMPLES-sample FoM, whole commands, ms:"
row "auvmag -q calibrate --reference column" "$ours"
row "python3 reference_fit.py (scipy)" "$peer"
echo "  auvmag against the scipy script: $(ratio "$peer" "$ours")"
row "  the same on the figure-8's rows alone" "$rows_only"
row "  the same with --out /dev/null (no fsync)" "$no_sync"
if [[ -n ${OLD:-} ]]; then
  old_cal=$(best_ms "$CAL_RUNS" "$BATCHES" "$OLD" "${calibrate[@]}")
  row "OLD auvmag -q calibrate" "$old_cal"
  echo "  OLD against the scipy script: $(ratio "$peer" "$old_cal")"
fi
