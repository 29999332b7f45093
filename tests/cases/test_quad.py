"""param-relax, subdivide and mesh-report end to end (quad-mesh issue, 'What must be shown')."""
import json
import math

from harness import expect, expect_equal, load_npy, metrics, run
import harness
from test_qe import icosphere  # the unit icosphere (vertices, faces)


def example_args(model):
    """prep-features arguments from examples/<model>/model.mk (LAMBDA, QUADS, DENSITY, ...)."""
    args = []
    mk = (harness.SOURCE / "examples" / model / "model.mk").read_text()
    flags = {"LAMBDA": "--lambda", "QUADS": "--target-quads", "FEATURE_ANGLE": "--feature-angle",
             "DENSITY": "--density"}
    for line in mk.splitlines():
        for var, flag in flags.items():
            if line.startswith(var + " ?="):
                args += [flag, line.split("=", 1)[1].strip()]
    return args


def quad_chain(model, *prep_args, tag="", subdivide_args=(), vibration=False):
    """Every stage from prep to quad (vibration enhancement if asked), then mesh-report;
    returns (out dir, report metrics)."""
    out = harness.OUT / (model + tag)
    names = ("prep", "ops", "qe", "vib", "msc", "param", "quad")
    s = {n: out / n for n in names}
    run("prep-features", "--mesh", harness.example(model), "--out", s["prep"], *prep_args)
    run("build-operators", "--in", s["prep"], "--out", s["ops"])
    run("solve-qe", "--in", s["ops"], "--out", s["qe"])
    if vibration:
        run("enhance-vibration", "--in", s["qe"], "--out", s["vib"])
    run("extract-msc", "--in", s["vib" if vibration else "qe"], "--out", s["msc"])
    run("param-relax", "--in", s["msc"], "--out", s["param"])
    run("subdivide", "--in", s["param"], "--out", s["quad"], *subdivide_args)
    run("mesh-report", "--in", s["quad"], "--out", out / "report.json", "--quiet")
    r = json.loads((out / "report.json").read_text())["metrics"]
    # Every layout is a manifold quad mesh (extract-msc's double-arc repair; an edge with four
    # quads breaks Catmull-Clark and the FEA exports).
    expect_equal(r["n_nonmanifold_edges"], 0, f"{model}: non-manifold edges")
    return out, r


def square_boundary_distance(out):
    """Largest distance of a curve vertex of the quad mesh from the square's boundary lines."""
    _, shape, v = load_npy(out / "quad" / "V.npy")
    _, _, curve = load_npy(out / "quad" / "vertex_curve.npy")
    xs, ys = v[0::3], v[1::3]
    lo_x, hi_x, lo_y, hi_y = min(xs), max(xs), min(ys), max(ys)
    worst = 0.0
    for i, c in enumerate(curve):
        if c >= 0:
            worst = max(worst, min(abs(xs[i] - lo_x), abs(xs[i] - hi_x), abs(ys[i] - lo_y),
                                   abs(ys[i] - hi_y)))
    return worst


