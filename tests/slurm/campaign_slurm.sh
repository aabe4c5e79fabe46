#!/usr/bin/env bash
# slurm/campaign: a 4-dive simulated campaign through a one-node Slurm started here
# (one-node-slurm.sh) with packaging/slurm/submit-campaign.sh, then the same campaign run
# locally; every product must be the same file byte for byte (run.json: all but its times).
# Then a campaign with a broken dive: that task fails and Slurm cancels the merge.
#
#   campaign_slurm.sh AUVMAG SOURCE_DIR WORK_DIR
#
# Exits 77 (skipped) without root or without Slurm and munge (packaging/install-deps.sh).
set -euo pipefail

auvmag=$(realpath "$1")
source_dir=$(realpath "$2")
work=$3
timeout_s=${AUVMAG_SLURM_TIMEOUT_S:-600}
t0=$(date +%s)

for tool in munged mungekey slurmctld slurmd sbatch squeue scontrol sinfo python3; do
  if ! command -v "$tool" >/dev/null; then
    echo "SKIP: no $tool (Debian: slurm-wlm munge, as packaging/install-deps.sh installs)"
    exit 77
  fi
done
if [ "$(id -u)" -ne 0 ]; then
  echo "SKIP: slurmd needs root to start jobs"
  exit 77
fi

rm -rf "$work"
mkdir -p "$work/campaign"
campaign=$work/campaign/campaign.json
# The munge socket's path must fit a sockaddr_un (108 bytes): the cluster lives in /tmp.
cluster=$(mktemp -d /tmp/auvmag-slurm.XXXXXX)
cluster_up=0

