"""mesh-report on a real quad layout (extract-msc's layout.obj of the square) and on bad OBJs."""
import json

from harness import expect, expect_equal, load_npy, run
import harness


def msc_chain(model):
    out = harness.OUT / model
    states = [out / s for s in ("prep", "ops", "qe", "msc")]
    mk = (harness.SOURCE / "examples" / model / "model.mk").read_text()
    args = []
    for line in mk.splitlines():
        if line.startswith("LAMBDA ?="):
            args += ["--lambda", line.split("=", 1)[1].strip()]
    run("prep-features", "--mesh", harness.example(model), "--out", states[0], *args)
    run("build-operators", "--in", states[0], "--out", states[1])
    run("solve-qe", "--in", states[1], "--out", states[2])
    run("extract-msc", "--in", states[2], "--out", states[3])
    return states[0], states[3]


def invert_affine(t):
    """Inverse of a 4x4 affine map given as 16 floats in C order: (A^-1, -A^-1 b)."""
    a = [[t[4 * i + j] for j in range(3)] for i in range(3)]
    b = [t[4 * i + 3] for i in range(3)]
    det = (a[0][0] * (a[1][1] * a[2][2] - a[1][2] * a[2][1])
           - a[0][1] * (a[1][0] * a[2][2] - a[1][2] * a[2][0])
           + a[0][2] * (a[1][0] * a[2][1] - a[1][1] * a[2][0]))
    inv = [[(a[(j + 1) % 3][(i + 1) % 3] * a[(j + 2) % 3][(i + 2) % 3]
             - a[(j + 1) % 3][(i + 2) % 3] * a[(j + 2) % 3][(i + 1) % 3]) / det
            for j in range(3)] for i in range(3)]
    return inv, [-sum(inv[i][k] * b[k] for k in range(3)) for i in range(3)]


def layout_in_input_coordinates(prep, msc, path):
    """layout.obj is in normalised coordinates: map its vertices back with the prep transform."""
    inv, off = invert_affine(load_npy(prep / "transform.npy")[2])
    lines = []
    for line in (msc / "layout.obj").read_text().splitlines():
        if line.startswith("v "):
            p = [float(x) for x in line.split()[1:4]]
            q = [sum(inv[i][k] * p[k] for k in range(3)) + off[i] for i in range(3)]
            line = "v %.17g %.17g %.17g" % tuple(q)
        lines.append(line)
    path.write_text("\n".join(lines) + "\n")


def case_square_layout():
    prep, msc = msc_chain("square")
    obj = harness.OUT / "layout_input.obj"
    layout_in_input_coordinates(prep, msc, obj)
    report = harness.OUT / "report.json"
    r = run("mesh-report", "--mesh", obj, "--prep", prep, "--out", report)
    expect("scaled Jacobian min" in r.stdout, "the table is printed")
    doc = json.loads(report.read_text())
    m = doc["metrics"]
    print({k: m[k] for k in ("n_quads", "n_singularities", "min_scaled_jacobian",
                              "hausdorff_fraction_of_diagonal", "feature_alignment_fraction",
                              "size_rms_log2_ratio")}, doc["timings"])
    # The square at lambda = -(4 pi)^2: a regular layout of 4 n^2 = 64 cells.
    expect_equal(m["n_quads"], 64, "quads")
    expect_equal(m["n_non_quads"], 0, "non-quads")
    expect(m["pure_quad"], "pure quad")
    expect_equal(m["n_singularities"], 0, "singularities")
    expect(m["min_scaled_jacobian"] > 0.5, f"min scaled Jacobian {m['min_scaled_jacobian']}")
    expect(m["hausdorff_fraction_of_diagonal"] < 1e-6, "a planar layout lies on the square")
    expect(m["feature_alignment_fraction_boundary"] > 0.99, "layout edges run along the boundary")
    expect(m["feature_alignment_fraction_feature"] is None, "the square has no feature curves")
    expect(m["size_rms_log2_ratio"] < 0.5, "uniform density: near-uniform cells")
    # The worst quads: ten, lowest first; each is the (quad+1)-th face of the obj at its centroid.
    worst = m["worst_quads"]
    expect_equal(len(worst), 10, "worst quads listed")
    expect_equal(worst[0]["scaled_jacobian"], m["min_scaled_jacobian"], "first worst quad's SJ")
    expect(all(a["scaled_jacobian"] <= b["scaled_jacobian"] for a, b in zip(worst, worst[1:])),
           "worst quads sorted")
    verts = [[float(x) for x in l.split()[1:4]] for l in obj.read_text().splitlines()
             if l.startswith("v ")]
    faces = [[int(x.split("/")[0]) - 1 for x in l.split()[1:]] for l in obj.read_text().splitlines()
             if l.startswith("f ")]
    for w in worst:
        centre = [sum(verts[v][k] for v in faces[w["quad"]]) / 4 for k in range(3)]
        expect(max(abs(a - b) for a, b in zip(centre, w["centroid"])) < 1e-9,
               f"quad {w['quad']}: centroid {w['centroid']} against the obj's {centre}")
    expect("worst quad (0-based)" in r.stdout and f" {worst[0]['quad']} at (" in r.stdout,
           "the table names the worst quad")
    expect_equal([i["name"] for i in doc["inputs"]], ["mesh", "prep"], "inputs")
    rq = run("mesh-report", "--quiet", "--mesh", obj, "--prep", prep, "--out",
             harness.OUT / "quiet" / "report.json", check=False)
    expect_equal(rq.code, 4, "unwritable report path (missing directory) exit status")
    expect_equal(len(rq.error_lines()), 1, "one error line")
    rm = run("mesh-report", "--in", msc, "--out", harness.OUT / "msc.json", check=False)
    expect_equal(rm.code, 2, "an msc state is not a quad state")
    expect("expected a subdivide state" in rm.stderr, rm.stderr)


def bad_obj(name, text):
    prep = harness.OUT / "prep"
    if not prep.exists():
        run("prep-features", "--mesh", harness.example("square"), "--out", prep)
    obj = harness.OUT / f"{name}.obj"
    obj.write_text(text)
    report = harness.OUT / f"{name}.json"
    r = run("mesh-report", "--mesh", obj, "--prep", prep, "--out", report, check=False)
    expect_equal(r.code, 2, f"{name}: exit status")
    expect_equal(len(r.stderr.strip().splitlines()), 1, f"{name}: stderr lines ({r.stderr!r})")
    expect(f"{name}.obj" in r.stderr, f"{name}: the message names the file: {r.stderr!r}")
    expect(not report.exists(), f"{name}: no report written")
    expect(not list(harness.OUT.glob(f"{name}.json.tmp-*")), f"{name}: no temporary left")


def case_bad_obj():
    bad_obj("out_of_range", "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3 5\n")
    bad_obj("no_faces", "v 0 0 0\nv 1 0 0\n")
    bad_obj("bad_number", "v 0 0 zero\nv 1 0 0\nv 1 1 0\nf 1 2 3\n")
    bad_obj("binary", "\x00\x01\x02 garbage\n")


def case_bad_arguments():
    r = run("mesh-report", "--out", harness.OUT / "r.json", check=False)
    expect_equal(r.code, 2, "neither --in nor --mesh")
    expect_equal(len(r.error_lines()), 1, "one error line")
    r = run("mesh-report", "--in", harness.OUT / "missing", "--out", harness.OUT / "r.json",
            check=False)
    expect_equal(r.code, 2, "a missing state")