def check_surface_places(out, model):
    """vertex_face/vertex_bary put every final vertex where it is: the barycentric point of its
    prep face, mapped by prep's transform, is the vertex (1e-9 of the normalised box)."""
    _, _, pv = load_npy(out / "prep" / "V.npy")
    _, _, pf = load_npy(out / "prep" / "F.npy")
    _, _, t = load_npy(out / "prep" / "transform.npy")
    _, _, qv = load_npy(out / "quad" / "V.npy")
    _, (nv,), face = load_npy(out / "quad" / "vertex_face.npy")
    _, _, bary = load_npy(out / "quad" / "vertex_bary.npy")
    worst = 0.0
    for v in range(nv):
        f = face[v]
        expect(0 <= f < len(pf) // 3, f"{model}: vertex {v} has no prep face ({f})")
        w = bary[3 * v:3 * v + 3]
        expect(min(w) >= -1e-12 and abs(sum(w) - 1) < 1e-12, f"{model}: vertex {v} weights {w}")
        for i in range(3):
            placed = sum(w[k] * pv[3 * pf[3 * f + k] + i] for k in range(3))
            normalised = sum(t[4 * i + j] * qv[3 * v + j] for j in range(3)) + t[4 * i + 3]
            worst = max(worst, abs(placed - normalised))
    expect(worst < 1e-9, f"{model}: a vertex is {worst} (normalised) from its surface place")
    expect(metrics(out / "quad")["max_vertex_surface_distance"] < 1e-9,
           f"{model}: max_vertex_surface_distance")


def check_square(levels_args, expected_quads, tag):
    k = 4 * math.pi
    out, r = quad_chain("square", "--lambda", -k * k, tag=tag, subdivide_args=levels_args)
    expect_equal(r["n_quads"], expected_quads, "square quads")
    expect(r["pure_quad"], "square: pure quad")
    expect_equal(r["n_singularities"], 0, "square singularities")
    expect(r["min_scaled_jacobian"] > 0.9, f"square min scaled Jacobian {r['min_scaled_jacobian']}")
    expect(square_boundary_distance(out) < 1e-12, "square: boundary vertices off the square")
    expect(r["feature_alignment_fraction"] >= 0.99, "square: boundary alignment")
    p = metrics(out / "param")
    expect_equal(p["n_singular_points"], 0, "square: singular points of the parameterisation")
    expect(p["distortion_mean"] < 1.05, f"square: mean distortion {p['distortion_mean']}")
    expect_equal(p["n_flipped_triangles"], 0, "square: flipped triangles")
    check_surface_places(out, "square" + tag)


def case_square_64_quads():
    check_square((), 64, "")


def case_square_resample_2():
    check_square(("--resample", "2"), 256, "-r2")


def case_square_catmull_clark_2_levels():
    check_square(("--levels", "2"), 64 * 16, "-cc2")


def case_star_quality_targets():
    out, r = quad_chain("star", *example_args("star"))
    print(f"star: {r['n_quads']} quads, {r['n_singularities']} singularities, min SJ "
          f"{r['min_scaled_jacobian']:.3f}, alignment {r['feature_alignment_fraction']:.3f}, "
          f"Hausdorff {r['hausdorff_fraction_of_diagonal']:.4f}, size fidelity "
          f"{r['size_rms_log2_ratio']:.3f}")
    expect(r["pure_quad"], "star: pure quad")
    expect_equal(r["n_inverted_quads"], 0, "star inverted quads")
    expect(r["feature_alignment_fraction"] >= 0.99, "star: boundary alignment")
    expect(r["min_scaled_jacobian"] >= 0.3, f"star min scaled Jacobian {r['min_scaled_jacobian']}")
    p = metrics(out / "param")
    expect(p["n_cells_parameterised"] >= 0.95 * p["n_cells"], "star: cells parameterised")
    check_surface_places(out, "star")  # after untangling and the curve slides
    # The edge rotations count irregular vertices as mesh-report does, and lower them (36 -> 26).
    q = metrics(out / "quad")
    expect_equal(q["n_singularities_after_rotations"], r["n_singularities"],
                 "star: singularities after the rotations against mesh-report's")
    expect(q["n_singularities_after_rotations"] <= q["n_singularities_before_rotations"] - 6,
           f"star: rotations {q['n_singularities_before_rotations']} -> "
           f"{q['n_singularities_after_rotations']} singularities")
    run("subdivide", "--in", out / "param", "--out", out / "quad2")
    for name in ("quad.obj", "vertex_face.npy", "vertex_bary.npy"):
        expect((out / "quad" / name).read_bytes() == (out / "quad2" / name).read_bytes(),
               f"star: subdivide's {name} differs on a rerun (with the rotations)")


def case_fandisk_featuredist_targets():
    """fandisk at about 1,000 quads, denser near its features (the issue's size-fidelity case),
    through the default pipeline (with vibration enhancement: without it this layout has 141
    irregular nodes and size fidelity 0.47)."""
    args = [a for a in example_args("fandisk")]
    i = args.index("--density")
    args[i + 1] = "featuredist:3"
    out, r = quad_chain("fandisk", *args, vibration=True)
    print(f"fandisk featuredist: {r['n_quads']} quads, {r['n_singularities']} singularities, "
          f"{r['n_inverted_quads']} inverted, min SJ {r['min_scaled_jacobian']:.3f}, alignment "
          f"{r['feature_alignment_fraction']:.3f}, Hausdorff {r['hausdorff_fraction_of_diagonal']:.4f},"
          f" size fidelity {r['size_rms_log2_ratio']:.3f}")
    expect(r["pure_quad"], "fandisk: pure quad")
    expect(r["size_rms_log2_ratio"] <= 0.25, f"fandisk size fidelity {r['size_rms_log2_ratio']}")
    expect_equal(r["n_inverted_quads"], 0, "fandisk inverted quads")
    expect(r["min_scaled_jacobian"] >= 0.3, f"fandisk min scaled Jacobian {r['min_scaled_jacobian']}")


def case_beetle_close_features_dropped():
    """beetle at its example parameters: two creases running along a boundary a small fraction of
    an element from it, and a short crease hugging the two it joins, are dropped by prep-features;
    they used to leave flat sliver quads (scaled Jacobian 0.000). The two creases each close a
    sliver region smaller than half a quad (--min-region-quads, which runs first); the bridge
    runs within --min-feature-separation of the creases it joins."""
    out, r = quad_chain("beetle", *example_args("beetle"), tag="-close", vibration=True)
    prep = metrics(out / "prep")
    print(f"beetle: {prep['n_small_region_curves_removed']} curves closing small regions and "
          f"{prep['n_close_features_removed']} close feature curves dropped; {r['n_quads']}"
          f" quads, {r['n_inverted_quads']} inverted, min SJ {r['min_scaled_jacobian']:.3f}, p01 "
          f"{r['p01_scaled_jacobian']:.3f}, Hausdorff {r['hausdorff_fraction_of_diagonal']:.4f}")
    expect_equal(prep["n_small_region_curves_removed"], 2, "beetle: curves closing small regions")
    expect_equal(prep["n_close_features_removed"], 1, "beetle: close feature curves dropped")
    expect(r["pure_quad"], "beetle: pure quad")
    expect_equal(r["n_inverted_quads"], 0, "beetle inverted quads")  # 3 before the MSC repairs
    expect(r["min_scaled_jacobian"] >= 0.15, f"beetle min scaled Jacobian {r['min_scaled_jacobian']}")
    expect(r["hausdorff_fraction_of_diagonal"] < 0.006,
           f"beetle Hausdorff {r['hausdorff_fraction_of_diagonal']}")  # 0.0123 before the slides
    check_chord_balance(out, r, "beetle")
    check_curve_alignment(out, r, "beetle")


def subdivide_variant(out, name, *args):
    """subdivide and mesh-report again on out/param with extra options, into out/name: the
    report's metrics and the quad manifest's."""
    off = out / name
    run("subdivide", "--in", out / "param", "--out", off / "quad", *args)
    run("mesh-report", "--in", off / "quad", "--out", off / "report.json", "--quiet")
    return metrics_report(off), metrics(off / "quad")


def check_curve_alignment(out, r, model):
    """Curve vertices slide onto the bends of their curves where that puts more curve length on
    the quad edges (beetle: 0.554 -> 0.626 of the curve length). Against --no-curve-align on the
    same param state: mesh-report's feature alignment rises, while the largest chord gap, the
    Hausdorff distance and the worst quad stay."""
    q = metrics(out / "quad")
    before, q_off = subdivide_variant(out, "unaligned", "--no-curve-align")
    print(f"{model}: {q['n_alignment_slides']} alignment slides; own-chord alignment "
          f"{q['curve_alignment_before_slides']:.3f} -> {q['curve_alignment']:.3f}, feature alignment "
          f"{before['feature_alignment_fraction']:.3f} -> {r['feature_alignment_fraction']:.3f}, "
          f"Hausdorff {before['hausdorff_fraction_of_diagonal']:.4f} -> "
          f"{r['hausdorff_fraction_of_diagonal']:.4f}")
    expect_equal(q_off["n_alignment_slides"], 0, f"{model}: slides with --no-curve-align")
    expect_equal(q_off["curve_alignment"], q_off["curve_alignment_before_slides"],
                 f"{model}: alignment without slides")
    expect(q["curve_alignment"] > q["curve_alignment_before_slides"] + 0.05,
           f"{model}: own-chord alignment {q['curve_alignment']}")
    expect(r["feature_alignment_fraction"] > before["feature_alignment_fraction"] + 0.03,
           f"{model}: feature alignment with the slides")
    expect(q["curve_chord_gap_max"] <= q_off["curve_chord_gap_max"] * (1 + 1e-9),
           f"{model}: largest chord gap with the slides")
    expect(r["hausdorff_fraction_of_diagonal"] <= 1.02 * before["hausdorff_fraction_of_diagonal"],
           f"{model}: Hausdorff with the slides")
    # The two meshes are settled by separate untangling runs, so "stays" allows 0.001: since
    # untangling stopped collapsing edges beetle's worst quad is 0.460005 with the slides and
    # 0.460017 without (the same quad).
    expect(r["min_scaled_jacobian"] >= before["min_scaled_jacobian"] - 1e-3,
           f"{model}: worst quad with the slides {r['min_scaled_jacobian']} against "
           f"{before['min_scaled_jacobian']}")


def check_chord_balance(out, r, model):
    """Curve vertices slide along their curves where a chord cuts a bend (beetle: one boundary edge
    between two holes held the Hausdorff distance). Against --no-chord-balance on the same param
    state: the largest chord gap and the Hausdorff distance fall, the worst quad stays."""
    q = metrics(out / "quad")
    before, q_off = subdivide_variant(out, "unbalanced", "--no-chord-balance")
    print(f"{model}: {q['n_chord_slides']} chord slides; largest chord gap "
          f"{q['curve_chord_gap_max_before_slides']:.4g} -> {q['curve_chord_gap_max']:.4g}, "
          f"Hausdorff {before['hausdorff_fraction_of_diagonal']:.4f} -> "
          f"{r['hausdorff_fraction_of_diagonal']:.4f}")
    expect_equal(q_off["n_chord_slides"], 0, f"{model}: slides with --no-chord-balance")
    expect_equal(q_off["curve_chord_gap_max"], q_off["curve_chord_gap_max_before_slides"],
                 f"{model}: chord gap without slides")
    expect(q["n_chord_slides"] > 0, f"{model}: no chord slide")
    expect(q["curve_chord_gap_max"] < 0.5 * q["curve_chord_gap_max_before_slides"],
           f"{model}: largest chord gap {q['curve_chord_gap_max']}")
    expect(r["hausdorff_fraction_of_diagonal"] < before["hausdorff_fraction_of_diagonal"],
           f"{model}: Hausdorff with the slides")
    # The two meshes are settled by separate untangling runs, so "stays" allows 0.001: since
    # untangling stopped collapsing edges beetle's worst quad is 0.460005 with the slides and
    # 0.460017 without (the same quad).
    expect(r["min_scaled_jacobian"] >= before["min_scaled_jacobian"] - 1e-3,
           f"{model}: worst quad with the slides {r['min_scaled_jacobian']} against "
           f"{before['min_scaled_jacobian']}")


def case_bunny_holes_without_needle_fans():
    """The scan's holes zigzag: judged per edge they were 111 corners, every one a forced node
    ringed by needle quads (34 inverted). Judged at the element size a few corners remain, and
    with the MSC repairs no quad is inverted."""
    out, r = quad_chain("bunny", *example_args("bunny"), vibration=True)
    prep = metrics(out / "prep")
    print(f"bunny: {prep['n_corners']} corners ({prep['n_corners_thinned']} thinned), "
          f"{r['n_quads']} quads, {r['n_singularities']} singularities, {r['n_inverted_quads']} "
          f"inverted, min SJ {r['min_scaled_jacobian']:.3f}, Hausdorff "
          f"{r['hausdorff_fraction_of_diagonal']:.4f}")
    expect(prep["n_corners_thinned"] >= 80, f"bunny: {prep['n_corners_thinned']} corners thinned")
    expect(r["pure_quad"], "bunny: pure quad")
    expect_equal(r["n_inverted_quads"], 0, "bunny inverted quads")
    expect(r["hausdorff_fraction_of_diagonal"] < 0.025,
           f"bunny Hausdorff {r['hausdorff_fraction_of_diagonal']}")
    # Untangling judged by the scaled Jacobian alone slid a curve vertex onto the corner beside
    # it: an edge of 5e-5 (mean 0.0066), aspect ratio 1908, scaled Jacobian still above 0.3. No
    # move may now leave an edge shorter than 5% of the vertex's mean: 46.7 measured.
    expect(r["max_aspect_ratio"] < 100, f"bunny max aspect ratio {r['max_aspect_ratio']}")
    # A rotation may let its quads stray from the surface by 1% of an edge more than before:
    # bunny's coarse quads over its curved parts admitted no rotation at all when they could not
    # stray further (254 singularities then, 222 measured now).
    expect(r["n_singularities"] < 240, f"bunny singularities {r['n_singularities']}")


def case_rockerarm_runs_through_with_defaults():
    """A part whose creases end inside smooth blends, with every parameter at its default (what
    INPUT=any.obj does): short dangling curves are pruned, free curve ends are not forced minima,
    and the layout is pure quad, so every stage runs through. Its noisy creases also enclose
    regions of one to five triangles (a few hundredths of a quad's area), each of which was one
    flat quad (scaled Jacobian 0.000); prep-features drops a curve of each (--min-region-quads), and
    no quad is flat or inverted."""
    out, r = quad_chain("rockerarm", vibration=True)
    prep = metrics(out / "prep")
    msc = metrics(out / "msc")
    print(f"rockerarm: {prep['n_short_features_removed']} short curves pruned, "
          f"{prep['n_small_region_curves_removed']} curves closing small regions dropped, "
          f"{msc['n_free_curve_ends']} free curve ends, {r['n_quads']} quads, "
          f"{r['n_singularities']} singularities, {r['n_inverted_quads']} inverted, min SJ "
          f"{r['min_scaled_jacobian']:.3f}, Hausdorff {r['hausdorff_fraction_of_diagonal']:.4f}")
    expect(prep["n_short_features_removed"] > 0, "rockerarm: no short feature curve pruned")
    expect(prep["n_small_region_curves_removed"] > 0, "rockerarm: no small region opened")
    expect(msc["n_free_curve_ends"] > 0, "rockerarm: no free curve end")
    expect_equal(msc["n_cells"], msc["n_quad_cells"], "rockerarm: quad cells")
    expect(r["pure_quad"], "rockerarm: pure quad")
    expect_equal(r["n_inverted_quads"], 0, "rockerarm inverted quads")
    # 0.303 measured (0.000 before the rule); the margin is for other BLAS kernels' last bits.
    expect(r["min_scaled_jacobian"] >= 0.25, f"rockerarm min scaled Jacobian {r['min_scaled_jacobian']}")
    expect(r["hausdorff_fraction_of_diagonal"] < 0.05,
           f"rockerarm Hausdorff {r['hausdorff_fraction_of_diagonal']}")
    print(f"rockerarm: {msc['n_double_arcs']} double arcs repaired")
    cc = out / "cc1"
    run("subdivide", "--in", out / "param", "--out", cc / "quad", "--levels", "1")
    run("mesh-report", "--in", cc / "quad", "--out", cc / "report.json", "--quiet")
    expect_equal(metrics_report(cc)["n_nonmanifold_edges"], 0, "rockerarm CC1: non-manifold edges")
    # A doublet at a crease's free end folded two quads over each other; dissolved, the crease
    # ends one edge earlier (docs/DESIGN.md "Curve-end doublets"): CC1's worst quad 0.150 -> 0.335.
    q = metrics(out / "quad")
    expect(q["n_curve_end_doublets_removed"] >= 1, "rockerarm: no doublet at a curve end removed")
    cc1_min = metrics_report(cc)["min_scaled_jacobian"]
    expect(cc1_min >= 0.3, f"rockerarm CC1 min scaled Jacobian {cc1_min}")
    check_curve_doublets_opened(out, r, "rockerarm")
    check_rotations_never_cost_usability(out, "rockerarm")
    check_travelling_singularities(out, r, "rockerarm")


def check_travelling_singularities(out, r, model):
    """The longer search of the edge rotations (--rotation-travel, default 6) moves irregular
    vertices to a partner across a few cells: rockerarm 116 -> 113 singularities (measured), with
    no quad worse, no aspect ratio larger, none inverted, and the count mesh-report's."""
    q = metrics(out / "quad")
    short, _ = subdivide_variant(out, "no-travel", "--rotation-travel", "0")
    print(f"{model}: {short['n_singularities']} singularities without the longer search, "
          f"{r['n_singularities']} with ({q['n_singularity_travels']} sequences); max aspect "
          f"{short['max_aspect_ratio']:.1f} -> {r['max_aspect_ratio']:.1f}")
    expect(q["n_singularity_travels"] > 0, f"{model}: no sequence of the longer search kept")
    expect(r["n_singularities"] <= short["n_singularities"] - 3,
           f"{model}: {short['n_singularities']} -> {r['n_singularities']} singularities")
    expect_equal(q["n_singularities_after_rotations"], r["n_singularities"],
                 f"{model}: singularities after the rotations against mesh-report's")
    expect_equal(r["n_inverted_quads"], 0, f"{model}: inverted quads with the longer search")
    expect(r["min_scaled_jacobian"] >= short["min_scaled_jacobian"] - 0.01,
           f"{model}: worst quad {short['min_scaled_jacobian']} -> {r['min_scaled_jacobian']}")
    expect(r["max_aspect_ratio"] <= short["max_aspect_ratio"] * 1.01,
           f"{model}: max aspect ratio {short['max_aspect_ratio']} -> {r['max_aspect_ratio']}")


def check_rotations_never_cost_usability(out, model):
    """At two Catmull-Clark levels (rockerarm: a quad at 0.04 with the edge rotations, 0.255
    without) subdivide drops the rotations when the result has a quad below the rotation quality
    (0.3) that the mesh without them beats by more than 0.01; then the mesh is the one without
    them, byte for byte. Either way the result is no worse than that."""
    r2, q2 = subdivide_variant(out, "cc2", "--levels", "2")
    plain, _ = subdivide_variant(out, "cc2-plain", "--levels", "2", "--no-singularity-rotations")
    print(f"{model} CC2: worst {r2['min_scaled_jacobian']:.3f} (without rotations "
          f"{plain['min_scaled_jacobian']:.3f}), rotations dropped: "
          f"{q2['singularity_rotations_dropped']}")
    expect(r2["n_inverted_quads"] <= plain["n_inverted_quads"], f"{model} CC2: inverted quads")
    expect(r2["min_scaled_jacobian"] >= min(0.3, plain["min_scaled_jacobian"] - 0.01),
           f"{model} CC2: worst quad {r2['min_scaled_jacobian']} against "
           f"{plain['min_scaled_jacobian']} without the rotations")
    if q2["singularity_rotations_dropped"]:
        for array in ("V.npy", "Q.npy"):
            expect((out / "cc2" / "quad" / array).read_bytes() ==
                   (out / "cc2-plain" / "quad" / array).read_bytes(),
                   f"{model} CC2: {array} differs from the mesh without the rotations")
        expect_equal(q2["n_singularities_after_rotations"], q2["n_singularities_before_rotations"],
                     f"{model} CC2: singularities after dropped rotations")


def check_curve_doublets_opened(out, r, model):
    """A doublet on a curve cannot be dissolved; subdivide opens it instead by rotating a
    neighbour's edge to end at it (docs/DESIGN.md "Curve doublets"): the quad count stays, the
    valence-2 vertices on curves fall, and with --no-doublet-removal nothing is rotated."""
    kept = out / "curve-doublets-kept"
    run("subdivide", "--in", out / "param", "--out", kept / "quad", "--no-doublet-removal")
    run("mesh-report", "--in", kept / "quad", "--out", kept / "report.json", "--quiet")
    before = metrics_report(kept)
    q = metrics(out / "quad")
    print(f"{model}: {q['n_curve_doublets_opened']} curve doublets opened by "
          f"{q['n_doublet_edge_rotations']} edge rotations; valence-2 vertices "
          f"{interior_valence_2(before)} -> {interior_valence_2(r)}")
    expect(q["n_curve_doublets_opened"] >= 1, f"{model}: no curve doublet opened")
    expect(q["n_doublet_edge_rotations"] >= q["n_curve_doublets_opened"], f"{model}: rotations")
    expect_equal(metrics(kept / "quad")["n_doublet_edge_rotations"], 0, "rotations with removal off")
    expect_equal(r["n_quads"], before["n_quads"] - q["n_doublets_removed"] -
                 q["n_curve_end_doublets_removed"], f"{model}: quads")
    expect(interior_valence_2(r) < interior_valence_2(before),
           f"{model}: valence-2 vertices {interior_valence_2(before)} -> {interior_valence_2(r)}")


def case_rockerarm_small_regions_kept():
    """rockerarm with its small curve-bounded regions kept (--min-region-quads 0, the layout before
    that rule): each is one flat quad. Its layout also has the doublets and the corners wider than
    a quad that subdivide repairs, which this case checks."""
    out, r = quad_chain("rockerarm", "--min-region-quads", "0", tag="-regions", vibration=True)
    print(f"rockerarm, small regions kept: {r['n_quads']} quads, min SJ "
          f"{r['min_scaled_jacobian']:.3f}, Hausdorff {r['hausdorff_fraction_of_diagonal']:.4f}")
    expect_equal(metrics(out / "prep")["n_small_region_curves_removed"], 0,
                 "--min-region-quads 0: curves dropped")
    expect(r["min_scaled_jacobian"] < 0.05, f"rockerarm min SJ {r['min_scaled_jacobian']} with "
           "the small regions kept: the case no longer shows what the rule removes")
    check_doublets(out, r, "rockerarm")
    check_pillowed_corners(out, r, "rockerarm")


def metrics_report(out):
    """mesh-report's metrics in out/report.json."""
    return json.loads((out / "report.json").read_text())["metrics"]


def interior_valence_2(report_metrics):
    """Vertices of valence 2 off the mesh boundary (mesh-report counts curve vertices too)."""
    h = report_metrics["valence_histogram_interior"]
    return h[2] if len(h) > 2 else 0


def check_doublets(out, r, model):
    """The layout of `out` has interior valence-2 vertices off its curves: with
    --no-doublet-removal they are in the final mesh, by default they are dissolved (one quad fewer
    each); with --resample 2 removal is skipped. Doublets on curves and at corners are kept, so
    only those off the curves are counted. (Beetle was the case until its close creases were
    dropped; fandisk and block have none.)"""
    kept = out / "kept"
    run("subdivide", "--in", out / "param", "--out", kept / "quad", "--no-doublet-removal")
    run("mesh-report", "--in", kept / "quad", "--out", kept / "report.json", "--quiet")
    before = json.loads((kept / "report.json").read_text())["metrics"]
    q = metrics(out / "quad")
    removed, left = q["n_doublets_removed"], q["n_doublets_kept"]
    ends = q["n_curve_end_doublets_removed"]
    print(f"{model}: {removed} doublets removed, {left} kept (on curves or corners); "
          f"{before['n_quads']} -> {r['n_quads']} quads, inverted {before['n_inverted_quads']} -> "
          f"{r['n_inverted_quads']}")
    expect_equal(metrics(kept / "quad")["n_doublets_removed"], 0, "removed with the option off")
    expect(removed >= 1, f"{model}: n_doublets_removed {removed}")
    expect_equal(r["n_quads"], before["n_quads"] - removed - ends,
                 f"{model}: one quad fewer per doublet")
    expect(interior_valence_2(r) < interior_valence_2(before),
           f"{model}: valence-2 vertices {interior_valence_2(before)} -> {interior_valence_2(r)}")
    fine = out / "r2"
    run("subdivide", "--in", out / "param", "--out", fine, "--resample", "2")
    expect_equal(metrics(fine)["n_doublets_removed"], 0, f"{model}: removed with --resample 2")


def check_pillowed_corners(out, r, model):
    """Where one layout cell alone fills more than 180 degrees between two curves at a corner, its
    quad there cannot help being inverted: rockerarm has such corners (two creases meeting at a
    small angle, seen from the far side). By default subdivide pillows those quads (four quads
    more each) and no quad is inverted; with --pillow-angle 360 they are left and some are."""
    pillowed = metrics(out / "quad")["n_corners_pillowed"]
    off = out / "unpillowed"
    run("subdivide", "--in", out / "param", "--out", off / "quad", "--pillow-angle", "360")
    run("mesh-report", "--in", off / "quad", "--out", off / "report.json", "--quiet")
    before = metrics_report(off)
    print(f"{model}: {pillowed} corners pillowed; quads {before['n_quads']} -> {r['n_quads']}, "
          f"inverted {before['n_inverted_quads']} -> {r['n_inverted_quads']}, min scaled Jacobian "
          f"{before['min_scaled_jacobian']:.3f} -> {r['min_scaled_jacobian']:.3f}")
    expect(pillowed >= 1, f"{model}: n_corners_pillowed {pillowed}")
    expect_equal(metrics(off / "quad")["n_corners_pillowed"], 0, "pillowed with --pillow-angle 360")
    expect_equal(r["n_quads"], before["n_quads"] + 4 * pillowed, f"{model}: four quads per pillow")
    # Four vertices and eight edges too, so the Euler characteristic stays; the curves are kept.
    expect_equal(r["n_vertices"], before["n_vertices"] + 4 * pillowed, f"{model}: vertices")
    expect_equal(r["n_nonmanifold_edges"], 0, f"{model}: non-manifold edges with the pillows")
    expect_equal(metrics(out / "quad")["n_curve_edges"], metrics(off / "quad")["n_curve_edges"],
                 f"{model}: curve edges with the pillows")
    expect(before["n_inverted_quads"] > 0, f"{model}: no inverted quad to repair")
    expect_equal(r["n_inverted_quads"], 0, f"{model}: inverted quads with the pillows")


def msc_onwards(out, tag, *msc_args):
    """Reruns extract-msc (with msc_args), param-relax, subdivide and mesh-report on out/vib into
    a sibling directory; returns the report's metrics."""
    g = harness.OUT / (out.name + tag)
    run("extract-msc", "--in", out / "vib", "--out", g / "msc", *msc_args)
    run("param-relax", "--in", g / "msc", "--out", g / "param")
    run("subdivide", "--in", g / "param", "--out", g / "quad")
    run("mesh-report", "--in", g / "quad", "--out", g / "report.json", "--quiet")
    return json.loads((g / "report.json").read_text())["metrics"]


def case_elephant_local_persistence():
    """An organic model at its defaults (its 30-degree creases are mesh noise). The QE's amplitude
    gathers in a few regions; persistence relative to the local amplitude keeps cells where f is
    weak, the global rule (--global-persistence) leaves cells many wavelengths wide there. The
    trunk's tip, where f is 0.002-0.02 of its largest amplitude, keeps its extremum only if the
    amplitude floor is below that (--amplitude-floor 0.05 caps it: 13% of the diagonal;
    docs/DESIGN.md "Local persistence")."""
    out, r = quad_chain("elephant", vibration=True)
    expect(r["pure_quad"], "elephant: pure quad")
    expect_equal(r["n_inverted_quads"], 0, "elephant: inverted quads")
    h_local = r["hausdorff_fraction_of_diagonal"]
    h_global = msc_onwards(out, "-global", "--global-persistence")["hausdorff_fraction_of_diagonal"]
    h_floor = msc_onwards(out, "-floor", "--amplitude-floor", "0.05")[
        "hausdorff_fraction_of_diagonal"]
    print(f"elephant: {r['n_quads']} quads, Hausdorff {h_local:.4f} (local persistence) against "
          f"{h_global:.4f} (global) and {h_floor:.4f} (amplitude floor 0.05)")
    expect(h_local < 0.04, f"elephant Hausdorff {h_local} with local persistence")
    expect(h_global > 2 * h_local, f"elephant: global persistence {h_global} is not worse than "
           f"local {h_local}")
    expect(h_floor > 2 * h_local, f"elephant: amplitude floor 0.05 {h_floor} is not worse than "
           f"the default {h_local}")


def case_elephant_curvature_density():
    """elephant at its defaults but for --density curvature:1 (r = 1 + kappa, docs/DESIGN.md
    "Curvature density"): the trunk and the legs, tubes about one element thick at uniform
    density, get elements that fit them (Hausdorff 2.5% -> 1.7% measured)."""
    out_u, uniform = quad_chain("elephant", tag="-uniform", vibration=True)
    out_c, curved = quad_chain("elephant", "--density", "curvature:1", tag="-curvature",
                               vibration=True)
    prep = metrics(out_c / "prep")
    h_u = uniform["hausdorff_fraction_of_diagonal"]
    h_c = curved["hausdorff_fraction_of_diagonal"]
    print(f"elephant: density max {prep['density_max']:.1f}; Hausdorff {h_u:.4f} uniform, "
          f"{h_c:.4f} curvature:1 ({uniform['n_quads']} and {curved['n_quads']} quads, "
          f"{curved['n_inverted_quads']} inverted)")
    expect(prep["density_max"] > 4, f"elephant: curvature density max {prep['density_max']}")
    expect(h_c < 0.025, f"elephant Hausdorff {h_c} with the curvature density")
    expect(h_c < 0.8 * h_u, f"elephant: curvature density {h_c} against uniform {h_u}")
    expect_equal(curved["n_inverted_quads"], 0, "elephant inverted quads, curvature density")


def case_same_bytes_twice():
    """param-relax (per-cell maps in parallel) and subdivide give the same bytes on a rerun."""
    out, _ = quad_chain("square", "--lambda", -(4 * math.pi) ** 2, tag="-again",
                        subdivide_args=("--levels", "1"))
    run("param-relax", "--in", out / "msc", "--out", out / "param2")
    run("subdivide", "--in", out / "param2", "--out", out / "quad2", "--levels", "1")
    for name in ("sector_uv.npy", "node_position.npy"):
        expect((out / "param" / name).read_bytes() == (out / "param2" / name).read_bytes(),
               f"param-relax {name} differs on a rerun")
    for name in ("quad.obj", "quad.msh", "quad.inp"):
        expect((out / "quad" / name).read_bytes() == (out / "quad2" / name).read_bytes(),
               f"subdivide {name} differs on a rerun")


def case_wrong_states_are_refused():
    """param-relax and subdivide refuse a state of the wrong stage: exit 2, one line, no output."""
    out = harness.OUT / "square-wrong"
    run("prep-features", "--mesh", harness.example("square"), "--out", out / "prep")
    for exe, args in (("param-relax", ["--in", out / "prep"]),
                      ("subdivide", ["--in", out / "prep"]),
                      ("param-relax", ["--in", out / "missing"])):
        r = run(exe, *args, "--out", out / "result", check=False)
        expect_equal(r.code, 2, f"{exe} {args}: exit status ({r.stderr.strip()})")
        lines = [l for l in r.stderr.splitlines() if "error" in l]
        expect_equal(len(lines), 1, f"{exe}: error lines {r.stderr!r}")
        expect(not (out / "result").exists(), f"{exe}: wrote an output for a bad input")


def write_pieces(path, pieces):
    """Writes an OFF of several disjoint triangle meshes, each (V, F) moved by its offset."""
    V, F = [], []
    for verts, faces, offset in pieces:
        base = len(V)
        V += [tuple(c + o for c, o in zip(v, offset)) for v in verts]
        F += [tuple(base + i for i in f) for f in faces]
    path.write_text("OFF\n%d %d 0\n" % (len(V), len(F)) +
                    "".join("%.17g %.17g %.17g\n" % v for v in V) +
                    "".join("3 %d %d %d\n" % f for f in F))


def unit_cube(n):
    """The unit cube's surface, each face an n x n grid of squares split into two triangles
    (CCW outward)."""
    V, F, index = [], [], {}

    def vertex(p):
        if p not in index:
            index[p] = len(V)
            V.append(tuple(c / n for c in p))
        return index[p]

    for axis in range(3):
        for side in (0, n):
            for i in range(n):
                for j in range(n):
                    def at(a, b):
                        p = [0, 0, 0]
                        p[axis], p[(axis + 1) % 3], p[(axis + 2) % 3] = side, a, b
                        return vertex(tuple(p))
                    q = [at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j + 1)]
                    if side == 0:
                        q.reverse()
                    F += [(q[0], q[1], q[2]), (q[0], q[2], q[3])]
    return V, F


