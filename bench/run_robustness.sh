#!/usr/bin/env bash
# Simple inputs a user may give INPUT= that the examples do not cover (scripts/make_shapes.py:
# a 12-triangle cube, a 2-triangle square, a 20 x 1 strip, an open cylinder, a torus, a UV sphere,
# a capsule, a test tube, a hemisphere, a Moebius strip, a coarse closed cylinder, a fan of a disk), each through the whole pipeline with the defaults (no QUADS), and a Markdown
# table for bench/RESULTS.md: exit status, wall time, warnings printed, and mesh-report's figures.
#   bench/run_robustness.sh [SHAPE...]      (default: every shape)
# Environment: BENCH_OUT (default bench/out-robustness), PIPELINE_ARGS (extra make variables).
set -uo pipefail
cd "$(dirname "$0")/.."
out="${BENCH_OUT:-bench/out-robustness}"
make -f Makefile.pipeline build >/dev/null || exit 1
/usr/bin/python3 scripts/make_shapes.py --out "$out/shapes"
shapes=("$@"); [ $# -gt 0 ] || shapes=(cube12 two_triangles strip20x1 cylinder_open torus uvsphere capsule testtube dome mobius can fan_disk)
read -r -a extra <<< "${PIPELINE_ARGS:-}"
echo "| input | exit | wall s | warnings | quads | singularities | inverted | min SJ | max aspect | Hausdorff % diag | feature alignment | error |"
echo "|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---|"
for s in "${shapes[@]}"; do
  rm -rf "${out:?}/$s"
  start=$(date +%s.%N)
  make -s -f Makefile.pipeline INPUT="$out/shapes/$s.off" OUT="$out" "${extra[@]}" > "$out/$s.log" 2>&1
  rc=$?
  wall=$(echo "$(date +%s.%N) - $start" | bc)
  OUT_DIR="$out/$s" RC=$rc WALL=$wall WARN=$(grep -c "warning:" "$out/$s.log") \
    ERR="$(grep -m1 "error:" "$out/$s.log" | sed 's/|/\\|/g' | cut -c1-120)" NAME=$s /usr/bin/python3 - <<'PY'
import json, os
e = os.environ
p = os.path.join(e["OUT_DIR"], "report.json")
cells = [e["NAME"], e["RC"], "%.1f" % float(e["WALL"]), e["WARN"]]
if e["RC"] == "0" and os.path.exists(p):
    r = json.load(open(p))["metrics"]
    a = r["feature_alignment_fraction"]
    cells += [r["n_quads"], r["n_singularities"], r["n_inverted_quads"], "%.3f" % r["min_scaled_jacobian"],
              "%.1f" % r["max_aspect_ratio"], "%.2f" % (100 * r["hausdorff_fraction_of_diagonal"]),
              "-" if a is None else "%.3f" % a, ""]
else:
    cells += ["-"] * 7 + [e["ERR"]]
print("| " + " | ".join(map(str, cells)) + " |")
PY
done
