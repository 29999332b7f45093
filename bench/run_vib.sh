#!/usr/bin/env bash
# enhance-vibration's ten iterations on each example's own qe state, with exact Gauss-Newton steps
# (--step-tolerance 0: one CHOLMOD factorisation per step, as the paper) and with the default
# inexact steps (conjugate gradients on the last factorisation), best of REPEATS runs each.
#   bench/run_vib.sh [MODEL...]      (default: disk square fandisk block beetle)
#   REPEATS=3 bench/run_vib.sh
set -euo pipefail
cd "$(dirname "$0")/.."
models=("$@"); [ $# -gt 0 ] || models=(disk square fandisk block beetle)
repeats=${REPEATS:-2}
make -f Makefile.pipeline build >/dev/null
echo "| model | vertices | steps | total s | analysis s | factorisations (s) | CG iterations (s) | factor nonzeros | E start -> end | amplitude ratio p05 before -> after | peak MiB |"
echo "|---|---:|---|---:|---:|---:|---:|---:|---|---|---:|"
for m in "${models[@]}"; do
  make -s -f Makefile.pipeline MODEL="$m" OUT=bench/out "bench/out/$m/qe" >/dev/null 2>&1
  for tol in 0 0.1; do
    best=""
    for r in $(seq "$repeats"); do
      d=bench/out/vib-bench/$m-$tol-$r
      rm -rf "$d"
      build/bin/enhance-vibration -q --in "bench/out/$m/qe" --out "$d" --step-tolerance "$tol"
      best="$best $d"
    done
    /usr/bin/python3 - "$m" "$tol" $best <<'PY'
import json, sys
m, tol, dirs = sys.argv[1], float(sys.argv[2]), sys.argv[3:]
runs = [json.load(open(d + "/manifest.json")) for d in dirs]
b = min(runs, key=lambda r: r["timings"]["total"])
x = b["metrics"]
steps = "exact" if tol == 0 else f"CG to {tol:g}"
print(f"| {m} | {x['n_vertices']} | {steps} | {b['timings']['total']:.2f} | {x['analyze_seconds']:.2f} | "
      f"{x['factorizations']} ({x['factor_seconds']:.2f}) | {x['cg_iterations']} ({x['cg_seconds']:.2f}) | "
      f"{x['factor_nnz'] / 1e6:.1f}M | {x['energy_start']:.3f} -> {x['energy_end']:.4f} | "
      f"{x['amplitude_ratio_p05_before']:.3f} -> {x['amplitude_ratio_p05_after']:.3f} | "
      f"{b['peak_memory_bytes'] / 2**20:.0f} |")
PY
  done
done