def pieces_chain(name, mesh, *prep_args):
    """Every stage from prep to quad on `mesh`, then mesh-report; returns (out, report metrics)."""
    out = harness.OUT / name
    run("prep-features", "--mesh", mesh, "--out", out / "prep", *prep_args)
    run("build-operators", "--in", out / "prep", "--out", out / "ops")
    run("solve-qe", "--in", out / "ops", "--out", out / "qe")
    run("enhance-vibration", "--in", out / "qe", "--out", out / "vib")
    run("extract-msc", "--in", out / "vib", "--out", out / "msc")
    run("param-relax", "--in", out / "msc", "--out", out / "param")
    run("subdivide", "--in", out / "param", "--out", out / "quad")
    run("mesh-report", "--in", out / "quad", "--out", out / "report.json", "--quiet")
    return out, json.loads((out / "report.json").read_text())["metrics"]


def quads_beside(out, x_split):
    """How many quads of the quad state lie left and right of the plane x = x_split (by their
    first corner; the state is in the input's frame)."""
    _, _, v = load_npy(out / "quad" / "V.npy")
    _, _, q = load_npy(out / "quad" / "Q.npy")
    left = sum(1 for k in range(0, len(q), 4) if v[3 * q[k]] < x_split)
    return left, len(q) // 4 - left


