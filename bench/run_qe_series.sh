#!/usr/bin/env bash
# The QE issue's speed targets: build-operators + solve-qe, RUNS back-to-back runs on a prep state,
# manifest totals and the wall clock of the two processes, with the medians.
#   bench/run_qe_series.sh [RUNS] [PREP_STATE...]
# Default: 5 runs on bench/out/square/prep, bench/out/star/prep (bench/run_quad.sh leaves them)
# and beetle refined to 121,601 vertices (the target's size), which it makes first with
#   make -f Makefile.pipeline MODEL=beetle LAMBDA=-7100 OUT=bench/out-b120 bench/out-b120/beetle/prep
set -euo pipefail
cd "$(dirname "$0")/.."
runs=${1:-5}
shift || true
preps=("$@")
if [ $# -eq 0 ]; then
  make -s -f Makefile.pipeline MODEL=beetle LAMBDA=-7100 OUT=bench/out-b120 \
    bench/out-b120/beetle/prep >/dev/null 2>&1
  preps=(bench/out/square/prep bench/out/star/prep bench/out-b120/beetle/prep)
fi
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
echo "| prep state | vertices | ops + qe s (runs) | median s | wall s (runs) | median wall s |"
echo "|---|---:|---|---:|---|---:|"
for prep in "${preps[@]}"; do
  : > "$tmp/times.txt"
  for ((i = 0; i < runs; ++i)); do
    t0=$(date +%s.%N)
    build/bin/build-operators --in "$prep" --out "$tmp/ops" -q
    build/bin/solve-qe --in "$tmp/ops" --out "$tmp/qe" -q
    t1=$(date +%s.%N)
    /usr/bin/python3 -c "
import json
t = lambda s: json.load(open('$tmp/' + s + '/manifest.json'))['timings']['total']
print(t('ops') + t('qe'), $t1 - $t0)" >> "$tmp/times.txt"
  done
  /usr/bin/python3 - "$tmp/times.txt" "$prep" <<'PY'
import json, statistics, sys
rows = [tuple(map(float, l.split())) for l in open(sys.argv[1])]
n = json.load(open(sys.argv[2] + "/manifest.json"))["metrics"]["n_vertices"]
s = sorted(r[0] for r in rows)
w = sorted(r[1] for r in rows)
print(f"| {sys.argv[2]} | {n} | {' '.join(f'{x:.2f}' for x in s)} | {statistics.median(s):.2f} | "
      f"{' '.join(f'{x:.2f}' for x in w)} | {statistics.median(w):.2f} |")
PY
done
