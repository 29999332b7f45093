"""States on disk: atomic commit under a crash, stale-input refusal, qstate (Foundation issue)."""
import math
import xml.etree.ElementTree as ET

from harness import expect, expect_equal, run
import harness


def prep_star(state):
    run("prep-features", "--mesh", harness.example("star"), "--out", state, "--lambda", -1200)


def case_killed_mid_write_leaves_no_state():
    state = harness.OUT / "prep"
    r = run("prep-features", "--mesh", harness.example("star"), "--out", state, "--lambda", -1200,
            env={"SPECQUAD_FAULT_AFTER": "r"}, check=False)
    expect_equal(r.code, -9, "the stage did not die by SIGKILL")
    expect(not state.exists(), "a killed stage left a state directory")
    # The half-written temporary sibling is cleaned by the next run, which then succeeds.
    prep_star(state)
    expect((state / "manifest.json").exists(), "rerun after the crash did not write a state")
    leftovers = [p.name for p in harness.OUT.iterdir() if p.name.startswith(".prep.tmp")]
    expect_equal(leftovers, [], "stale temporary directories")


def case_killed_rerun_keeps_previous_state():
    state = harness.OUT / "prep"
    prep_star(state)
    before = (state / "manifest.json").read_bytes()
    r = run("prep-features", "--mesh", harness.example("square"), "--out", state, "--lambda", -200,
            env={"SPECQUAD_FAULT_AFTER": "F"}, check=False)
    expect_equal(r.code, -9, "the stage did not die by SIGKILL")
    expect_equal((state / "manifest.json").read_bytes(), before, "old state damaged by a crash")


def case_edited_file_is_reported_by_name():
    state = harness.OUT / "prep"
    prep_star(state)
    ok = run("qstate", "verify", state)
    expect("ok" in ok.stdout + ok.stderr, f"verify of an intact state: {ok.stdout}{ok.stderr}")
    data = bytearray((state / "r.npy").read_bytes())
    data[-1] ^= 0x01
    (state / "r.npy").write_bytes(bytes(data))
    r = run("qstate", "verify", state, check=False)
    expect_equal(r.code, 2, "verify of an edited state")
    expect("r.npy" in r.stdout + r.stderr, f"verify does not name r.npy: {r.stdout}{r.stderr}")
    v = run("qstate", "vtu", state, harness.OUT / "x.vtu", check=False)
    expect_equal(v.code, 2, "qstate vtu on an edited state")
    expect("r.npy" in v.stderr, f"vtu error does not name r.npy: {v.stderr}")


def case_edited_input_mesh_is_reported():
    mesh = harness.OUT / "star.off"
    mesh.write_bytes(harness.example("star").read_bytes())
    state = harness.OUT / "prep"
    run("prep-features", "--mesh", mesh, "--out", state, "--lambda", -1200)
    with open(mesh, "a") as f:
        f.write("\n")
    r = run("qstate", "verify", state, check=False)
    expect_equal(r.code, 2, "verify after the input mesh changed")
    expect("star.off" in r.stdout + r.stderr, f"verify does not name star.off: {r.stdout}{r.stderr}")


def case_qstate_info_and_vtu():
    state = harness.OUT / "prep"
    prep_star(state)
    info = run("qstate", "info", state).stdout
    n = harness.metrics(state)["n_vertices"]
    for word in ("prep-features", "curve_edges", "float64", f"({n}, 3)", "lambda", "n_corners", "peak"):
        expect(word in info, f"qstate info lacks {word!r}:\n{info}")
    vtu = harness.OUT / "prep.vtu"
    run("qstate", "vtu", state, vtu)
    piece = ET.parse(vtu).getroot().find("UnstructuredGrid/Piece")
    m = harness.metrics(state)
    expect_equal(int(piece.get("NumberOfPoints")), m["n_vertices"], "vtu points")
    expect_equal(int(piece.get("NumberOfCells")), m["n_faces"], "vtu cells")
    names = {a.get("Name") for a in piece.find("PointData")}
    for n in ("r", "vertex_tag", "vertex_curve"):
        expect(n in names, f"vtu point data lacks {n}: {names}")


def case_manifest_records_inputs_and_outputs():
    state = harness.OUT / "prep"
    prep_star(state)
    doc = harness.manifest(state)
    expect_equal(list(doc.keys()), ["schema_version", "stage", "tool_version", "command",
                                    "parameters", "inputs", "outputs", "timings",
                                    "peak_memory_bytes", "metrics"], "top-level keys")
    import hashlib
    mesh_in = [i for i in doc["inputs"] if i["name"] == "mesh"][0]
    expect_equal(mesh_in["sha256"], hashlib.sha256(harness.example("star").read_bytes()).hexdigest(),
                 "recorded mesh hash")
    for o in doc["outputs"]:
        expect_equal(o["sha256"], hashlib.sha256((state / o["file"]).read_bytes()).hexdigest(),
                     f"hash of {o['file']}")
    expect(doc["peak_memory_bytes"] > 1 << 20, "peak memory not recorded")
    expect(doc["timings"]["total"] > 0, "no total time")
