"""Bad input to prep-features: each case exits 2 with one error line naming the problem and
leaves no output directory (Foundation issue, 'Meshes')."""
import pathlib

from harness import OUT, expect, expect_equal, metrics, run
import harness

TRI = "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n"
SQUARE2 = "OFF\n4 2 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n3 0 1 2\n3 0 2 3\n"


def expect_rejected(name: str, text, keyword: str, *extra, suffix=".off", write=True):
    """Writes `text` to a file, runs prep-features on it and checks the rejection."""
    out = harness.OUT
    mesh = out / f"{name}{suffix}"
    if write:
        if isinstance(text, bytes):
            mesh.write_bytes(text)
        else:
            mesh.write_text(text)
    state = out / f"{name}.state"
    r = run("prep-features", "--mesh", mesh, "--out", state, "--target-quads", 10, *extra,
            check=False)
    expect_equal(r.code, 2, f"{name}: exit status (stderr: {r.stderr.strip()})")
    errors = r.error_lines()
    expect_equal(len(errors), 1, f"{name}: number of error lines in {r.stderr!r}")
    expect(keyword.lower() in errors[0].lower(), f"{name}: error line {errors[0]!r} lacks {keyword!r}")
    expect(not state.exists(), f"{name}: {state} exists after a rejected input")
    leftovers = [p for p in out.iterdir() if p.name.startswith(f".{name}.state")]
    expect(not leftovers, f"{name}: temporary directories left: {leftovers}")
    return errors[0]


def case_missing_file():
    expect_rejected("missing", None, "no such file", write=False)


def case_empty_file():
    expect_rejected("empty", "", "empty")


def case_unknown_format():
    expect_rejected("unknown", TRI, "unknown mesh format", suffix=".xyz")


def case_off_parse_error_names_the_line():
    line = expect_rejected("parse", "OFF\n3 1 0\n0 0 0\n1 zero 0\n0 1 0\n3 0 1 2\n", ":4")
    expect("parse.off" in line, f"error line does not name the file: {line}")


def case_obj_parse_error_names_the_line():
    expect_rejected("parseobj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 x\n", ":4", suffix=".obj")


def case_nan_coordinate():
    expect_rejected("nan", TRI.replace("1 0 0", "nan 0 0"), "non-finite")


def case_inf_coordinate():
    expect_rejected("inf", TRI.replace("0 1 0", "0 inf 0"), "non-finite")


def case_face_index_out_of_range():
    expect_rejected("range", TRI.replace("3 0 1 2", "3 0 1 7"), "vertex 7")


