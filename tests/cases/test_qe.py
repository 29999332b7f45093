"""The quasi-eigenfunction on examples/square against the analytic QE of paper eq. 7, the two
solvers against each other, and the eigen mode on a sphere (QE issue, 'What must be shown')."""
import math
import shutil
import subprocess

from harness import expect, expect_equal, load_npy, metrics, run
import harness


def pipeline(model, lam, *prep_args, solver=None, mesh=None, ops_args=()):
    """prep -> ops -> qe into this case's directory; returns the three state paths."""
    out = harness.OUT / f"{model}{lam:.0f}".replace("-", "m")
    prep, ops, qe = out / "prep", out / "ops", out / "qe"
    run("prep-features", "--mesh", mesh or harness.example(model), "--out", prep,
        "--lambda", lam, *prep_args)
    run("build-operators", "--in", prep, "--out", ops, *ops_args)
    run("solve-qe", "--in", ops, "--out", qe, *(["--solver", solver] if solver else []))
    return prep, ops, qe


def array(state, name):
    return load_npy(state / f"{name}.npy")[2]


def shape_error(f, g, w):
    """Best c minimising ||f - c g||_w, and the relative error ||f - c g||_w / ||c g||_w."""
    fg = sum(wi * a * b for wi, a, b in zip(w, f, g))
    gg = sum(wi * b * b for wi, b in zip(w, g))
    c = fg / gg
    err = math.sqrt(sum(wi * (a - c * b) ** 2 for wi, a, b in zip(w, f, g)) / (c * c * gg))
    return c, err


def check_square_eigenvalue(n, *ops_args):
    k = n * math.pi
    prep, ops, qe = pipeline("square", -k * k, ops_args=ops_args)
    V, f, w = array(prep, "V"), array(qe, "f"), array(ops, "vertex_area")
    a = -1.0 / (k * k * math.cos(k))
    g = [a * (math.cos(k * V[3 * i]) + math.cos(k * V[3 * i + 1])) for i in range(len(f))]
    c, err = shape_error(f, g, w)
    m = metrics(qe)
    print(f"square n={n}: c={c:.4f} relative L2 shape error {err:.5f} energy {m['energy']:.3e} "
          f"max|Bf-C| {m['constraint_residual_max']:.2e}")
    expect(err <= 0.01, f"n={n}: relative L2 shape error {err:.4f} > 1%")
    expect(0.8 <= c <= 1.25, f"n={n}: amplitude ratio c = {c:.4f} outside [0.8, 1.25]")
    expect(m["constraint_residual_max"] <= 1e-9, f"max|Bf-C| = {m['constraint_residual_max']}")


def case_square_n4_matches_analytic_qe():
    check_square_eigenvalue(4)


def case_square_n5_matches_analytic_qe():
    check_square_eigenvalue(5)


@harness.expected_failure("shape error 1.44% > 1%: the curve rows' fit error (d2f/dn2 2.6% rms) "
                          "excites modes 3% from lambda; the fixes found cost the pipeline "
                          "(docs/DESIGN.md, 'What holds n = 6 up')")
def case_square_n6_matches_analytic_qe():
    check_square_eigenvalue(6)


def case_square_n6_matches_analytic_qe_with_wave_scaled_fit_radius():
    """Curve fits within k R <= 1.4 keep three rings at n = 6 (0.76%; not the default: see
    docs/DESIGN.md, 'QE accuracy')."""
    check_square_eigenvalue(6, "--curve-fit-radius", "1.4")


