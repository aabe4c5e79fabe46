#!/usr/bin/env bash
# auvmag crossovers against GMT's x2sys_cross (the reference tool of marine crossover analysis)
# on the benchmark survey of bench_survey.hpp: LINES east-west lines of 1 km, 10 m apart,
# crossed by 20 tie lines, 10 Hz at 1.5 m/s. Both tools get the same samples: processed.csv
# for auvmag, one "time x y z" file per profile (UTM zone 31 metres, Cartesian) for GMT.
# Prints both times, their ratio, and how the crossings found compare (count, position, times,
# values). x2sys_cross examines every pair of tracks, so it is slow: pass fewer lines to run it
# on a smaller survey (auvmag is then timed on both sizes).
#
# Usage: bench_vs_x2sys.sh [BUILD_DIR [GMT_LINES [LINES]]]   (defaults: /work/build-xo 100 100)
set -euo pipefail
BUILD=${1:-/work/build-xo}
GMT_LINES=${2:-100}
LINES=${3:-100}
GEN=$BUILD/tests/core/crossovers/bench_crossovers_write_survey
AUVMAG=$BUILD/app/cli/auvmag
WORK=$BUILD/bench-work/x2sys
command -v gmt >/dev/null || { echo "gmt not found (apt-get install gmt)" >&2; exit 2; }
[[ -x $GEN && -x $AUVMAG ]] || { echo "build bench_crossovers_write_survey and auvmag in $BUILD" >&2; exit 2; }
mkdir -p "$WORK"

now() { date +%s.%N; }

run_auvmag() {  # DIR -> seconds
  local dir=$1 t0 t1
  t0=$(now)
  "$AUVMAG" -q crossovers "$dir/processed.csv" --field anomaly --out "$dir/auvmag.csv" \
    --summary "$dir/auvmag.json" >"$dir/auvmag.txt"
  t1=$(now)
  echo "$t1 - $t0" | bc -l
}

make_survey() {  # LINES -> DIR
  local dir=$WORK/lines$1
  [[ -f $dir/processed.csv ]] || "$GEN" "$dir" "$1" 20 >/dev/null
  echo "$dir"
}

FULL=$(make_survey "$LINES")
echo "survey: $LINES lines x 1 km + 20 tie lines, $(($(wc -l <"$FULL/processed.csv") - 1)) samples"
T_AUV_FULL=$(run_auvmag "$FULL")
N_AUV_FULL=$(($(wc -l <"$FULL/auvmag.csv") - 1))
printf 'auvmag crossovers (%d lines): %8.3f s, %d crossings (read + find + write)\n' \
  "$LINES" "$T_AUV_FULL" "$N_AUV_FULL"

GDIR=$(make_survey "$GMT_LINES")
T_AUV_G=$(run_auvmag "$GDIR")
N_AUV_G=$(($(wc -l <"$GDIR/auvmag.csv") - 1))