def mesh_pieces(name, pieces, quads):
    """Writes `pieces` (write_pieces) as one mesh and runs pieces_chain on it at `quads` quads;
    prints the figures and returns (out, report metrics, qe metrics)."""
    mesh = harness.OUT / f"{name}.off"
    write_pieces(mesh, pieces)
    out, r = pieces_chain(name, mesh, "--target-quads", str(quads))
    qe = metrics(out / "qe")
    print(f"{name}: mode {qe['mode']}, {qe['n_eigen_components']} of {qe['n_components']} pieces "
          f"in eigen mode, {r['n_quads']} quads {quads_beside(out, 1.5)}, {r['n_singularities']} "
          f"singularities, min SJ {r['min_scaled_jacobian']:.3f}, feature alignment "
          f"{r['feature_alignment_fraction']}")
    return out, r, qe


def case_disjoint_pieces_each_get_their_own_qe():
    """A mesh of several disjoint parts (an assembly): each connected piece is solved alone. Of
    two spheres of different radii the eigen mode on the whole surface gave the eigenfunction of
    one (the eigenvalue nearest lambda is one sphere's): f = 0 on the other, which got no layout
    cells. A sphere beside a cube got f = 0 from the constrained solve, likewise."""
    V, F = icosphere(3)
    small = [tuple(0.8 * c for c in v) for v in V]
    out, r, qe = mesh_pieces("two_spheres", [(V, F, (0, 0, 0)), (small, F, (3, 0, 0))], 120)
    expect_equal(qe["n_components"], 2, "two spheres: pieces")
    expect_equal(qe["n_eigen_components"], 2, "two spheres: pieces in eigen mode")
    expect(metrics(out / "msc")["euler_ok"], "two spheres: MSC Euler characteristic")
    expect(r["pure_quad"] and r["n_inverted_quads"] == 0, "two spheres: pure quad, none inverted")
    left, right = quads_beside(out, 1.5)
    # Quads in proportion to area (1 : 0.64), within 30%.
    expect(0.45 <= right / max(left, 1) <= 0.85, f"two spheres: {left} and {right} quads")

    C, G = unit_cube(8)
    out, r, qe = mesh_pieces("cube_sphere", [(C, G, (0, 0, 0)), (V, F, (3, 0, 0))], 300)
    expect_equal(qe["mode"], "constrained", "cube and sphere: mode")
    expect_equal((qe["n_components"], qe["n_eigen_components"]), (2, 1),
                 "cube and sphere: pieces, pieces in eigen mode")
    expect(r["pure_quad"] and r["n_inverted_quads"] == 0, "cube and sphere: pure quad, none inverted")
    left, right = quads_beside(out, 1.5)
    expect(left > 0 and right >= left, f"cube and sphere: {left} quads on the cube, {right} on "
           "the sphere (the sphere has the larger area)")
    expect(r["feature_alignment_fraction"] > 0.99, "cube and sphere: the cube's edges followed")


