#!/usr/bin/env bash
# Per-stage wall time and peak memory of the whole pipeline, read from each stage's manifest.
#   bench/run_pipeline.sh [MODEL...]      (default: square star fandisk block beetle)
# Runs make -f Makefile.pipeline MODEL=<m> OUT=bench/out (fresh each time) and prints a Markdown
# table for bench/RESULTS.md.
set -euo pipefail
cd "$(dirname "$0")/.."
models=("$@"); [ $# -gt 0 ] || models=(square star fandisk block beetle)
make -f Makefile.pipeline build >/dev/null
echo "| model | vertices | prep s | ops s | qe s (factor / solve) | vib s | msc s | cells (quads) | peak MiB (largest stage) |"
echo "|---|---:|---:|---:|---:|---:|---:|---:|---:|"
for m in "${models[@]}"; do
  rm -rf "bench/out/$m"
  make -s -f Makefile.pipeline MODEL="$m" OUT=bench/out >/dev/null 2>&1
  /usr/bin/python3 - "bench/out/$m" "$m" <<'PY'
import json, os, sys
root, model = sys.argv[1], sys.argv[2]
def load(stage):
    p = os.path.join(root, stage, "manifest.json")
    return json.load(open(p)) if os.path.exists(p) else None
st = {s: load(s) for s in ("prep", "ops", "qe", "vib", "msc")}
t = lambda s: st[s]["timings"]["total"] if st[s] else float("nan")
qe = st["qe"]["metrics"] if st["qe"] else {}
msc = st["msc"]["metrics"] if st["msc"] else {}
peak = max(s["peak_memory_bytes"] for s in st.values() if s) / 2**20
print(f"| {model} | {st['prep']['metrics']['n_vertices']} | {t('prep'):.2f} | {t('ops'):.2f} | "
      f"{t('qe'):.2f} ({qe.get('factor_seconds', 0):.2f} / {qe.get('solve_seconds', 0):.2f}) | "
      f"{t('vib'):.2f} | {t('msc'):.2f} | {msc.get('n_cells', '-')} ({msc.get('n_quad_cells', '-')}) | {peak:.0f} |")
PY
done
