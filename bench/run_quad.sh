#!/usr/bin/env bash
# The quad-mesh issue's tables: param-relax and subdivide time per model, and mesh-report's figures
# for every example with its default parameters (no tuning per run).
#   bench/run_quad.sh [MODEL...]      (default: square star fandisk block beetle bunny disk rockerarm elephant plate)
# Runs make -f Makefile.pipeline MODEL=<m> OUT=bench/out (fresh each time), then also subdivide
# --levels 1 on the same param state, and prints two Markdown tables for bench/RESULTS.md.
# Environment: PIPELINE_ARGS (extra make variables, e.g. "DENSITY=curvature:1") and BENCH_OUT
# (the output directory, default bench/out), for the variants RESULTS.md quotes:
#   PIPELINE_ARGS="DENSITY=curvature:1" BENCH_OUT=bench/out-curvature bench/run_quad.sh bunny elephant
set -euo pipefail
cd "$(dirname "$0")/.."
models=("$@"); [ $# -gt 0 ] || models=(square star fandisk block beetle bunny disk rockerarm elephant plate)
make -f Makefile.pipeline build >/dev/null
out="${BENCH_OUT:-bench/out}"
read -r -a extra <<< "${PIPELINE_ARGS:-}"
for m in "${models[@]}"; do
  rm -rf "${out:?}/$m"
  make -s -f Makefile.pipeline MODEL="$m" OUT="$out" "${extra[@]}" >/dev/null 2>&1
  build/bin/subdivide --in "$out/$m/param" --out "$out/$m/quad-cc1" --levels 1 --quiet
  build/bin/mesh-report --in "$out/$m/quad-cc1" --out "$out/$m/report-cc1.json" --quiet
done
BENCH_OUT="$out" /usr/bin/python3 - "${models[@]}" <<'PY'
import json, os, sys
def load(*p):
    p = os.path.join(os.environ["BENCH_OUT"], *p)
    return json.load(open(p)) if os.path.exists(p) else None
print("| model | prep vertices | param-relax s | subdivide s | whole pipeline s | cells parameterised | nodes kept | distortion mean (before) |")
print("|---|---:|---:|---:|---:|---:|---:|---:|")
for m in sys.argv[1:]:
    st = {s: load(m, s, "manifest.json") for s in ("prep", "ops", "qe", "vib", "msc", "param", "quad")}
    total = sum(s["timings"]["total"] for s in st.values() if s)
    p = st["param"]["metrics"]
    print(f"| {m} | {st['prep']['metrics']['n_vertices']} | {st['param']['timings']['total']:.2f} | "
          f"{st['quad']['timings']['total']:.2f} | {total:.2f} | {p['n_cells_parameterised']}/{p['n_cells']} | "
          f"{p['n_nodes_kept']} | {p['distortion_mean']:.2f} ({p['distortion_mean_initial']:.1f}) |")
print()
print("| model | quads | singularities (int/bdry) | inverted | min SJ | p01 SJ | mean SJ | mean abs(angle-90) deg | max aspect ratio | Hausdorff % diag | feature alignment | size fidelity RMS log2 |")
print("|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|")
for m in sys.argv[1:]:
    for tag, rep in (("", "report.json"), (" CC1", "report-cc1.json")):
        r = load(m, rep)["metrics"]
        print(f"| {m}{tag} | {r['n_quads']} | {r['n_interior_singularities']}/{r['n_boundary_singularities']} | "
              f"{r['n_inverted_quads']} | {r['min_scaled_jacobian']:.3f} | {r['p01_scaled_jacobian']:.3f} | "
              f"{r['mean_scaled_jacobian']:.3f} | {r['mean_angle_deviation_deg']:.1f} | "
              f"{r['max_aspect_ratio']:.1f} | {100 * r['hausdorff_fraction_of_diagonal']:.2f} | {r['feature_alignment_fraction']:.3f} | "
              f"{r['size_rms_log2_ratio']:.3f} |")
PY
