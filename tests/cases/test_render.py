"""render on real states and on synthetic quad meshes: pixel facts of the PNG files it writes
(background where nothing is, the surface where it is, arcs/edges/markers/labels drawn), bad
options rejected with exit status 2 naming the option."""
import hashlib
import json
import pathlib
import struct
import tempfile
import zlib

import harness
from harness import expect, expect_equal, run


def read_png(path):
    """Minimal 8-bit RGB PNG decoder (what render writes): returns (width, height, rows of pixels)."""
    data = pathlib.Path(path).read_bytes()
    expect(data[:8] == b"\x89PNG\r\n\x1a\n", f"{path}: not a PNG")
    pos, idat, width, height = 8, b"", 0, 0
    while pos < len(data):
        n, kind = struct.unpack(">I4s", data[pos:pos + 8])
        body = data[pos + 8:pos + 8 + n]
        if kind == b"IHDR":
            width, height, depth, ctype = struct.unpack(">IIBB", body[:10])
            expect(depth == 8 and ctype == 2, f"{path}: not 8-bit RGB")
        elif kind == b"IDAT":
            idat += body
        pos += 12 + n
    raw, stride, rows, prev = zlib.decompress(idat), width * 3, [], bytearray(width * 3)
    for y in range(height):
        ftype, line = raw[y * (stride + 1)], bytearray(raw[y * (stride + 1) + 1:(y + 1) * (stride + 1)])
        for i in range(stride):
            a = line[i - 3] if i >= 3 else 0
            b, c = prev[i], prev[i - 3] if i >= 3 else 0
            if ftype == 1:
                line[i] = (line[i] + a) & 255
            elif ftype == 2:
                line[i] = (line[i] + b) & 255
            elif ftype == 3:
                line[i] = (line[i] + (a + b) // 2) & 255
            elif ftype == 4:
                p = a + b - c
                pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
                line[i] = (line[i] + (a if pa <= pb and pa <= pc else b if pb <= pc else c)) & 255
        rows.append([tuple(line[3 * x:3 * x + 3]) for x in range(width)])
        prev = line
    return width, height, rows


def count(rows, pred, box=None):
    x0, y0, x1, y1 = box or (0, 0, len(rows[0]), len(rows))
    return sum(1 for y in range(y0, y1) for x in range(x0, x1) if pred(rows[y][x]))


WHITE = (255, 255, 255)
dark = lambda p: sum(p) < 150  # noqa: E731


def square_msc():
    out = harness.OUT / "square"
    states = [out / s for s in ("prep", "ops", "qe", "msc")]
    run("prep-features", "--mesh", harness.example("square"), "--out", states[0], "--lambda", -158)
    run("build-operators", "--in", states[0], "--out", states[1])
    run("solve-qe", "--in", states[1], "--out", states[2])
    run("extract-msc", "--in", states[2], "--out", states[3])
    return states


def case_square_pictures():
    prep, _, qe, msc = square_msc()
    for what, state in (("qe", qe), ("qe", msc), ("density", prep), ("msc", msc)):
        png = harness.OUT / f"{what}-{state.name}.png"
        run("render", "--in", state, "--what", what, "--out", png, "--size", "400x300")
        w, h, rows = read_png(png)
        expect_equal((w, h), (400, 300), f"{png.name} size")
        for x, y in ((0, h - 1), (w - 1, h - 1)):
            expect_equal(rows[y][x], WHITE, f"{png.name} background at ({x}, {y})")
        # The square is planar: seen from the top, it fills the middle of the frame.
        expect(rows[h // 2 + 10][w // 2 - 40] != WHITE, f"{png.name}: no surface in the middle")
        expect(count(rows, dark, (0, 0, 120, 12)) > 30, f"{png.name}: no label in the corner")
        if state == msc:
            expect(count(rows, dark) > 1000, f"{png.name}: arcs not drawn")
            cyan = count(rows, lambda p: p[0] < 60 and p[1] > 170 and p[2] > 220)
            green = count(rows, lambda p: p[0] < 90 and p[1] > 170 and p[2] < 100)
            yellow = count(rows, lambda p: p[0] > 230 and p[1] > 200 and p[2] < 60)
            expect(cyan > 20 and green > 20 and yellow > 20,
                   f"{png.name}: node markers missing (cyan {cyan}, green {green}, yellow {yellow})")
    # Same input, same bytes.
    again = harness.OUT / "again.png"
    run("render", "--in", msc, "--what", "msc", "--out", again, "--size", "400x300")
    expect((harness.OUT / "msc-msc.png").read_bytes() == again.read_bytes(), "output not deterministic")


def write_grid_obj(path, n=4):
    """An n x n grid of unit quads in the plane z = 0."""
    lines = [f"v {i % (n + 1)} {i // (n + 1)} 0" for i in range((n + 1) ** 2)]
    for j in range(n):
        for i in range(n):
            a = j * (n + 1) + i + 1
            lines.append(f"f {a} {a + 1} {a + n + 2} {a + n + 1}")
    path.write_text("\n".join(lines) + "\n")


def case_quad_obj_picture():
    obj = harness.OUT / "grid.obj"
    write_grid_obj(obj)
    png = harness.OUT / "grid.png"
    run("render", "--mesh", obj, "--what", "quad", "--out", png, "--size", "300x300")
    w, h, rows = read_png(png)
    expect_equal(rows[0][w - 1], WHITE, "background")
    red = count(rows, lambda p: p[0] > 180 and p[1] < 80 and p[2] < 80)
    expect(red > 200, f"boundary not drawn in red ({red} pixels)")
    expect(count(rows, lambda p: abs(p[0] - p[2]) < 20 and 150 < p[0] < 230) > 5000, "no grey faces")
    edges = count(rows, lambda p: sum(p) < 450, (40, 60, w - 40, h - 40))  # faces: 613
    expect(edges > 300, f"no dark edges inside ({edges} pixels)")
    # No cracks between the two triangles of a quad: no background pixel inside the mesh.
    cracks = count(rows, lambda p: p == WHITE, (60, 90, w - 60, h - 60))
    expect_equal(cracks, 0, "background pixels inside the mesh")


def write_quad_state(dir):
    """A synthetic subdivide state: a 3 x 3 grid of quads bent into a roof (two slopes and a flat
    top), two of its boundary sides marked as curve edges."""
    V, Q = [], []
    for j in range(4):
        for i in range(4):
            V.append((i, j, 0.6 * (1.5 - abs(i - 1.5))))
    for j in range(3):
        for i in range(3):
            a = 4 * j + i
            Q.append((a, a + 1, a + 5, a + 4))
    edges = [(a, a + 1) for a in (0, 1, 2, 12, 13, 14)]
    arrays = {  # name: (flat values, shape, npy descr)
        "V": ([x for p in V for x in p], (16, 3), "<f8"),
        "Q": ([x for q in Q for x in q], (9, 4), "<i4"),
        "curve_edges": ([x for e in edges for x in e], (6, 2), "<i4"),
        "curve_edge_curve": ([0] * 6, (6,), "<i4"), "curve_kind": ([0], (1,), "|u1"),
        "corners": ([0, 3, 12, 15], (4,), "<i4"), "vertex_curve": ([-1] * 16, (16,), "<i4"),
    }
    dir.mkdir(parents=True)
    outputs = []
    for name, (values, shape, descr) in arrays.items():
        dtype = harness.save_npy(dir / f"{name}.npy", values, shape, descr)
        outputs.append({"name": name, "file": f"{name}.npy", "format": "npy", "dtype": dtype,
                        "shape": list(shape),
                        "sha256": hashlib.sha256((dir / f"{name}.npy").read_bytes()).hexdigest()})
    manifest = {"schema_version": "1.0", "stage": "subdivide", "tool_version": "test",
                "command": "", "parameters": {}, "inputs": [], "outputs": outputs,
                "timings": {}, "peak_memory_bytes": 0, "metrics": {}}
    (dir / "manifest.json").write_text(json.dumps(manifest))


def case_quad_state_picture():
    with tempfile.TemporaryDirectory() as tmp:  # not under test-out: no schema for it
        state = pathlib.Path(tmp) / "roof" / "quad"
        write_quad_state(state)
        png = harness.OUT / "roof.png"
        run("render", "--in", state, "--what", "quad", "--out", png, "--size", "400x300")
        w, h, rows = read_png(png)
        expect_equal(rows[h - 1][0], WHITE, "background")
        red = count(rows, lambda p: p[0] > 180 and p[1] < 80 and p[2] < 80)
        expect(red > 100, f"curve edges not drawn in red ({red} pixels)")
        # The roof's two slopes face the light differently: two clearly different greys.
        greys = {p for row in rows for p in row if abs(p[0] - p[2]) < 25 and 90 < p[0] < 250}
        expect(max(greys)[0] - min(greys)[0] > 20, "roof slopes are not shaded differently")


def case_bad_options():
    obj = harness.OUT / "grid.obj"
    write_grid_obj(obj)
    for args, option in ((["--size", "10x10"], "--size"), (["--size", "big"], "--size"),
                         (["--view", "sideways"], "--view"), (["--view", "0,120"], "--view"),
                         (["--supersample", "9"], "--supersample"), (["--what", "cake"], "--what")):
        base = ["--mesh", obj, "--out", harness.OUT / "x.png"]
        if "--what" not in args:
            base += ["--what", "quad"]
        r = run("render", *base, *args, check=False)
        expect_equal(r.code, 2, f"render {' '.join(args)} exit status")
        expect(option in r.stderr, f"render {' '.join(args)}: message does not name {option}: {r.stderr}")
    expect(not (harness.OUT / "x.png").exists(), "a picture was written despite bad options")
