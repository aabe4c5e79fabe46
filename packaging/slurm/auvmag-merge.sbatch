#!/usr/bin/env bash
# The campaign-wide steps (crossovers across all dives, levelling, the mosaic grid) on the
# products the dives wrote: submit it after the dives' array with --dependency=afterok, as
# submit-campaign.sh does. By hand:
#
#   sbatch --dependency=afterok:<array job id> auvmag-merge.sbatch /abs/path/campaign.json [/abs/path/auvmag]
#
# The auvmag binary is the second argument, else $AUVMAG, else `auvmag` on PATH.
# Extra options for `auvmag run` (e.g. -q) in $AUVMAG_RUN_ARGS.
#SBATCH --job-name=auvmag-merge
#SBATCH --ntasks=1
#SBATCH --output=auvmag-merge-%j.out
set -euo pipefail

campaign=${1:?usage: sbatch auvmag-merge.sbatch CAMPAIGN.json [AUVMAG]}
auvmag=${2:-${AUVMAG:-auvmag}}
read -r -a extra <<<"${AUVMAG_RUN_ARGS:-}"

echo "auvmag-merge: $campaign on $(hostname) (job ${SLURM_JOB_ID:-?})"
exec "$auvmag" "${extra[@]}" run "$campaign" --merge
