#!/usr/bin/env python3
"""Runs one integration case: run.py <file> <case> calls case_<case>() in tests/cases/<file>.py.

Each case gets a fresh directory SPECQUAD_TEST_OUT/<file>.<case>/ (kept after the run so the
manifest validator and a curious developer can look at it).
"""
import importlib
import os
import pathlib
import shutil
import sys

sys.path.insert(0, str(pathlib.Path(__file__).parent))
import harness  # noqa: E402

if __name__ == "__main__":
    file, case = sys.argv[1], sys.argv[2]
    out = pathlib.Path(os.environ["SPECQUAD_TEST_OUT"]) / f"{file}.{case}"
    shutil.rmtree(out, ignore_errors=True)
    out.mkdir(parents=True)
    harness.OUT = out
    module = importlib.import_module(file)
    getattr(module, f"case_{case}")()
    print(f"{file}.{case}: ok")
