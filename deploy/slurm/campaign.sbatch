#!/usr/bin/env bash
# A polar campaign (sas campaign, idl/polar_campaign.proto) on a Slurm cluster as a job array,
# one array task per campaign chunk (every loading's survey chunks under one index). The plan's
# directory and the hydrodynamic cache ($SAS_CACHE_DIR) must be on a file system every node
# sees, at the same path.
#
#   sas campaign plan --campaign config/campaigns/c11_sea_states.pbtxt --out /shared/c11
#   n=$(( $(sas campaign plan --campaign ... --out /shared/c11 --json | jq .chunks) - 1 ))
#   job=$(sbatch --parsable --array=0-$n deploy/slurm/campaign.sbatch /shared/c11/campaign.json)
#   sbatch --dependency=afterok:$job --wrap \
#       "sas campaign merge --manifest /shared/c11/campaign.json --out /shared/c11_sea_states.pb"
#
# A task that is cancelled, preempted or times out gets SIGTERM first: sas stops after the runs in
# progress, keeps them, and the requeued task continues its chunk. A task whose chunk is already
# complete does nothing, so running the array again (or a second array for the chunks that
# failed) is safe.
#SBATCH --job-name=sas-campaign
#SBATCH --cpus-per-task=2
#SBATCH --time=04:00:00
#SBATCH --requeue
#SBATCH --open-mode=append
#SBATCH --output=sas-campaign-%A_%a.log
set -euo pipefail

manifest=${1:?usage: sbatch --array=0-<chunks-1> campaign.sbatch CAMPAIGN.json [SAS_BINARY]}
sas=${2:-${SAS:-sas}}
: "${SLURM_ARRAY_TASK_ID:?run this script as a job array (sbatch --array=...)}"

exec "$sas" campaign run --manifest "$manifest" --index "$SLURM_ARRAY_TASK_ID" \
  --threads "${SLURM_CPUS_PER_TASK:-0}"