dump_cluster() {
  echo "---- squeue"
  squeue -a || true
  echo "---- scontrol show job"
  scontrol show job || true
  for f in "$cluster"/log/*.log "$cluster"/munge/munged.log "$work"/slurm-logs/* "$work"/broken-logs/*; do
    [ -f "$f" ] && { echo "---- $f"; tail -n 40 "$f"; }
  done
}

finish() {
  local rc=$?
  if [ "$rc" -ne 0 ] && [ "$cluster_up" -eq 1 ]; then dump_cluster; fi
  bash "$source_dir/tests/slurm/one-node-slurm.sh" stop "$cluster" || true
  rm -rf "$cluster"
  exit "$rc"
}
trap finish EXIT

# Four short dives on four days over the same lines (so they cross each other); D03 flies
# no FoM of its own and takes D01's calibration.
for k in 1 2 3 4; do
  "$auvmag" -q simulate --preset nemosens --seed "$k" --lines 3 --line-length 200 \
    --tie-lines 1 --start "2024-05-0${k}T09:00:00Z" --out "$work/campaign/logs/D0$k" >/dev/null
done
python3 - "$work/campaign" <<'PY'
import json, pathlib, sys
root = pathlib.Path(sys.argv[1])
def fom(k):
    f = json.loads((root / f"logs/D0{k}/truth.json").read_text())["foms"][0]
    return f["start"] + "/" + f["end"]
dives = []
for k in (1, 2, 3, 4):
    dive = {"name": f"D0{k}", "logs": [f"logs/D0{k}/log.csv"],
            "calibration": {"from_dive": "D01"} if k == 3 else {"foms": [fom(k)]}}
    dives.append(dive)
campaign = {
    "survey": {"name": "slurm test campaign", "client": "auvmag tests"},
    "defaults": {"calibration": {"reference": "igrf", "strategy": "joint"},
                 "processing": {"lowpass_Hz": 0.3, "order": 3},
                 "crossovers": {"fields": ["tmi_cal", "anomaly"]},
                 "grid": {"field": "anomaly", "cell_m": 2.0}},
    "dives": dives,
    "crossovers": {"fields": ["tmi_cal", "anomaly"]},
    "levelling": {"model": "constant"},
    "grid": {"field": "anomaly_lev", "cell_m": 2.0},
    "outputs": {"dir": "products"},
}
(root / "campaign.json").write_text(json.dumps(campaign, indent=2) + "\n")
PY
bash "$source_dir/tests/slurm/one-node-slurm.sh" start "$cluster"
cluster_up=1
# shellcheck source=/dev/null
. "$cluster/env"
sinfo

job_state() {
  scontrol -o show job "$1" 2>/dev/null | grep -o 'JobState=[A-Z_]*' | cut -d= -f2 | sort |
    uniq -c | tr -s ' ' | tr '\n' ' '
}

# submit CAMPAIGN LOGS: submit-campaign.sh's two job ids into dives_job and merge_job.
submit() {
  local ids
  ids=$(bash "$source_dir/packaging/slurm/submit-campaign.sh" --auvmag "$auvmag" \
    --logs "$2" "$1" --time=15)
  echo "$ids"
  dives_job=$(sed -n 's/^dives=//p' <<<"$ids")
  merge_job=$(sed -n 's/^merge=//p' <<<"$ids")
  [ -n "$dives_job" ] && [ -n "$merge_job" ]
}

# Until the merge has ended, polled every 2 s; each change of the jobs' states is printed.
wait_merge() {
  local now seen last=""
  while true; do
    now=$(($(date +%s) - t0))
    seen="dives $dives_job [$(job_state "$dives_job")] merge $merge_job [$(job_state "$merge_job")]"
    if [ "$seen" != "$last" ]; then echo "t=${now}s $seen"; last=$seen; fi
    case $(job_state "$merge_job") in
    *COMPLETED* | *FAILED* | *CANCELLED* | *TIMEOUT* | *NODE_FAIL* | *OUT_OF_MEMORY*) return 0 ;;
    esac
    if [ "$now" -gt "$timeout_s" ]; then
      echo "FAIL: the merge job $merge_job has not ended after ${timeout_s}s"
      exit 1
    fi
    sleep 2
  done
}

submit "$campaign" "$work/slurm-logs"
wait_merge
tasks=$(scontrol -o show job "$dives_job" | grep -c 'JobState=COMPLETED') || true
merge_state=$(job_state "$merge_job")
if [ "$tasks" -ne 4 ] || [[ $merge_state != *COMPLETED* ]]; then
  echo "FAIL: $tasks of 4 dive tasks completed, merge $merge_state"
  exit 1
fi
for k in 1 2 3 4; do
  [ -s "$work/slurm-logs/dive-${dives_job}_$k.out" ] || { echo "FAIL: no log of dive $k"; exit 1; }
done
slurm_s=$(($(date +%s) - t0))

# The local run in the same place, so that the absolute paths some products hold (the logs'
# in params.json) are the same: the Slurm run's products moved aside first.
mv "$work/campaign/products" "$work/products-slurm"
"$auvmag" -q run "$campaign"

# D03 flew no FoM: its params are D01's, whichever of the two tasks ran first.
cmp "$work/products-slurm/D01/params.json" "$work/products-slurm/D03/params.json"
python3 "$source_dir/tests/slurm/same_products.py" "$work/products-slurm" "$work/campaign/products"

# A dive that fails (D02's log cut to its first line): its task FAILED with auvmag's error in its
# log, and the merge cancelled rather than pending for ever.
head -n 1 "$work/campaign/logs/D02/log.csv" >"$work/campaign/logs/empty.csv"
python3 - "$campaign" <<'PY'
import json, pathlib, sys
path = pathlib.Path(sys.argv[1])
c = json.loads(path.read_text())
c["dives"][1]["logs"] = ["logs/empty.csv"]
c["outputs"]["dir"] = "products-broken"
(path.parent / "broken.json").write_text(json.dumps(c, indent=2) + "\n")
PY
good_dives=$dives_job good_merge=$merge_job
submit "$work/campaign/broken.json" "$work/broken-logs"
wait_merge
failed=$(scontrol -o show job "$dives_job" | grep -o 'ArrayTaskId=[0-9]* .*JobState=FAILED' |
  sed 's/ArrayTaskId=\([0-9]*\).*/\1/') || true
if [ "$failed" != 2 ] || [[ $(job_state "$merge_job") != *CANCELLED* ]]; then
  echo "FAIL: with D02 broken, failed tasks '$failed' (not 2), merge $(job_state "$merge_job")"
  exit 1
fi
grep -H "error" "$work/broken-logs/dive-${dives_job}_2.out"

echo "slurm/campaign: dives job $good_dives (4 tasks COMPLETED), merge job $good_merge" \
  "COMPLETED, through Slurm at ${slurm_s}s; with a broken dive, task 2 of $dives_job FAILED and" \
  "merge $merge_job CANCELLED; whole test $(($(date +%s) - t0))s"
