#!/usr/bin/env bash
# The quad-mesh issue's speed targets: param-relax + subdivide, five interleaved runs per model on
# the states bench/run_quad.sh left in bench/out (run it first), manifest totals, with the median.
#   bench/run_param_series.sh [RUNS] [MODEL...]   (default: 5 runs; square star disk beetle)
# Each run's outputs are compared with bench/out's (cmp): the figures are for the same bytes.
set -euo pipefail
cd "$(dirname "$0")/.."
runs=${1:-5}
shift || true
models=("$@"); [ $# -gt 0 ] || models=(square star disk beetle)
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
for ((i = 0; i < runs; ++i)); do
  for m in "${models[@]}"; do
    build/bin/param-relax --in "bench/out/$m/msc" --out "$tmp/$m/param" -q 2>/dev/null
    build/bin/subdivide --in "$tmp/$m/param" --out "$tmp/$m/quad" -q 2>/dev/null
    for f in "bench/out/$m/quad/"*.npy; do
      cmp -s "$f" "$tmp/$m/quad/$(basename "$f")" || echo "warning: $m: $(basename "$f") differs from bench/out" >&2
    done
    /usr/bin/python3 -c "
import json, sys
t = lambda s: json.load(open('$tmp/$m/' + s + '/manifest.json'))['timings']['total']
print('$m', t('param'), t('quad'))" >> "$tmp/times.txt"
  done
done
/usr/bin/python3 - "$tmp/times.txt" "${models[@]}" <<'PY'
import statistics, sys
rows = [l.split() for l in open(sys.argv[1])]
print("| model | runs: param-relax + subdivide, s | median s | param-relax | subdivide |")
print("|---|---|---:|---|---|")
for m in sys.argv[2:]:
    r = [(float(a), float(b)) for name, a, b in rows if name == m]
    total = sorted(a + b for a, b in r)
    print(f"| {m} | {' '.join(f'{x:.2f}' for x in total)} | {statistics.median(total):.2f} | "
          f"{min(a for a, _ in r):.2f}-{max(a for a, _ in r):.2f} | "
          f"{min(b for _, b in r):.2f}-{max(b for _, b in r):.2f} |")
PY