def case_sliver_plate_is_remeshed():
    """examples/plate (scripts/make_plate.py), a coarse CAD export of long slivers, is remeshed
    before the QE. On the bisected slivers (--refine bisect) the QE's amplitude gathered at a few
    corners and its critical points elsewhere followed noise: 1012 quads for 600 asked, 170
    singularities, min SJ 0.41. Remeshed: 562, 43, 0.67 (the same plate meshed well by gmsh:
    582, 39, 0.70)."""
    out, r = pieces_chain("sliver_plate", harness.example("plate"), *example_args("plate"))
    prep = metrics(out / "prep")
    print(f"sliver plate: {prep['sliver_area_fraction']:.3f} of the area in slivers, "
          f"{prep['refine_method']} to {prep['n_vertices']} vertices (min angle "
          f"{prep['min_angle_before_deg']:.1f} -> {prep['min_angle_deg']:.1f} degrees); "
          f"{r['n_quads']} quads, {r['n_singularities']} singularities, min SJ "
          f"{r['min_scaled_jacobian']:.3f}, Hausdorff {100 * r['hausdorff_fraction_of_diagonal']:.2f}%")
    expect(prep["sliver_area_fraction"] > 0.2, "sliver plate: slivers measured")
    expect_equal(prep["refine_method"], "remeshing and bisection", "sliver plate: refine method")
    expect(prep["min_angle_deg"] > 20, f"sliver plate: min angle {prep['min_angle_deg']}")
    expect_equal((prep["n_feature_curves"], prep["n_corners"], prep["n_tube_seams"]), (15, 10, 1),
                 "sliver plate: curves (12 edges, 2 hole rims, the seam along the hole's wall), "
                 "corners (8, and the seam's ends) and seams")
    expect(r["pure_quad"] and r["n_inverted_quads"] == 0, "sliver plate: pure quad, none inverted")
    expect(450 <= r["n_quads"] <= 750, f"sliver plate: {r['n_quads']} quads for 600")
    expect(r["n_singularities"] <= 70, f"sliver plate: {r['n_singularities']} singularities")
    expect(r["min_scaled_jacobian"] > 0.5, f"sliver plate: min SJ {r['min_scaled_jacobian']}")
    expect(r["hausdorff_fraction_of_diagonal"] < 0.006, "sliver plate: Hausdorff distance")
    # Its layout has a cell param-relax leaves out (1 of 572 today): one warning line says how
    # many, --verbose names each (docs/DESIGN.md "Warnings in one line").
    param = metrics(out / "param")
    left_out = param["n_cells"] - param["n_cells_parameterised"]
    expect(left_out >= 1, "sliver plate: no cell left out any more; test this on another input")
    rerun = run("param-relax", "--in", out / "msc", "--out", out / "param-again")
    lines = [w for w in rerun.stderr.splitlines() if "left out" in w]
    expect_equal(len(lines), 1, f"sliver plate: lines about cells left out in {rerun.stderr!r}")
    expect(lines[0].startswith("warning: param-relax: %d of %d cells left out"
                               % (left_out, param["n_cells"])), f"sliver plate: {lines[0]!r}")
    verbose = run("param-relax", "--in", out / "msc", "--out", out / "param-verbose", "--verbose")
    named = [w for w in verbose.stderr.splitlines() if w.endswith(": left out of the parameterisation")]
    expect_equal(len(named), min(left_out, 20), "sliver plate: cells named with --verbose")


