#!/bin/bash
# A Slurm job array over a directory of scans: task k of N classifies every N-th file from the k-th
# (pcl_terrain_classify --shard k/N) and writes results_k.jsonl; `cat results_*.jsonl` is then the
# whole batch (each file exactly once). Submit from the project root:
#
#   sbatch --array=0-7 samples/batch/classify_array.sbatch /data/scans
#
#SBATCH --job-name=pcl_terrain_classify
#SBATCH --cpus-per-task=2
#SBATCH --time=01:00:00
#SBATCH --output=classify_%A_%a.log
set -euo pipefail
input=${1:?usage: sbatch --array=0-(N-1) classify_array.sbatch INPUT_DIR [classify options]}
shift
# SLURM_ARRAY_TASK_COUNT is the number of tasks of the array (Slurm >= 18.08).
pcl_terrain_classify --json --threads "${SLURM_CPUS_PER_TASK:-1}" \
  --shard "${SLURM_ARRAY_TASK_ID}/${SLURM_ARRAY_TASK_COUNT}" "$@" "$input" > "results_${SLURM_ARRAY_TASK_ID}.jsonl"