def case_face_with_two_vertices():
    expect_rejected("twoverts", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n2 0 1\n", "has 2 vertices")


def case_repeated_index():
    expect_rejected("repeated", TRI.replace("3 0 1 2", "3 0 1 1"), "repeated")


def case_non_manifold_edge():
    text = ("OFF\n5 3 0\n0 0 0\n1 0 0\n0 1 0\n0 -1 0\n0 0 1\n"
            "3 0 1 2\n3 1 0 3\n3 0 1 4\n")
    expect_rejected("nmedge", text, "non-manifold edge")


def case_non_manifold_vertex():
    # Two triangles touching only at vertex 0 (a bow tie).
    text = "OFF\n5 2 0\n0 0 0\n1 0 0\n1 1 0\n-1 0 0\n-1 -1 0\n3 0 1 2\n3 0 3 4\n"
    expect_rejected("nmvertex", text, "non-manifold vertex")


def case_zero_area_face():
    text = "OFF\n4 2 0\n0 0 0\n1 0 0\n2 0 0\n0 1 0\n3 0 1 3\n3 0 2 1\n"
    expect_rejected("zeroarea", text, "zero area")


def case_inconsistent_orientation():
    expect_rejected("orient", SQUARE2.replace("3 0 2 3", "3 0 3 2"), "orient")


def case_moebius_strip_is_not_orientable():
    """Without --repair the error names the impossibility, rather than offering --repair."""
    moebius = harness.off_text(*harness.shapes().SHAPES["mobius"]())
    expect_rejected("moebius", moebius, "not orientable")
    expect_rejected("moebius_repair", moebius, "not orientable", "--repair")


def case_unwelded_triangle_soup_is_named():
    """Each triangle with its own three vertices (as some exporters write OBJ) falls into one part
    per triangle; the error says the triangles are not joined and that --repair merges them,
    rather than offering to drop the parts as too small."""
    soup = ("OFF\n6 2 0\n0 0 0\n1 0 0\n1 1 0\n0 0 0\n1 1 0\n0 1 0\n"
            "3 0 1 2\n3 3 4 5\n")
    error = expect_rejected("unwelded", soup, "not joined")
    expect("--repair merges" in error, f"unwelded: {error!r} does not offer --repair")
    out = harness.OUT / "unwelded.repaired"
    run("prep-features", "--mesh", harness.OUT / "unwelded.off", "--out", out, "--repair")
    expect_equal(metrics(out)["n_vertices"] >= 4, True, "unwelded: repaired and prepared")


def case_bad_parameters():
    sq = harness.example("square")
    for args, word in [(["--lambda", "5"], "--lambda"), (["--target-quads", "0"], "--target-quads"),
                       (["--density", "featuredist:abc"], "featuredist"),
                       (["--feature-angle", "200"], "--feature-angle"),
                       (["--refine", "maybe"], "--refine"), (["--no-such-option"], "no-such-option")]:
        state = harness.OUT / "param.state"
        r = run("prep-features", "--mesh", sq, "--out", state, *args, check=False)
        expect_equal(r.code, 2, f"{args}: exit status ({r.stderr.strip()})")
        errs = r.error_lines()
        expect(len(errs) == 1 and word in errs[0], f"{args}: error lines {errs}")
        expect(not state.exists(), f"{args}: state written")


def case_bad_density_file():
    out = harness.OUT
    (out / "short.txt").write_text("1\n2\n3\n")
    expect_rejected("densshort", SQUARE2, "4", "--density", f"file:{out / 'short.txt'}")
    (out / "neg.txt").write_text("1\n-2\n3\n4\n")
    expect_rejected("densneg", SQUARE2, "vertex", "--density", f"file:{out / 'neg.txt'}")


def case_bad_feature_file():
    out = harness.OUT
    (out / "feat.txt").write_text("# comment\n0 1\n0 x\n")
    line = expect_rejected("featbad", SQUARE2, "feat.txt:3", "--features", out / "feat.txt")


def case_repair_fixes_what_it_can():
    # A square of two triangles with a duplicated corner vertex and a flipped second face.
    text = "OFF\n5 2 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n0 0 0\n3 0 1 2\n3 4 3 2\n"
    mesh = harness.OUT / "repairable.off"
    mesh.write_text(text)
    state = harness.OUT / "repairable.state"
    r = run("prep-features", "--mesh", mesh, "--out", state, "--target-quads", 4, check=False)
    expect_equal(r.code, 2, "without --repair the flipped face is an error")
    run("prep-features", "--mesh", mesh, "--out", state, "--target-quads", 4, "--repair")
    changes = harness.metrics(state)["mesh_changes"]
    expect_equal(changes["merged_coincident_vertices"], 1, "merged vertices")
    expect_equal(changes["flipped_faces"], 1, "flipped faces")
    expect(len(changes["changes"]) >= 2, f"changes listed: {changes['changes']}")


def square_with_speck(name):
    """A unit square of 8 x 8 squares (128 triangles) and, far off, one tiny triangle: an assembly
    with a loose speck that no quad can cover at 10 quads."""
    n = 8
    V = [(i / n, j / n, 0) for j in range(n + 1) for i in range(n + 1)]
    F = []
    for j in range(n):
        for i in range(n):
            a, b, c, d = j * (n + 1) + i, j * (n + 1) + i + 1, (j + 1) * (n + 1) + i + 1, \
                (j + 1) * (n + 1) + i
            F += [(a, b, c), (a, c, d)]
    base = len(V)
    V += [(3, 3, 0), (3.01, 3, 0), (3, 3.01, 0)]
    F.append((base, base + 1, base + 2))
    mesh = harness.OUT / f"{name}.off"
    mesh.write_text("OFF\n%d %d 0\n" % (len(V), len(F)) +
                    "".join("%.17g %.17g %.17g\n" % v for v in V) +
                    "".join("3 %d %d %d\n" % f for f in F))
    return mesh


def case_part_too_small_for_the_element_size():
    # Without --repair: one error line naming the part, what it would get and what to do (it
    # reached build-operators before: "derivative stencil at vertex 81: 3 points ... do not
    # determine a quadratic").
    square_with_speck("speck")
    line = expect_rejected("speck", None, "part 2 of 2", write=False)
    for words in ("1 triangle", "open", "quads", "--repair"):
        expect(words in line, f"speck: {words!r} not in {line!r}")


def case_repair_drops_parts_too_small_for_the_element_size():
    mesh = square_with_speck("speck_repaired")
    state = harness.OUT / "speck_repaired.state"
    run("prep-features", "--mesh", mesh, "--out", state, "--target-quads", 10, "--repair")
    m = harness.metrics(state)
    changes = m["mesh_changes"]
    expect_equal(changes["dropped_small_parts"], 1, "dropped parts")
    expect_equal(changes["dropped_unreferenced_vertices"], 3, "the speck's vertices")
    expect(any("too small for the element size" in c for c in changes["changes"]),
           f"changes listed: {changes['changes']}")
    expect_equal(m["n_input_faces"], 129, "input faces counted as read")
    expect_equal(m["n_boundary_loops"], 1, "the square's boundary alone")
    # build-operators stopped at the speck before (a stencil of 3 points); now it runs.
    run("build-operators", "--in", state, "--out", harness.OUT / "speck_repaired.ops")


def case_thin_walls_of_slivers_name_the_remedy():
    """A 10 x 5 x 0.2 sheet made by squashing a 30 x 30-per-face cube grid: its four walls are
    slivers (angles of 2.3 degrees, 5.7% of the area, below the 10% that --refine auto remeshes).
    build-operators cannot fit a stencil across such a wall; it exits 3 (numerical) and names the
    remedy, --refine remesh, with which the operators build (docs/DESIGN.md "Remeshing slivers")."""
    from test_quad import unit_cube
    V, F = unit_cube(30)
    mesh = OUT / "sheet.off"
    mesh.write_text("OFF\n%d %d 0\n" % (len(V), len(F)) +
                    "".join("%.17g %.17g %.17g\n" % (10 * x, 5 * y, 0.2 * z) for x, y, z in V) +
                    "".join("3 %d %d %d\n" % f for f in F))
    run("prep-features", "--mesh", mesh, "--out", OUT / "sheet.prep")
    r = run("build-operators", "--in", OUT / "sheet.prep", "--out", OUT / "sheet.ops", check=False)
    expect_equal(r.code, 3, f"sheet: build-operators' exit status (stderr: {r.stderr.strip()})")
    errors = r.error_lines()
    expect_equal(len(errors), 1, f"sheet: error lines in {r.stderr!r}")
    expect("--refine remesh" in errors[0], f"sheet: {errors[0]!r} names no remedy")
    expect(not (OUT / "sheet.ops").exists(), "sheet: an ops state after the failure")
    run("prep-features", "--mesh", mesh, "--out", OUT / "sheet-remeshed.prep", "--refine", "remesh")
    run("build-operators", "--in", OUT / "sheet-remeshed.prep", "--out", OUT / "sheet-remeshed.ops")