def case_coarse_cube_gets_a_grid_by_default():
    """A cube of 12 triangles without --target-quads: the default is no longer only input
    faces / 25 (clamped to 50, which gave 72 quads and 24 irregular vertices: the QE between two
    of the cube's modes) but at least quad edges of 1/20 of the diagonal (800 quads asked); the
    cube then gets six 12 x 12 grids, its corners the only irregular vertices."""
    V, F = unit_cube(1)
    mesh = harness.OUT / "cube12.off"
    write_pieces(mesh, [(V, F, (0, 0, 0))])
    out, r = pieces_chain("cube12", mesh)
    prep = metrics(out / "prep")
    expect_equal(prep["lambda_source"], "default", "cube: lambda source")
    expect_equal(prep["target_quads"], 800, "cube: default target quads")
    expect_equal(r["n_quads"], 6 * 12 * 12, "cube: quads")
    expect_equal(r["n_singularities"], 0, "cube: singularities (corners excluded)")
    expect_equal(r["valence_histogram"][3], 8, "cube: valence-3 vertices (its corners)")
    expect(r["min_scaled_jacobian"] > 0.9, f"cube: min SJ {r['min_scaled_jacobian']}")
    expect(r["feature_alignment_fraction"] > 0.999, "cube: edges followed")


def case_strip_keeps_its_corners():
    """A 20 x 1 strip: param-relax moved a corner node along the boundary (to 1/3 of the short
    side) where the relaxed map folds near it; a corner now stays where it is."""
    nx, ny = 200, 10
    V = [(20 * i / nx, j / ny, 0.0) for i in range(nx + 1) for j in range(ny + 1)]
    F = []
    for i in range(nx):
        for j in range(ny):
            a, b = i * (ny + 1) + j, (i + 1) * (ny + 1) + j
            F += [(a, b, b + 1), (a, b + 1, a + 1)]
    mesh = harness.OUT / "strip.off"
    write_pieces(mesh, [(V, F, (0, 0, 0))])
    out, r = pieces_chain("strip", mesh)
    expect(r["pure_quad"] and r["n_inverted_quads"] == 0, "strip: pure quad, none inverted")
    expect(r["hausdorff_fraction_of_diagonal"] < 1e-9,
           f"strip: Hausdorff {r['hausdorff_fraction_of_diagonal']} (a corner cut off)")
    expect(r["feature_alignment_fraction"] > 0.999, "strip: boundary followed")
    _, _, qv = load_npy(out / "quad" / "V.npy")
    points = {(round(qv[k], 9), round(qv[k + 1], 9)) for k in range(0, len(qv), 3)}
    for corner in ((0, 0), (20, 0), (0, 1), (20, 1)):
        expect(corner in points, f"strip: corner {corner} is not a quad vertex")