def gmsh_square(h, path):
    """examples/square's kind of mesh (gmsh Frontal-Delaunay, uniform edge h) written as OFF."""
    geo = path.with_suffix(".geo")
    geo.write_text('SetFactory("OpenCASCADE");\nRectangle(1) = {-1, -1, 0, 2, 2};\n'
                   "Mesh.Algorithm = 6;\nMesh.CharacteristicLengthMin = h;\n"
                   "Mesh.CharacteristicLengthMax = h;\nMesh.MshFileVersion = 2.2;\n"
                   "General.NumThreads = 1;\n")
    msh = path.with_suffix(".msh")
    subprocess.run(["gmsh", str(geo), "-2", "-setnumber", "h", str(h), "-o", str(msh)],
                   check=True, capture_output=True)
    lines = msh.read_text().split("\n")
    i = lines.index("$Nodes")
    ids, xy = {}, []
    for k in range(int(lines[i + 1])):
        t = lines[i + 2 + k].split()
        ids[int(t[0])] = k
        xy.append((float(t[1]), float(t[2])))
    j = lines.index("$Elements")
    tris = []
    for k in range(int(lines[j + 1])):
        t = lines[j + 2 + k].split()
        if t[1] == "2":
            a, b, c = (ids[int(x)] for x in t[-3:])
            (xa, ya), (xb, yb), (xc, yc) = xy[a], xy[b], xy[c]
            tris.append((a, c, b) if (xb - xa) * (yc - ya) < (yb - ya) * (xc - xa) else (a, b, c))
    path.write_text(f"OFF\n{len(xy)} {len(tris)} 0\n" + "".join(f"{x!r} {y!r} 0\n" for x, y in xy)
                    + "".join(f"3 {a} {b} {c}\n" for a, b, c in tris))
    return path


def case_square_n6_converges_under_uniform_refinement():
    """n = 6 misses 1% on the shipped mesh (k h = 0.32); on the same kind of mesh with h halved the
    shape error must fall below 0.5% and the amplitude ratio approach 1 (bench/RESULTS.md has the
    third level: 1.36% -> 0.27% -> 0.12%, c 0.975 -> 0.997 -> 0.998)."""
    if shutil.which("gmsh") is None:
        expect(False, "gmsh is not installed (scripts/install-deps.sh installs it)")
        return
    k = 6 * math.pi
    fine = gmsh_square(0.0086, harness.OUT / "square-0.0086.off")
    _, _, coarse_qe = pipeline("square", -k * k, "--refine", "none")
    prep, ops, qe = pipeline("squarefine", -k * k, "--refine", "none", mesh=fine)
    a = -1.0 / (k * k * math.cos(k))
    errors = []
    for p, o, q in ((coarse_qe.parent / "prep", coarse_qe.parent / "ops", coarse_qe), (prep, ops, qe)):
        V, f, w = array(p, "V"), array(q, "f"), array(o, "vertex_area")
        g = [a * (math.cos(k * V[3 * i]) + math.cos(k * V[3 * i + 1])) for i in range(len(f))]
        errors.append(shape_error(f, g, w))
    (c0, e0), (c1, e1) = errors
    print(f"square n=6: shape error {e0:.4f} (c {c0:.3f}) at h 0.0172, {e1:.4f} (c {c1:.3f}) at 0.0086")
    expect(e1 <= 0.005, f"n=6 at h 0.0086: shape error {e1:.4f} > 0.5%")
    expect(e1 < e0 / 3, f"n=6: shape error {e0:.4f} -> {e1:.4f}, not converging")
    expect(abs(c1 - 1) < abs(c0 - 1), f"n=6: amplitude ratio {c0:.3f} -> {c1:.3f}")


def case_solvers_agree_on_star():
    _, _, qa = pipeline("star", -1200, solver="kkt-umfpack")
    f1 = array(qa, "f")
    run("solve-qe", "--in", qa.parent / "ops", "--out", qa.parent / "qe-al", "--solver", "al-cholmod")
    f2 = array(qa.parent / "qe-al", "f")
    diff = math.sqrt(sum((x - y) ** 2 for x, y in zip(f1, f2)))
    norm = math.sqrt(sum(x * x for x in f1))
    expect(diff <= 1e-8 * norm, f"solvers differ by {diff / norm:.2e} relative")
    for q in (qa, qa.parent / "qe-al"):
        expect(metrics(q)["constraint_residual_max"] <= 1e-9, f"{q}: max|Bf-C| too large")


