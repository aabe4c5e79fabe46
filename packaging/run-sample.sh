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

echo
echo "== auvmag simulate: the nemosens survey with known truth (figure-8 FoM, 10 Hz)"
work=$build/sample-run
rm -rf "$work"
"$auvmag" -q simulate --preset nemosens --seed 1 --out "$work/nemosens"
echo
echo "== auvmag fom detect: candidate manoeuvres found in the whole dive"
"$auvmag" -q fom detect "$work/nemosens/log.csv" --json "$work/nemosens/fom_candidates.json"

# The project names the figure-8 the simulator flew (truth.json) and every product. Targets:
# 20 × the analytic signal's robust noise, so that the 20 m line spacing's aliasing between
# lines is not picked; 20 m of samples about each pick, as the lines are 20 m apart.
fom=$(python3 -c 'import json,sys; f=json.load(open(sys.argv[1]))["foms"][0]; print(f["start"] + "/" + f["end"])' \
  "$work/nemosens/truth.json")
# The descent from the manoeuvre to the survey altitude, in Unix seconds: masked by the cleaning.
descent=$(python3 -c 'import json,sys,datetime
t=json.load(open(sys.argv[1]))
unix=lambda s: datetime.datetime.fromisoformat(s.replace("Z","+00:00")).timestamp()
print("%.3f, \"end_s\": %.3f" % (unix(t["foms"][0]["end"]), unix(t["lines"][0]["start"]["time"])))' \
  "$work/nemosens/truth.json")
# The wreck and the objects the simulator buried, as a client's list of known targets.
python3 -c 'import csv,json,sys
rows=[d for d in json.load(open(sys.argv[1]))["dipoles"] if d["kind"] != "cable"]
w=csv.writer(open(sys.argv[2], "w", newline=""))
w.writerow(["name", "lat", "lon"])
for d in rows: w.writerow([d["name"], "%.7f" % d["lat_deg"], "%.7f" % d["lon_deg"]])' \
  "$work/nemosens/truth.json" "$work/known_targets.csv"
cat > "$work/project.json" <<JSON
{
  "survey": {"name": "nemosens simulated survey", "client": "auvmag sample",
             "vehicle": "NemoSens (simulated)", "sensor": "3-axis fluxgate (simulated)"},
  "logs": ["nemosens/log.csv"],
  "targets": "known_targets.csv",
  "calibration": {"foms": ["$fom"], "reference": "igrf", "strategy": "joint"},
  "processing": {"lowpass_Hz": 0.3, "order": 3},
  "cleaning": {
    "despike": [{"channel": "tmi_cal", "threshold_nT": 8, "width_samples": 3, "action": "interpolate"}],
    "masks": [{"kind": "time", "reason": "descent to the survey altitude", "start_s": $descent}],
    "lag": {"mode": "estimate", "search_s": 2}
  },
  "crossovers": {"fields": ["tmi_raw", "tmi_cal", "tmi_filt", "anomaly"]},
  "levelling": {"model": "constant"},
  "grid": {"field": "anomaly_lev", "cell_m": 1.5, "method": "natural-neighbour"},
  "target_detection": {"noise_factor": 20, "sample_radius_m": 20, "min_separation_m": 8},
  "outputs": {"dir": "out"}
}
JSON
echo
echo "== auvmag run: calibrate, process, level, crossovers, grid, targets, GeoTIFF, GeoPackage and targets.csv ($work/project.json)"
"$auvmag" -q run "$work/project.json"
echo
echo "== auvmag report: the client QA report of the same project ($work/out/report.pdf)"
"$auvmag" -q report "$work/project.json" --out "$work/out/report.pdf"

# A campaign: three dives of one plan flown on three days (each dive's tie lines cross the
# others' lines), D03 calibrated on D01's FoM; every dive in parallel, then the merge.
echo
echo "== auvmag run on a campaign of three dives ($work/campaign/campaign.json)"
dives=""
for k in 1 2 3; do
  "$auvmag" -q simulate --preset nemosens --seed $((40 + k)) --lines 6 --line-length 300 \
    --tie-lines 2 --start "2024-05-0$((1 + k))T09:00:00Z" --out "$work/campaign/d0$k" >/dev/null
  fom=$(python3 -c 'import json,sys; f=json.load(open(sys.argv[1]))["foms"][0]; print(f["start"] + "/" + f["end"])' \
    "$work/campaign/d0$k/truth.json")
  calibration="{\"foms\": [\"$fom\"]}"
  [ "$k" = 3 ] && calibration='{"from_dive": "D01"}'
  dives="$dives${dives:+,
    }{\"name\": \"D0$k\", \"logs\": [\"d0$k/log.csv\"], \"calibration\": $calibration}"
done
cat > "$work/campaign/campaign.json" <<JSON
{
  "survey": {"name": "nemosens simulated campaign", "client": "auvmag sample"},
  "defaults": {"grid": {"cell_m": 1.5}},
  "dives": [
    $dives
  ],
  "levelling": {"model": "constant"},
  "grid": {"cell_m": 1.5},
  "outputs": {"dir": "out"}
}
JSON
"$auvmag" -q run "$work/campaign/campaign.json"
