#!/usr/bin/env bash
# Runs a campaign on a Slurm cluster: one job array of its dives (auvmag-dive.sbatch, task K
# = dive K), then the merge (auvmag-merge.sbatch) once every dive has succeeded
# (--dependency=afterok). docs/campaign.md, "Running on a cluster (Slurm)".
#
#   submit-campaign.sh [--auvmag PATH] [--partition NAME] [--logs DIR] [--max-parallel N]
#                      campaign.json [sbatch options...]
#
#   --auvmag PATH      the auvmag binary the nodes run ($AUVMAG, else `auvmag` on PATH)
#   --partition NAME   the partition of both jobs ($AUVMAG_SLURM_PARTITION)
#   --logs DIR         one log per dive (dive-<array job>_<K>.out) and the merge's
#                      (merge-<job>.out) ($AUVMAG_SLURM_LOGS, else slurm-logs/ beside
#                      campaign.json)
#   --max-parallel N   at most N dives at once (--array=1-N%N)
#   sbatch options     passed to both jobs as they are (e.g. --time=2:00:00 --mem=8G
#                      --cpus-per-task=2 --account=...)
#
# The campaign file, its logs and the products must be on a file system that the nodes
# share. Prints the two job ids as `dives=<id>` and `merge=<id>` lines; if a dive fails,
# Slurm cancels the merge (--kill-on-invalid-dep=yes) instead of leaving it pending.
set -euo pipefail

usage() {
  echo "usage:" >&2
  sed -n '6,7p' "$0" | sed 's/^#/ /' >&2
  exit 2
}

here=$(cd "$(dirname "$0")" && pwd)
auvmag=${AUVMAG:-auvmag}
partition=${AUVMAG_SLURM_PARTITION:-}
logs=${AUVMAG_SLURM_LOGS:-}
max_parallel=""
while [ $# -gt 0 ]; do
  case $1 in
  --auvmag) auvmag=${2:?--auvmag needs a path}; shift 2 ;;
  --partition) partition=${2:?--partition needs a name}; shift 2 ;;
  --logs) logs=${2:?--logs needs a folder}; shift 2 ;;
  --max-parallel) max_parallel=${2:?--max-parallel needs a number}; shift 2 ;;
  -h | --help) usage ;;
  -*) echo "submit-campaign: unknown option $1 (sbatch options go after campaign.json)" >&2; usage ;;
  *) break ;;
  esac
done
[ $# -ge 1 ] || usage
command -v sbatch >/dev/null || { echo "submit-campaign: no sbatch here: run it on a Slurm login node" >&2; exit 2; }
[ -f "$1" ] || { echo "submit-campaign: no campaign file $1" >&2; exit 2; }
# The jobs run in another working directory, perhaps on another machine: absolute paths.
campaign=$(realpath "$1")
shift
auvmag_path=$(command -v "$auvmag") || { echo "submit-campaign: no auvmag binary '$auvmag' (--auvmag or \$AUVMAG)" >&2; exit 2; }
auvmag=$(realpath "$auvmag_path")
logs=$(realpath -m "${logs:-$(dirname "$campaign")/slurm-logs}")
mkdir -p "$logs"

names=$("$auvmag" run "$campaign" --list-dives)
dives=$(printf '%s\n' "$names" | grep -c .) || true
if [ "$dives" -eq 0 ]; then
  echo "submit-campaign: $campaign lists no dives" >&2
  exit 1
fi

common=()
[ -n "$partition" ] && common+=(--partition="$partition")
array=1-$dives${max_parallel:+%$max_parallel}

# --parsable prints "<job id>" or "<job id>;<cluster>".
dives_job=$(sbatch --parsable --array="$array" --output="$logs/dive-%A_%a.out" \
  "${common[@]}" "$@" "$here/auvmag-dive.sbatch" "$campaign" "$auvmag")
dives_job=${dives_job%%;*}
merge_job=$(sbatch --parsable --dependency=afterok:"$dives_job" --kill-on-invalid-dep=yes \
  --output="$logs/merge-%j.out" "${common[@]}" "$@" "$here/auvmag-merge.sbatch" "$campaign" "$auvmag")
merge_job=${merge_job%%;*}

echo "submit-campaign: $dives dives of $campaign, logs in $logs" >&2
echo "dives=$dives_job"
echo "merge=$merge_job"
