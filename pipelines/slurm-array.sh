#!/usr/bin/env bash
# SLURM job array: one model (or mesh file) per array task.
#   sbatch --array=0-2 pipelines/slurm-array.sh fandisk block beetle
# Extra VAR=value arguments are passed to make. Logs go to out/logs/<model>.log.
#SBATCH --job-name=specquad
#SBATCH --cpus-per-task=2
#SBATCH --mem=8G
#SBATCH --time=01:00:00
set -euo pipefail
cd "${SLURM_SUBMIT_DIR:-$(dirname "$0")/..}"
models=() vars=()
for a in "$@"; do
  if [[ $a == *=* ]]; then vars+=("$a"); else models+=("$a"); fi
done
i=${SLURM_ARRAY_TASK_ID:?run this through sbatch --array}
m=${models[$i]:?no model for array index $i}
mkdir -p out/logs
if [ -f "$m" ]; then name=$(basename "${m%.*}"); arg="INPUT=$m"; else name=$m; arg="MODEL=$m"; fi
# The build is shared: build once on the login node (make -f Makefile.pipeline build) first.
make -f Makefile.pipeline "$arg" "${vars[@]}" >"out/logs/$name.log" 2>&1
