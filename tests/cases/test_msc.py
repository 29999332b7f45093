"""extract-msc on the pipeline's QE (MSC issue, 'What must be shown')."""
import math

from harness import expect, expect_equal, metrics, run
import harness


def chain(model, *prep_args, persistence=None):
    out = harness.OUT / model
    states = [out / s for s in ("prep", "ops", "qe", "msc")]
    run("prep-features", "--mesh", harness.example(model), "--out", states[0], *prep_args)
    run("build-operators", "--in", states[0], "--out", states[1])
    run("solve-qe", "--in", states[1], "--out", states[2])
    run("extract-msc", "--in", states[2], "--out", states[3],
        *(["--persistence", persistence] if persistence is not None else []))
    return metrics(states[3])


def check_square(n):
    k = n * math.pi
    m = chain("square", "--lambda", -k * k)
    expect_equal(m["n_minima"], (n + 1) ** 2, f"n={n} minima")
    expect_equal(m["n_saddles"], 2 * n * (n + 1), f"n={n} saddles")
    expect_equal(m["n_maxima"], n * n, f"n={n} maxima")
    expect_equal(m["n_cells"], 4 * n * n, f"n={n} cells")
    expect_equal(m["n_quad_cells"], 4 * n * n, f"n={n} quad cells")
    expect_equal(m["n_irregular_interior_nodes"], 0, f"n={n} irregular interior nodes")
    expect(m["euler_ok"], f"n={n} Euler check")
    expect_equal(m["feature_coverage"], 1.0, f"n={n} feature coverage")


def case_square_n4_layout():
    check_square(4)


def case_square_n6_layout():
    check_square(6)


def check_model(model, min_coverage=1.0):
    """The layout of `model` at its example parameters (no vibration enhancement): Euler check,
    every corner a node, only quad cells, and at least `min_coverage` of the curve length on
    descending arcs."""
    prep_args = []
    mk = (harness.SOURCE / "examples" / model / "model.mk").read_text()
    for line in mk.splitlines():
        if line.startswith("LAMBDA ?="):
            prep_args += ["--lambda", line.split("=", 1)[1].strip()]
        if line.startswith("QUADS ?="):
            prep_args += ["--target-quads", line.split("=", 1)[1].strip()]
        if line.startswith("FEATURE_ANGLE ?="):
            prep_args += ["--feature-angle", line.split("=", 1)[1].strip()]
        if line.startswith("DENSITY ?="):
            prep_args += ["--density", line.split("=", 1)[1].strip()]
    m = chain(model, *prep_args)
    print(f"{model}: {m['n_cells']} cells, {m['n_quad_cells']} quads, by kind {m['cells_by_kind']}, "
          f"irregular interior nodes {m['n_irregular_interior_nodes']}, warnings {len(m['warnings'])}")
    expect(m["euler_ok"], f"{model}: Euler check")
    if min_coverage >= 1.0:
        expect_equal(m["feature_coverage"], 1.0, f"{model}: feature coverage")
    else:
        expect(m["feature_coverage"] >= min_coverage, f"{model}: feature coverage {m['feature_coverage']}")
    expect_equal(m["corners_as_nodes"], 1.0, f"{model}: corners as nodes")
    expect_equal(m["n_cells"] - m["n_quad_cells"], 0, f"{model}: non-quad cells")


def case_star_layout():
    check_model("star")


def case_fandisk_layout():
    check_model("fandisk")


def case_block_layout():
    check_model("block")


def case_beetle_layout():
    # A crease that ends inside the surface (a free end, not forced to be a node) is covered only
    # up to its last node: on the unenhanced QE beetle leaves the last four mesh edges of one such
    # crease (0.11% of the curve length) off the arcs; with vibration enhancement (the pipeline's
    # default) coverage is 1.
    check_model("beetle", min_coverage=0.998)


def case_bunny_layout():
    check_model("bunny")


def case_qstate_vtu_shows_nodes_arcs_and_f():
    import xml.etree.ElementTree as ET
    k = 4 * math.pi
    m = chain("square", "--lambda", -k * k)
    msc = harness.OUT / "square" / "msc"
    out = harness.OUT / "square-msc.vtu"
    run("qstate", "vtu", msc, out)
    piece = ET.parse(out).getroot().find("UnstructuredGrid/Piece")
    expect("f" in {a.get("Name") for a in piece.find("PointData")}, "f is not in the mesh file")
    nodes = ET.parse(harness.OUT / "square-msc.nodes.vtu").getroot().find("UnstructuredGrid/Piece")
    expect_equal(int(nodes.get("NumberOfPoints")), m["n_minima"] + m["n_saddles"] + m["n_maxima"],
                 "nodes in the nodes file")
    arcs = ET.parse(harness.OUT / "square-msc.arcs.vtu").getroot().find("UnstructuredGrid/Piece")
    cells = arcs.find("CellData")
    ids = [a for a in cells if a.get("Name") == "arc"][0].text.split()
    expect_equal(len(set(ids)), m["n_arcs"], "arcs in the arcs file")


def case_degenerate_layout_is_announced():
    """On an open cylinder at 440 quads asked without its seam (--no-tube-seams), the QE is an
    axial wave: rings of crests, which persistence cancels down to 14 cells. extract-msc says so,
    with what to change."""
    out = harness.OUT / "cylinder"
    mesh = harness.OUT / "cylinder.off"
    mesh.write_text(harness.off_text(*harness.shapes().SHAPES["cylinder_open"]()))
    run("prep-features", "--mesh", mesh, "--out", out / "prep", "--target-quads", "440",
        "--no-tube-seams")
    run("build-operators", "--in", out / "prep", "--out", out / "ops")
    run("solve-qe", "--in", out / "ops", "--out", out / "qe")
    run("enhance-vibration", "--in", out / "qe", "--out", out / "vib")
    r = run("extract-msc", "--in", out / "vib", "--out", out / "msc")
    m = metrics(out / "msc")
    expect(m["n_cells"] < 110, f"cylinder: {m['n_cells']} cells (the degenerate case moved?)")
    warnings = [w for w in m["warnings"] if "one-dimensional wave" in w]
    expect(warnings, f"cylinder: no warning of the degenerate layout in {m['warnings']}")
    expect("one-dimensional wave" in r.stderr, "cylinder: the warning is not printed")