def case_repeated_eigenvalues_give_a_generic_qe():
    """Closed surfaces without features take the eigen mode; on a UV sphere the eigenvalue
    nearest lambda is a (split) multiplet and Lanczos's first vector was the zonal harmonic,
    whose crests are rings: one cell, refused by param-relax. A combination of the multiplet's
    vectors has isolated crests. On a torus the cos/sin pair is combined (a rotation of one)."""
    shapes = harness.shapes()
    for name, bounds in (("uvsphere", (200, 600, 40, 0.5)), ("torus", (250, 450, 4, 0.7))):
        V, F = shapes.SHAPES[name]()
        mesh = harness.OUT / f"{name}.off"
        write_pieces(mesh, [(V, F, (0, 0, 0))])
        out, r = pieces_chain(name, mesh)
        qe = metrics(out / "qe")
        print(f"{name}: eigenvalue {qe['eigenvalue']:.1f}, cluster {qe['eigen_cluster_size']}, "
              f"{r['n_quads']} quads, {r['n_singularities']} singularities, min SJ "
              f"{r['min_scaled_jacobian']:.3f}")
        lo, hi, most_singular, min_sj = bounds
        expect_equal(qe["mode"], "eigen", f"{name}: mode")
        expect(qe["eigen_cluster_size"] >= 2, f"{name}: a cluster of eigenvalues")
        expect(r["pure_quad"] and r["n_inverted_quads"] == 0, f"{name}: pure quad, none inverted")
        expect(lo <= r["n_quads"] <= hi, f"{name}: {r['n_quads']} quads")
        expect(r["n_singularities"] <= most_singular, f"{name}: {r['n_singularities']} singularities")
        expect(r["min_scaled_jacobian"] > min_sj, f"{name}: min SJ {r['min_scaled_jacobian']}")


