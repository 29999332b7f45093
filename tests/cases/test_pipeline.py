"""Makefile.pipeline: runs the built stages, reruns only what changed (Foundation issue)."""
import os
import subprocess

from harness import expect, expect_equal
import harness


def make(*args):
    build = harness.BIN.parent
    cmd = ["make", "-f", "Makefile.pipeline", f"BUILD={build}", f"OUT={harness.OUT}", *args]
    p = subprocess.run(cmd, cwd=harness.SOURCE, capture_output=True, text=True, timeout=600)
    expect_equal(p.returncode, 0, f"{' '.join(cmd)} failed:\n{p.stdout}\n{p.stderr}")
    return p.stdout + p.stderr


def case_square_runs_built_stages_and_names_the_missing_one():
    out = make("MODEL=square")
    expect((harness.OUT / "square" / "prep" / "manifest.json").exists(), f"no prep state:\n{out}")
    expect("not built yet" in out or "done" in out, f"no word on the missing stage:\n{out}")
    m = harness.metrics(harness.OUT / "square" / "prep")
    expect(abs(m["lambda"] + 157.91367041742973) < 1e-9, f"example's LAMBDA not used: {m['lambda']}")


def case_rerun_only_what_changed():
    make("MODEL=star")
    stamp = (harness.OUT / "star" / "prep" / "manifest.json").stat().st_mtime_ns
    out = make("MODEL=star")
    expect("--mesh" not in out, f"an unchanged stage reran:\n{out}")
    expect_equal((harness.OUT / "star" / "prep" / "manifest.json").stat().st_mtime_ns, stamp,
                 "prep state rewritten")
    make("MODEL=star", "LAMBDA=-900")
    m = harness.metrics(harness.OUT / "star" / "prep")
    expect_equal(m["lambda"], -900.0, "changed LAMBDA did not rerun prep")


def case_input_names_the_model():
    mesh = harness.OUT / "mypart.off"
    mesh.write_bytes(harness.example("square").read_bytes())
    make(f"INPUT={mesh}", "QUADS=100")
    m = harness.metrics(harness.OUT / "mypart" / "prep")
    expect(abs(m["target_quads"] - 100) < 1e-9, f"QUADS not used: {m['target_quads']}")
