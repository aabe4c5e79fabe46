#!/usr/bin/env bash
# One dive of a campaign, as one task of a Slurm job array: task K runs the K-th dive of
# campaign.json (1-based, the order of its "dives") into <outputs.dir>/<dive name>/.
# submit-campaign.sh submits it with the merge after it; by hand:
#
#   sbatch --array=1-N auvmag-dive.sbatch /abs/path/campaign.json [/abs/path/auvmag]
#
# The auvmag binary is the second argument, else $AUVMAG, else `auvmag` on PATH.
# Extra options for `auvmag run` (e.g. -q) in $AUVMAG_RUN_ARGS.
#SBATCH --job-name=auvmag-dive
#SBATCH --ntasks=1
#SBATCH --output=auvmag-dive-%A_%a.out
set -euo pipefail

campaign=${1:?usage: sbatch --array=1-N auvmag-dive.sbatch CAMPAIGN.json [AUVMAG]}
auvmag=${2:-${AUVMAG:-auvmag}}
task=${SLURM_ARRAY_TASK_ID:?submit as a job array: sbatch --array=1-N}
read -r -a extra <<<"${AUVMAG_RUN_ARGS:-}"

echo "auvmag-dive: dive $task of $campaign on $(hostname) (job ${SLURM_ARRAY_JOB_ID:-?}_$task)"
exec "$auvmag" "${extra[@]}" run "$campaign" --dive "$task"
