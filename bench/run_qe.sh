#!/usr/bin/env bash
# solve-qe against its floor (one supernodal Cholesky of H on the same matrix), both solvers.
#   bench/run_qe.sh [MODEL...]      (default: square fandisk beetle)
set -euo pipefail
cd "$(dirname "$0")/.."
models=("$@"); [ $# -gt 0 ] || models=(square fandisk beetle)
make -f Makefile.pipeline build >/dev/null
echo "| model | vertices | constraints | floor: analysis / numeric s | al-cholmod s (factor / solve) | kkt-umfpack s (factor / solve) | agreement | al-cholmod / floor |"
echo "|---|---:|---:|---:|---:|---:|---:|---:|"
for m in "${models[@]}"; do
  make -s -f Makefile.pipeline MODEL="$m" OUT=bench/out "bench/out/$m/ops" >/dev/null 2>&1
  printf "| %s " "$m"
  build/bin/bench-qe-floor "bench/out/$m/ops" 3 2>/tmp/bench-qe-blas.txt
done
echo
echo "CHOLMOD's $(tail -1 /tmp/bench-qe-blas.txt)"