def icosphere(levels):
    """Unit icosphere: vertices, faces (CCW outward)."""
    t = (1 + 5 ** 0.5) / 2
    V = [(-1, t, 0), (1, t, 0), (-1, -t, 0), (1, -t, 0), (0, -1, t), (0, 1, t), (0, -1, -t),
         (0, 1, -t), (t, 0, -1), (t, 0, 1), (-t, 0, -1), (-t, 0, 1)]
    V = [tuple(c / math.sqrt(sum(x * x for x in v)) for c in v) for v in V]
    F = [(0, 11, 5), (0, 5, 1), (0, 1, 7), (0, 7, 10), (0, 10, 11), (1, 5, 9), (5, 11, 4),
         (11, 10, 2), (10, 7, 6), (7, 1, 8), (3, 9, 4), (3, 4, 2), (3, 2, 6), (3, 6, 8), (3, 8, 9),
         (4, 9, 5), (2, 4, 11), (6, 2, 10), (8, 6, 7), (9, 8, 1)]
    for _ in range(levels):
        mid, nf = {}, []

        def m(a, b):
            key = (min(a, b), max(a, b))
            if key not in mid:
                p = [(x + y) / 2 for x, y in zip(V[a], V[b])]
                s = math.sqrt(sum(x * x for x in p))
                V.append(tuple(x / s for x in p))
                mid[key] = len(V) - 1
            return mid[key]

        for a, b, c in F:
            ab, bc, ca = m(a, b), m(b, c), m(c, a)
            nf += [(a, ab, ca), (b, bc, ab), (c, ca, bc), (ab, bc, ca)]
        F = nf
    return V, F


def case_sphere_eigen_mode_finds_laplace_eigenvalue():
    V, F = icosphere(4)  # 2562 vertices
    mesh = harness.OUT / "sphere.off"
    mesh.write_text("OFF\n%d %d 0\n" % (len(V), len(F)) +
                    "".join("%.17g %.17g %.17g\n" % v for v in V) +
                    "".join("3 %d %d %d\n" % f for f in F))
    # The normalised sphere is the unit sphere: eigenvalues -l(l+1); -12 is l = 3 (7-fold).
    prep, ops, qe = pipeline("sphere", -11.0, "--feature-angle", "0", "--refine", "none", mesh=mesh)
    m = metrics(qe)
    expect_equal(m["mode"], "eigen", "mode on a closed surface without features")
    # Normalisation scales the unit sphere to radius s: eigenvalues -l(l+1)/s^2.
    expected = -12.0 / metrics(prep)["normalise_scale"] ** 2
    expect(abs(m["eigenvalue"] - expected) < 0.01 * abs(expected),
           f"eigenvalue {m['eigenvalue']} is not within 1% of {expected}")


def midpoint_subdivision(src, dst, levels):
    """The triangle mesh `src` (OFF) with every triangle split `levels` times into four at its edge
    midpoints, written to `dst`: the new triangles are similar to their parent, so h halves per
    level while the mesh keeps its kind (angles, valences of the old vertices), and the input's
    vertices come first, so states on different levels compare on them directly."""
    tokens = src.read_text().split()
    nv, nf = int(tokens[1]), int(tokens[2])
    V = [tuple(float(x) for x in tokens[4 + 3 * i:7 + 3 * i]) for i in range(nv)]
    at = 4 + 3 * nv
    F = [tuple(int(x) for x in tokens[at + 4 * i + 1:at + 4 * i + 4]) for i in range(nf)]
    for _ in range(levels):
        mid = {}

        def m(a, b):
            key = (a, b) if a < b else (b, a)
            if key not in mid:
                mid[key] = len(V)
                V.append(tuple(0.5 * (p + q) for p, q in zip(V[a], V[b])))
            return mid[key]
        G = []
        for a, b, c in F:
            ab, bc, ca = m(a, b), m(b, c), m(c, a)
            G += [(a, ab, ca), (ab, b, bc), (ca, bc, c), (ab, bc, ca)]
        F = G
    dst.write_text(f"OFF\n{len(V)} {len(F)} 0\n" + "".join(f"{x!r} {y!r} {z!r}\n" for x, y, z in V)
                   + "".join(f"3 {a} {b} {c}\n" for a, b, c in F))
    return dst


def refined_level(lam, level):
    """prep (no refinement) -> ops -> qe -> msc on examples/square subdivided `level` times; returns
    f and the number of critical points."""
    out = harness.OUT / f"level{level}"
    mesh = harness.example("square")
    if level > 0:
        out.mkdir(parents=True, exist_ok=True)
        mesh = midpoint_subdivision(mesh, out / "square.off", level)
    prep, ops, qe, msc = (out / s for s in ("prep", "ops", "qe", "msc"))
    run("prep-features", "--mesh", mesh, "--out", prep, "--lambda", lam, "--refine", "none")
    run("build-operators", "--in", prep, "--out", ops)
    run("solve-qe", "--in", ops, "--out", qe)
    run("extract-msc", "--in", qe, "--out", msc)
    m = metrics(msc)
    return array(qe, "f"), m["n_minima"] + m["n_saddles"] + m["n_maxima"]


