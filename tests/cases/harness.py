"""Helpers for integration cases: run an executable, read a state, assert with clear messages."""
import json
import os
import pathlib
import struct
import subprocess

SOURCE = pathlib.Path(os.environ.get("SPECQUAD_SOURCE_DIR", "."))
BIN = pathlib.Path(os.environ.get("SPECQUAD_BIN", "build/bin"))
OUT = pathlib.Path(".")  # set by run.py to this case's directory


def example(model: str) -> pathlib.Path:
    return SOURCE / "examples" / model / f"{model}.off"


class Result:
    def __init__(self, proc):
        self.code = proc.returncode
        self.stdout = proc.stdout
        self.stderr = proc.stderr

    def error_lines(self):
        return [l for l in self.stderr.splitlines() if "error:" in l]


def run(exe: str, *args, env=None, check=True, timeout=600) -> Result:
    full_env = dict(os.environ)
    if env:
        full_env.update(env)
    proc = subprocess.run([str(BIN / exe), *map(str, args)], capture_output=True, text=True,
                          env=full_env, timeout=timeout)
    r = Result(proc)
    if check and r.code != 0:
        raise AssertionError(f"{exe} {' '.join(map(str, args))} exited {r.code}:\n{r.stderr}")
    return r


def manifest(state: pathlib.Path) -> dict:
    return json.loads((state / "manifest.json").read_text())


def metrics(state: pathlib.Path) -> dict:
    return manifest(state)["metrics"]


def load_npy(path: pathlib.Path):
    """Minimal .npy reader (no numpy needed): returns (dtype descr, shape, flat list)."""
    data = path.read_bytes()
    assert data[:6] == b"\x93NUMPY", f"{path}: not a .npy file"
    major = data[6]
    hlen = struct.unpack("<H", data[8:10])[0] if major == 1 else struct.unpack("<I", data[8:12])[0]
    start = 10 if major == 1 else 12
    header = eval(data[start:start + hlen].decode("latin1"))  # a Python dict literal by spec
    descr, shape = header["descr"], header["shape"]
    fmt = {"<f8": "d", "<f4": "f", "<i4": "i", "<i8": "q", "|u1": "B", "<u4": "I"}[descr]
    n = 1
    for s in shape:
        n *= s
    body = data[start + hlen:]
    values = list(struct.unpack("<" + fmt * n, body[:n * struct.calcsize(fmt)]))
    return descr, tuple(shape), values


def save_npy(path: pathlib.Path, values, shape, descr: str):
    """Minimal .npy writer (no numpy needed): flat C-order `values` of `shape`, dtype `descr`
    ('<f8', '<i4' or '|u1'). Returns the numpy dtype name the manifest records."""
    fmt = {"<f8": "d", "<i4": "i", "|u1": "B"}[descr]
    shape_text = "(" + ", ".join(str(s) for s in shape) + ("," if len(shape) == 1 else "") + ")"
    header = f"{{'descr': '{descr}', 'fortran_order': False, 'shape': {shape_text}, }}"
    header += " " * ((64 - (10 + len(header) + 1) % 64) % 64) + "\n"
    body = struct.pack("<" + fmt * len(values), *values)
    path.write_bytes(b"\x93NUMPY\x01\x00" + struct.pack("<H", len(header)) + header.encode("latin1") + body)
    return {"<f8": "float64", "<i4": "int32", "|u1": "uint8"}[descr]


def expect(cond: bool, message: str):
    if not cond:
        raise AssertionError(message)


def expect_equal(actual, expected, what: str):
    if actual != expected:
        raise AssertionError(f"{what}: expected {expected!r}, got {actual!r}")


def expected_failure(reason: str):
    """Marks a case that is known not to pass yet: a failure is reported (with the reason) but
    does not fail the suite; an unexpected pass fails it, so the mark gets removed."""
    def wrap(fn):
        def run_case():
            try:
                fn()
            except AssertionError as e:
                print(f"expected failure ({reason}): {e}")
                return
            raise AssertionError(f"{fn.__name__} passed but is marked as an expected failure "
                                 f"({reason}): remove the mark")
        run_case.__name__ = fn.__name__
        return run_case
    return wrap


def shapes():
    """scripts/make_shapes.py as a module: SHAPES[name]() gives (vertices, faces)."""
    import importlib.util
    spec = importlib.util.spec_from_file_location("make_shapes", SOURCE / "scripts" / "make_shapes.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def off_text(V, F):
    """(vertices, triangles) as OFF text."""
    return ("OFF\n%d %d 0\n" % (len(V), len(F)) + "".join("%.17g %.17g %.17g\n" % tuple(v) for v in V) +
            "".join("3 %d %d %d\n" % tuple(f) for f in F))