def case_tube_gets_a_seam():
    """An open cylinder: prep-features adds a feature curve from rim to rim (symmetry_seams.hpp), and
    the QE, symmetric no more, gives a grid at any count (without the seam: 14 cells at 440
    asked, test_msc.degenerate_layout_is_announced)."""
    shapes = harness.shapes()
    V, F = shapes.SHAPES["cylinder_open"]()
    mesh = harness.OUT / "cylinder_open.off"
    write_pieces(mesh, [(V, F, (0, 0, 0))])
    out, r = pieces_chain("cylinder_open", mesh, "--target-quads", "440")
    expect_equal(metrics(out / "prep")["n_tube_seams"], 1, "cylinder: seams")
    expect(r["pure_quad"] and r["n_inverted_quads"] == 0, "cylinder: pure quad, none inverted")
    expect(400 <= r["n_quads"] <= 500, f"cylinder: {r['n_quads']} quads for 440")
    expect_equal(r["n_singularities"], 0, "cylinder: singularities")
    expect(r["min_scaled_jacobian"] > 0.9, f"cylinder: min SJ {r['min_scaled_jacobian']}")
    expect(r["hausdorff_fraction_of_diagonal"] < 0.003, "cylinder: Hausdorff distance")


def case_round_disk_gets_a_seam():
    """A round disk as a coarse CAD export (a fan of 64 slivers, remeshed): prep-features adds a
    feature curve across it (symmetry_seams.hpp), and the QE, no longer a radial wave, gives a
    layout of about the count asked. Without the seam, at the same default of 157: 228 quads, 43
    singularities, min SJ 0.40, max aspect ratio 41 (docs/DESIGN.md "Round disks")."""
    shapes = harness.shapes()
    V, F = shapes.SHAPES["fan_disk"]()
    mesh = harness.OUT / "fan_disk.off"
    write_pieces(mesh, [(V, F, (0, 0, 0))])
    out, r = pieces_chain("fan_disk", mesh)
    prep = metrics(out / "prep")
    expect_equal((prep["n_disk_seams"], prep["n_corners"]), (1, 2), "disk: seams and corners")
    expect(r["pure_quad"] and r["n_inverted_quads"] == 0, "disk: pure quad, none inverted")
    expect(0.8 * prep["target_quads"] <= r["n_quads"] <= 1.2 * prep["target_quads"],
           f"disk: {r['n_quads']} quads for {prep['target_quads']}")
    expect(r["n_singularities"] <= 25, f"disk: {r['n_singularities']} singularities")
    expect(r["min_scaled_jacobian"] > 0.6, f"disk: min SJ {r['min_scaled_jacobian']}")
    expect(r["max_aspect_ratio"] < 10, f"disk: max aspect ratio {r['max_aspect_ratio']}")


def case_square_at_4096_quads_is_a_refined_grid():
    """The square at 4096 quads asked: prep-features plans the layout for 1024 (a 32 x 32 grid at
    the eigenvalue -(16 pi)^2) and subdivide's --levels auto refines it once: a 64 x 64 grid."""
    out, r = pieces_chain("square4096", harness.example("square"), "--target-quads", "4096")
    expect_equal(metrics(out / "prep")["layout_levels"], 1, "square 4096: planned levels")
    quad = json.loads((out / "quad" / "manifest.json").read_text())["parameters"]
    expect_equal((quad["levels_asked"], quad["levels"]), ("auto", 1), "square 4096: levels")
    expect_equal(r["n_quads"], 4096, "square 4096: quads")
    expect_equal(r["n_singularities"], 0, "square 4096: singularities")
    expect(r["min_scaled_jacobian"] > 0.99, f"square 4096: min SJ {r['min_scaled_jacobian']}")
    expect(r["hausdorff_fraction_of_diagonal"] < 1e-9, "square 4096: on the square")