def normalised_shape_change(f, g):
    """|| f/||f|| - s g/||g|| || over the first len(f) vertices (s = +-1, the closer sign)."""
    g = g[:len(f)]
    n_f, n_g = math.sqrt(sum(x * x for x in f)), math.sqrt(sum(x * x for x in g))
    s = 1.0 if sum(x * y for x, y in zip(f, g)) >= 0 else -1.0
    return math.sqrt(sum((x / n_f - s * y / n_g) ** 2 for x, y in zip(f, g)))


def check_refinement(lam):
    """Off-eigenvalue lambda: the amplitude depends on the mesh, the normalised shape must not.
    Three nested levels (examples/square, then split 1:4 once and twice: 16k, 64k, 254k vertices),
    compared on the shipped mesh's vertices: the number of critical points stays the same and the
    shape's change from level to level shrinks (bench/RESULTS.md has a fourth level)."""
    (f0, n0), (f1, n1), (f2, n2) = (refined_level(lam, level) for level in range(3))
    d01, d12 = normalised_shape_change(f0, f1), normalised_shape_change(f1[:len(f0)], f2)
    print(f"lambda {lam}: critical points {n0} -> {n1} -> {n2}, normalised shape change "
          f"{d01:.4f} -> {d12:.4f}")
    expect_equal((n1, n2), (n0, n0), f"lambda {lam}: critical points on levels 1 and 2")
    expect(d12 < 0.75 * d01, f"lambda {lam}: shape change {d01:.4f} -> {d12:.4f}, not converging")


@harness.expected_failure("the paper's Fig. 7 case: 1.3% from the double eigenvalue 20 pi^2 the QE "
                          "without vibration enhancement has weak critical points, 117 -> 107")
def case_square_off_eigenvalue_converges_under_refinement_m200():
    check_refinement(-200.0)


def case_square_off_eigenvalue_converges_under_refinement_m400():
    check_refinement(-400.0)


def case_square_off_eigenvalue_converges_under_refinement_m1000():
    check_refinement(-1000.0)


def case_long_factorisation_is_announced_unless_quiet():
    """Beetle's KKT matrix (146k rows, UMFPACK's bound about 2 s) gets one line before its
    factorisation, from the symbolic analysis, and so may its K (16 GFlop, about 1.1 s with
    al-cholmod); --quiet drops it; the square's K (0.7 GFlop) gets none; the state written is the
    same bytes either way."""
    out = harness.OUT / "beetle"
    run("prep-features", "--mesh", harness.example("beetle"), "--out", out / "prep",
        "--lambda", -8600)
    run("build-operators", "--in", out / "prep", "--out", out / "ops")
    kkt = ["--solver", "kkt-umfpack"]
    loud = run("solve-qe", "--in", out / "ops", "--out", out / "qe", *kkt)
    quiet = run("solve-qe", "--in", out / "ops", "--out", out / "qe-quiet", "--quiet", *kkt)
    lines = [l for l in loud.stderr.splitlines() if l.startswith("solve-qe: factorising")]
    expect_equal(len(lines), 1, f"factorisation lines in {loud.stderr!r}")
    expect("the KKT matrix" in lines[0] and "by UMFPACK LU: at most" in lines[0],
           f"the line does not say what is factorised: {lines[0]!r}")
    seconds = float(lines[0].split("about ")[1].split(" s")[0])
    expect(seconds > 1.0, f"an estimate of {seconds} s is announced: {lines[0]!r}")
    expect_equal(quiet.stderr, "", "solve-qe --quiet stderr")
    expect((out / "qe" / "f.npy").read_bytes() == (out / "qe-quiet" / "f.npy").read_bytes(),
           "f.npy differs with and without --quiet")
    al = run("solve-qe", "--in", out / "ops", "--out", out / "qe-al")
    lines = [l for l in al.stderr.splitlines() if l.startswith("solve-qe: factorising")]
    expect(len(lines) <= 1 and all("K = H + rho B^T B" in l and "CHOLMOD supernodal" in l
                                   for l in lines), f"al-cholmod: {lines}")
    _, _, qe = pipeline("square", -(4 * math.pi) ** 2)
    small = run("solve-qe", "--in", qe.parent / "ops", "--out", qe.parent / "qe-again")
    expect("factorising" not in small.stderr, f"square: {small.stderr!r}")
