#!/usr/bin/env bash
# Benchmark of prep-features: wall time per phase and peak memory from each run's manifest.
#   bench/run_prep.sh [MODEL...]        (default: fandisk beetle; 3 runs each, the best is kept)
# Prints a Markdown table for bench/RESULTS.md.
set -euo pipefail
cd "$(dirname "$0")/.."
models=("$@"); [ $# -gt 0 ] || models=(fandisk beetle)
make -f Makefile.pipeline build >/dev/null
echo "machine: $(lscpu | sed -n 's/^Model name: *//p'), $(nproc) cores; $(date -u +%Y-%m-%d)"
echo
echo "| model | parameters | V in | V out | F out | read+validate s | features s | density s | refine s | write s | total s | peak MiB |"
echo "|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|"
for m in "${models[@]}"; do
  lambda=$(sed -n 's/^LAMBDA ?= *//p' "examples/$m/model.mk")
  quads=$(sed -n 's/^QUADS ?= *//p' "examples/$m/model.mk")
  wave=(); [ -n "$lambda" ] && wave=(--lambda "$lambda") || wave=(--target-quads "${quads:-1000}")
  best=""
  for run in 1 2 3; do
    out=bench/out/$m/prep
    build/bin/prep-features --quiet --mesh "examples/$m/$m.off" --out "$out" "${wave[@]}"
    row=$(/usr/bin/python3 - "$out" "$m" "${wave[*]}" <<'PY'
import json, sys
m = json.load(open(sys.argv[1] + "/manifest.json"))
t, x = m["timings"], m["metrics"]
g = lambda k: t.get(k, 0.0)
print(f"{t['total']:.6f}|| {sys.argv[2]} | `{sys.argv[3]}` | {x['refined_from_vertices']} | {x['n_vertices']} | "
      f"{x['n_faces']} | {g('read mesh') + g('validate mesh'):.3f} | {g('feature curves'):.3f} | "
      f"{g('density'):.3f} | {g('refine'):.3f} | {g('write state'):.3f} | {t['total']:.3f} | "
      f"{m['peak_memory_bytes'] / 2**20:.0f} |")
PY
)
    if [ -z "$best" ] || awk -v a="${row%%||*}" -v b="${best%%||*}" 'BEGIN{exit !(a<b)}'; then best=$row; fi
  done
  echo "|${best#*||}"
done
