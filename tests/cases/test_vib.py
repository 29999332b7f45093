"""enhance-vibration (vibration issue): the paper's Figure 7 case, a disk, --iters 0."""
from harness import expect, expect_equal, metrics, run
import harness


def chain(model, lam, *vib_args, prep_args=()):
    """prep -> ops -> qe -> vib, and extract-msc on both qe and vib; returns the states' dirs."""
    out = harness.OUT / model
    s = {k: out / k for k in ("prep", "ops", "qe", "vib", "msc_qe", "msc_vib")}
    run("prep-features", "--mesh", harness.example(model), "--lambda", lam, "--out", s["prep"],
        *prep_args)
    run("build-operators", "--in", s["prep"], "--out", s["ops"])
    run("solve-qe", "--in", s["ops"], "--out", s["qe"])
    run("enhance-vibration", "--in", s["qe"], "--out", s["vib"], *vib_args)
    run("extract-msc", "--in", s["qe"], "--out", s["msc_qe"])
    run("extract-msc", "--in", s["vib"], "--out", s["msc_vib"])
    return s


def defects(m):
    """Non-quad cells plus interior irregular nodes of an msc state's metrics."""
    return m["n_cells"] - m["n_quad_cells"] + m["n_irregular_interior_nodes"]


def report(model, v, before, after):
    print(f"{model}: E {v['energy_start']:.4g} -> {v['energy_end']:.4g} "
          f"(e_l {v['e_l_start']:.3g} -> {v['e_l_end']:.3g}, e_a {v['e_a_start']:.3g} -> "
          f"{v['e_a_end']:.3g}, penalty {v['penalty_start']:.3g} -> {v['penalty_end']:.3g}), "
          f"{v['iterations']} iterations, factor {v['factor_seconds']:.3g} s, "
          f"max|Bf-C| {v['constraint_residual_max']:.3g}")
    for stat in ("min", "p05", "mean"):
        print(f"  amplitude ratio {stat}: {v[f'amplitude_ratio_{stat}_before']:.4f} -> "
              f"{v[f'amplitude_ratio_{stat}_after']:.4f}")
    for name, m in (("qe", before), ("vib", after)):
        print(f"  msc of {name}: {m['n_cells']} cells, {m['n_quad_cells']} quads, "
              f"{m['n_irregular_interior_nodes']} irregular interior nodes, "
              f"{m['n_minima']}/{m['n_saddles']}/{m['n_maxima']} min/saddle/max")


def check_history(v):
    h = v["energy_history"]
    expect_equal(len(h), v["iterations"] + 1, "energy_history entries")
    for a, b in zip(h, h[1:]):
        expect(b["energy"] <= a["energy"], f"E rose at iteration {b['iteration']}: {a} -> {b}")
    expect(abs(h[0]["e_l"] - 1.0) < 1e-9, f"e_l is normalised to 1 at the start, got {h[0]}")


def case_square_lambda200_fig7():
    s = chain("square", -200)
    v, before, after = metrics(s["vib"]), metrics(s["msc_qe"]), metrics(s["msc_vib"])
    report("square -200", v, before, after)
    check_history(v)
    expect_equal(v["iterations"], 10, "iterations")
    expect(v["energy_end"] < 0.9 * v["energy_start"], "E must visibly fall with the default weights")
    expect(v["amplitude_ratio_min_after"] > v["amplitude_ratio_min_before"], "ratio min must rise")
    expect(v["amplitude_ratio_p05_after"] > v["amplitude_ratio_p05_before"], "ratio p05 must rise")
    expect(defects(after) < defects(before),
           f"non-quad cells + irregular interior nodes must fall: {defects(before)} -> "
           f"{defects(after)}")


def case_disk_angular_vibration():
    # The paper's disk (sec. 3.4), without the seam prep-features adds across a round disk
    # (symmetry_seams.hpp): its QE vibrates mostly radially, and enhancement adds the angular waves.
    s = chain("disk", -600, prep_args=("--no-disk-seams",))
    v, before, after = metrics(s["vib"]), metrics(s["msc_qe"]), metrics(s["msc_vib"])
    report("disk -600", v, before, after)
    check_history(v)
    expect(v["amplitude_ratio_mean_after"] > 2 * v["amplitude_ratio_mean_before"],
           "the angular direction must vibrate too (mean ratio at least doubles)")
    expect(v["amplitude_ratio_p05_after"] > 2 * v["amplitude_ratio_p05_before"],
           "ratio p05 must at least double")
    expect(after["n_cells"] > before["n_cells"], "more cells once the field vibrates angularly")
    expect_equal(after["n_cells"] - after["n_quad_cells"], 0, "non-quad cells after enhancement")


def case_iters0_passes_f_through():
    out = harness.OUT / "square"
    run("prep-features", "--mesh", harness.example("square"), "--lambda", -200, "--out",
        out / "prep")
    run("build-operators", "--in", out / "prep", "--out", out / "ops")
    run("solve-qe", "--in", out / "ops", "--out", out / "qe")
    run("enhance-vibration", "--in", out / "qe", "--out", out / "vib", "--iters", 0)
    expect_equal((out / "vib" / "f.npy").read_bytes(), (out / "qe" / "f.npy").read_bytes(),
                 "f.npy bytes with --iters 0")
    v = metrics(out / "vib")
    expect_equal(v["iterations"], 0, "iterations")
    expect_equal(v["energy_start"], v["energy_end"], "energy with --iters 0")


def case_refuses_non_qe_state():
    out = harness.OUT / "square"
    run("prep-features", "--mesh", harness.example("square"), "--out", out / "prep")
    r = run("enhance-vibration", "--in", out / "prep", "--out", out / "vib", check=False)
    expect_equal(r.code, 2, "exit status for a prep state as input")
    expect(len(r.error_lines()) == 1, f"one error line, got {r.stderr!r}")
