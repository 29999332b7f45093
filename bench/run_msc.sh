#!/usr/bin/env bash
# extract-msc's scaling: the square at lambda = -1000, refined to about 15k, 60k, 120k and 500k
# vertices (prep-features --refine-mu), timed by the 'morse-smale complex' phase of the manifest.
#   bench/run_msc.sh
set -euo pipefail
cd "$(dirname "$0")/.."
make -f Makefile.pipeline build >/dev/null
echo "| vertices | morse-smale complex s | read states s | nodes | cells (quads) |"
echo "|---:|---:|---:|---:|---:|"
for mu in 0.25 0.16 0.09 0.045; do
  d=bench/out/msc-scaling/$mu
  build/bin/prep-features -q --mesh examples/square/square.off --out $d/prep --lambda -1000 --refine-mu $mu
  build/bin/build-operators -q --in $d/prep --out $d/ops
  build/bin/solve-qe -q --in $d/ops --out $d/qe
  build/bin/extract-msc -q --in $d/qe --out $d/msc
  /usr/bin/python3 - $d <<'PY'
import json, sys
d = sys.argv[1]
p = json.load(open(d + "/prep/manifest.json"))["metrics"]
m = json.load(open(d + "/msc/manifest.json"))
x = m["metrics"]
print(f"| {p['n_vertices']} | {m['timings']['morse-smale complex']:.3f} | {m['timings']['read states']:.3f} | "
      f"{x['n_minima'] + x['n_saddles'] + x['n_maxima']} | {x['n_cells']} ({x['n_quad_cells']}) |")
PY
done