export X2SYS_HOME=$GDIR/x2sys_home
rm -rf "$X2SYS_HOME" && mkdir -p "$X2SYS_HOME"
cat >"$GDIR/auvxo.fmt" <<'FMT'
# auvmag crossover benchmark tracks: time (s), UTM x y (m), field z (nT)
#ASCII
#name	intype	NaN-proxy?	NaN-proxy	scale	offset	oformat
time	a	N	0	1	0	%.3f
x	a	N	0	1	0	%.4f
y	a	N	0	1	0	%.4f
z	a	N	0	1	0	%.6f
FMT
REGION=$(cat "$GDIR"/tracks/*.xo | gmt info -C -o1,2,3,4 | awk '{printf "%d/%d/%d/%d", $1-10, $2+10, $3-10, $4+10}')
gmt x2sys_init AUVXO -D"$GDIR/auvxo.fmt" -Exo -Cc -Ndc -Nsc -R"$REGION" -I100/100 -F 2>/dev/null
cd "$GDIR/tracks"
t0=$(now)
gmt x2sys_cross $(ls *.xo | sort -V) -TAUVXO -Qe -Il --FORMAT_CLOCK_OUT=hh:mm:ss.xxx \
  >"$GDIR/x2sys.txt"
t1=$(now)
T_GMT=$(echo "$t1 - $t0" | bc -l)
N_GMT=$(grep -vc '^[#>]' "$GDIR/x2sys.txt" || true)
printf 'gmt x2sys_cross   (%d lines): %8.3f s, %d crossings\n' "$GMT_LINES" "$T_GMT" "$N_GMT"
printf 'auvmag crossovers (%d lines): %8.3f s, %d crossings\n' "$GMT_LINES" "$T_AUV_G" "$N_AUV_G"
printf 'ratio x2sys_cross / auvmag on the same survey: %.0fx\n' "$(echo "$T_GMT / $T_AUV_G" | bc -l)"

# auvmag's positions in the same plane as GMT's, by GMT's own UTM projection (easting with
# the 500 km false easting, northing from the equator).
tail -n +2 "$GDIR/auvmag.csv" | awk -F, '{print $6, $5}' |
  gmt mapproject -Ju31/1:1 -F -C --FORMAT_FLOAT_OUT=%.4f >"$GDIR/auvmag_xy.txt"

python3 - "$GDIR" <<'PY'
import csv, math, sys
from datetime import datetime, timezone
d = sys.argv[1]
t0 = datetime(2024, 5, 1, 9, tzinfo=timezone.utc).timestamp()
def secs(iso):
    return datetime.fromisoformat(iso.replace("Z", "+00:00")).timestamp() - t0
def gmt_secs(iso):
    return datetime.fromisoformat(iso + "+00:00").timestamp()
xy = [tuple(map(float, l.split())) for l in open(f"{d}/auvmag_xy.txt")]
ours = {}
with open(f"{d}/auvmag.csv") as f:
    for row, (x, y) in zip(csv.DictReader(f), xy):
        key = (row["line_a"], row["line_b"])
        ours.setdefault(key, []).append(dict(x=x, y=y, ta=secs(row["time_a"]),
            tb=secs(row["time_b"]), va=float(row["value_a"]), vb=float(row["value_b"])))
gmt, pair = [], None
for line in open(f"{d}/x2sys.txt"):
    if line.startswith("#"): continue
    if line.startswith(">"):
        p = line.split(); pair = (p[1], p[3]); continue
    c = line.split()
    zx, zm = float(c[10]), float(c[11])
    gmt.append(dict(pair=pair, x=float(c[0]), y=float(c[1]), t1=gmt_secs(c[2]), t2=gmt_secs(c[3]),
                    v1=zm + zx / 2, v2=zm - zx / 2))
dpos = dt = dv = 0.0
unmatched = 0
used = set()
for g in gmt:
    a, b = g["pair"]
    flip = (a, b) not in ours
    cands = ours.get((b, a) if flip else (a, b), [])
    if not cands:
        unmatched += 1; continue
    k, o = min(enumerate(cands), key=lambda kc: math.hypot(kc[1]["x"] - g["x"], kc[1]["y"] - g["y"]))
    used.add((g["pair"], k))
    ta, tb, va, vb = (o["tb"], o["ta"], o["vb"], o["va"]) if flip else (o["ta"], o["tb"], o["va"], o["vb"])
    dpos = max(dpos, math.hypot(o["x"] - g["x"], o["y"] - g["y"]))
    dt = max(dt, abs(ta - g["t1"]), abs(tb - g["t2"]))
    dv = max(dv, abs(va - g["v1"]), abs(vb - g["v2"]))
n_ours = sum(len(v) for v in ours.values())
print(f"crossings: auvmag {n_ours}, x2sys_cross {len(gmt)}, x2sys crossings without an auvmag "
      f"match {unmatched}, matched once each {len(used) == len(gmt)}")
print(f"largest differences over matched crossings: position {dpos * 1000:.2f} mm, "
      f"time {dt * 1000:.2f} ms (x2sys prints ms), value {dv:.2e} nT")
PY
