"""The command line of every executable ("Pictures and the user's view" issue): --help documents
every option, with its unit and its default; an unknown option, and a value out of range, is one
error line naming the option (and the allowed range), exit status 2, and nothing is written.

The tables below are the options each executable defines; a new option must be added here, with
the words of its help that give its unit (the help check fails on an option it does not know)."""
import re

import harness
from harness import expect, expect_equal, run

COMMON = {"-h", "--help", "-q", "--quiet", "-v", "--verbose", "--version"}

# executable (or "qstate <subcommand>") -> {option or positional: phrase its help must contain
# (the unit, or what the number counts), or None}
OPTIONS = {
    "prep-features": {
        "--mesh": None, "--out": None, "--features": "vertex indices",
        "--feature-angle": "degrees", "--corner-angle": "degrees",
        "--min-fragment-length": "normalised units", "--min-feature-quads": "quad edges",
        "--corner-window": "quad edges", "--min-feature-separation": "quad edges",
        "--min-region-quads": "quad areas", "--density": "normalised units",
        "--lambda": "normalised surface", "--target-quads": "quad count",
        "--refine": None, "--refine-mu": "fraction of the target quad edge",
        "--max-vertices": "vertices", "--repair": None, "--tube-seams": None,
        "--no-tube-seams": None, "--disk-seams": None, "--no-disk-seams": None,
        "--layout-levels": "Catmull-Clark level",
    },
    "build-operators": {
        "--in": None, "--out": None, "--mass": None,
        "--max-stencil-condition": "dimensionless", "--max-stencil-rings": "rings",
        "--curve-fit-degree": "Degree", "--curve-fit-points": "points",
        "--curve-fit-radius": "dimensionless", "--dependence-tolerance": "dimensionless",
    },
    "solve-qe": {
        "--in": None, "--out": None, "--lambda": "normalised surface", "--solver": None,
        "--mode": None, "--tolerance": "fraction of max|C|", "--max-iterations": "CG iterations",
    },
    "enhance-vibration": {
        "--in": None, "--out": None, "--iters": "iterations", "--omega": "Weight",
        "--xi": "Weight", "--step-tolerance": "Relative residual",
    },
    "extract-msc": {
        "--in": None, "--out": None, "--persistence": "fraction of the range of f",
        "--local-persistence": "wavelength", "--global-persistence": "wavelength",
        "--amplitude-floor": "fraction of the largest amplitude",
        "--repair": None, "--no-repair": None,
    },
    "param-relax": {"--in": None, "--out": None, "--relax": None, "--no-relax": None},
    "subdivide": {
        "--in": None, "--out": None, "--resample": "quads along each cell side",
        "--levels": "Catmull-Clark levels", "--untangle": None, "--no-untangle": None,
        "--doublet-removal": None, "--no-doublet-removal": None, "--pillow-angle": "degrees",
        "--chord-balance": None, "--no-chord-balance": None, "--chord-quality": "scaled Jacobian",
        "--curve-align": None, "--no-curve-align": None, "--align-quality": "scaled Jacobian",
        "--singularity-rotations": None, "--no-singularity-rotations": None,
        "--rotation-quality": "scaled Jacobian", "--rotation-travel": "rotations",
    },
    "mesh-report": {"--in": None, "--mesh": None, "--prep": None, "--out": None},
    "render": {
        "--in": None, "--mesh": None, "--what": None, "--out": None, "--view": "degrees",
        "--up": "up axis", "--size": "pixels", "--label": None,
        "--supersample": "samples per pixel",
    },
    "qstate": {"info": None, "verify": None, "vtu": None},
    "qstate info": {"DIR": None},
    "qstate verify": {"DIR": None},
    "qstate vtu": {"DIR": None, "OUT": None},
    "bench-qe-floor": {"OPS_STATE": None, "REPEATS": "Runs"},
}

# Options that take a value and have no default to show: required, alternatives, or optional
# with the help saying what happens without them.
NO_DEFAULT = {"--in", "--out", "--mesh", "--prep", "--what", "DIR", "OUT", "OPS_STATE"}


def help_entries(text: str) -> dict:
    """CLI11's help as {name: (type column, description)}: an option line is two spaces, the
    names and type in a 30-character column, then the description; a column of 30 characters
    or more is a line of its own, its description on the next line, indented by 30."""
    entries = {}
    lines = text.splitlines()
    for i, line in enumerate(lines):
        if not line.startswith("  ") or line.startswith("   "):
            continue
        following = lines[i + 1] if i + 1 < len(lines) else ""
        if following.startswith(" " * 30):
            column, description = line, following
        else:
            column, description = line[:30], line[30:]
        head, _, spec = column.strip().partition(" ")
        for name in re.sub(r"\{[^}]*\}$", "", head).split(","):
            entries[name] = (spec.strip(), description.strip())
    return entries


def command(exe: str):
    """"qstate info" -> ("qstate", ["info"])."""
    parts = exe.split()
    return parts[0], parts[1:]


def check_help(exe: str, options: dict):
    program, sub = command(exe)
    r = run(program, *sub, "--help", check=False)
    expect_equal(r.code, 0, f"{exe} --help: exit status ({r.stderr.strip()})")
    entries = help_entries(r.stdout)
    expected = set(options) | ({"-h", "--help"} if sub or program == "bench-qe-floor" else COMMON)
    expect_equal(sorted(set(entries) - expected), [], f"{exe} --help: options the test lacks")
    expect_equal(sorted(expected - set(entries)), [], f"{exe} --help: options not documented")
    for name, phrase in options.items():
        spec, description = entries[name]
        expect(description, f"{exe} --help: {name} has no description")
        if phrase:
            expect(phrase in description, f"{exe} --help: {name} does not say {phrase!r}: "
                                          f"{description!r}")
        takes_value = re.match(r"(TEXT|INT|FLOAT|ENUM)", spec) is not None
        has_default = re.search(r"=\S+$", spec) or "REQUIRED" in spec or (
            "default" in description.lower())
        if takes_value and name not in NO_DEFAULT:
            expect(has_default, f"{exe} --help: {name} shows no default ({spec!r}, "
                                f"{description!r})")


def case_help_documents_every_option():
    for exe, options in OPTIONS.items():
        check_help(exe, options)


def expect_one_line_error(exe: str, args, words, out=None):
    """Runs `exe args`; expects exit 2, one stderr line "<exe>: error: ..." containing every one of
    `words`, and nothing written at `out`."""
    program, sub = command(exe)
    r = run(program, *sub, *args, check=False)
    what = f"{exe} {' '.join(map(str, args))}"
    expect_equal(r.code, 2, f"{what}: exit status (stderr {r.stderr!r})")
    lines = r.stderr.splitlines()
    expect_equal(len(lines), 1, f"{what}: stderr lines")
    expect(lines[0].startswith(f"{program}: error: "), f"{what}: {lines[0]!r}")
    for w in words:
        pattern = w[3:] if w.startswith("re:") else re.escape(w)
        expect(re.search(pattern, lines[0]), f"{what}: {lines[0]!r} does not say {w!r}")
    if out is not None:
        expect(not out.exists(), f"{what}: {out} was written")


def case_unknown_option_is_one_line_error():
    out = harness.OUT / "unknown"
    for exe in OPTIONS:
        # Alone (CLI11 would complain about a missing required option first) and after them.
        expect_one_line_error(exe, ["--no-such-option"], ["--no-such-option"])
        expect_one_line_error(exe, ["--no-such-option", "3"], ["--no-such-option"])
    for exe in ("prep-features", "build-operators", "solve-qe", "enhance-vibration",
                "extract-msc", "param-relax", "subdivide"):
        inputs = ["--mesh", harness.example("square")] if exe == "prep-features" else ["--in", out]
        expect_one_line_error(exe, [*inputs, "--out", out, "--bogus"], ["--bogus"], out)
    expect_one_line_error("qstate", ["frobnicate", out], ["frobnicate"])
    expect_one_line_error("qstate info", [out, "extra"], ["extra"])


# (executable, option, value, words of the error line: the option and the allowed range; "re:"
# marks a regular expression). Every numeric option, below and above its range where it has two
# ends, and every enumeration.
BAD_VALUES = [
    ("prep-features", "--feature-angle", "180", ["[0, 180) degrees"]),
    ("prep-features", "--feature-angle", "-1", ["[0, 180) degrees"]),
    ("prep-features", "--feature-angle", "sharp", ["not a number"]),
    ("prep-features", "--corner-angle", "0", ["(0, 180) degrees"]),
    ("prep-features", "--corner-angle", "180", ["(0, 180) degrees"]),
    ("prep-features", "--min-fragment-length", "-0.01", [">= 0 normalised units"]),
    ("prep-features", "--min-feature-quads", "-1", ["[0, 100] quad edges"]),
    ("prep-features", "--min-feature-quads", "101", ["[0, 100] quad edges"]),
    ("prep-features", "--corner-window", "-0.5", ["[0, 10] quad edges"]),
    ("prep-features", "--min-feature-separation", "11", ["[0, 10] quad edges"]),
    ("prep-features", "--min-region-quads", "-0.5", ["[0, 100] quad areas"]),
    ("prep-features", "--lambda", "2000", ["< 0"]),
    ("prep-features", "--target-quads", "0", [">= 1 quads"]),
    ("prep-features", "--refine", "maybe", ["{auto,bisect,remesh,none}"]),
    ("prep-features", "--refine-mu", "0", ["(0, 10]"]),
    ("prep-features", "--refine-mu", "10.5", ["(0, 10]"]),
    ("prep-features", "--max-vertices", "2", [">= 3 vertices"]),
    ("build-operators", "--mass", "cotan", ["{voronoi,barycentric}"]),
    ("build-operators", "--max-stencil-condition", "0.5", ["[1, 1e+12]"]),
    ("build-operators", "--max-stencil-condition", "1e13", ["[1, 1e+12]"]),
    ("build-operators", "--max-stencil-rings", "1", ["[2, 8] rings"]),
    ("build-operators", "--max-stencil-rings", "9", ["[2, 8] rings"]),
    ("build-operators", "--curve-fit-degree", "5", ["[2, 4]"]),
    ("build-operators", "--curve-fit-points", "5", ["[6, 200] points"]),
    ("build-operators", "--curve-fit-points", "201", ["[6, 200] points"]),
    ("build-operators", "--curve-fit-radius", "-0.1", ["[0, 10]"]),
    ("build-operators", "--curve-fit-radius", "11", ["[0, 10]"]),
    ("build-operators", "--dependence-tolerance", "-1e-9", ["[0, 0.5]"]),
    ("build-operators", "--dependence-tolerance", "0.6", ["[0, 0.5]"]),
    ("solve-qe", "--lambda", "0", ["< 0"]),
    ("solve-qe", "--solver", "cg", ["{al-cholmod,kkt-umfpack}"]),
    ("solve-qe", "--mode", "free", ["{auto,constrained,eigen}"]),
    ("solve-qe", "--tolerance", "0", ["> 0"]),
    ("solve-qe", "--tolerance", "inf", ["> 0"]),
    ("solve-qe", "--max-iterations", "0", ["[1, 1000000] iterations"]),
    ("solve-qe", "--max-iterations", "1000001", ["[1, 1000000] iterations"]),
    ("enhance-vibration", "--iters", "-1", ["re:0 to 1000"]),
    ("enhance-vibration", "--iters", "1001", ["re:0 to 1000"]),
    ("enhance-vibration", "--omega", "-0.1", [">= 0"]),
    ("enhance-vibration", "--xi", "-1", [">= 0"]),
    ("enhance-vibration", "--step-tolerance", "-0.1", [r"re:0(\.0+)? to 0\.50*"]),
    ("enhance-vibration", "--step-tolerance", "0.6", [r"re:0(\.0+)? to 0\.50*"]),
    ("extract-msc", "--persistence", "-0.01", ["[0, 1] (a fraction of the range of f)"]),
    ("extract-msc", "--persistence", "1.5", ["[0, 1] (a fraction of the range of f)"]),
    ("extract-msc", "--amplitude-floor", "0", ["(a fraction of the largest amplitude)"]),
    ("subdivide", "--resample", "-1", ["[0, 64] quads per cell side"]),
    ("subdivide", "--resample", "65", ["[0, 64] quads per cell side"]),
    ("subdivide", "--levels", "-1", ["[0, 6] levels"]),
    ("subdivide", "--levels", "7", ["[0, 6] levels"]),
    ("subdivide", "--rotation-quality", "1.5", ["[0, 1] scaled Jacobian"]),
    ("subdivide", "--rotation-travel", "13", ["[0, 12] rotations"]),
    ("render", "--what", "cake", ["{qe,density,msc,quad}"]),
    ("render", "--up", "w", ["{x,y,z}"]),
    ("render", "--supersample", "0", ["[1, 4] samples per pixel"]),
    ("render", "--supersample", "5", ["[1, 4] samples per pixel"]),
    ("render", "--size", "15x800", ["[16, 4096] pixels"]),
    ("render", "--size", "1000x5000", ["[16, 4096] pixels"]),
    ("render", "--view", "0,91", ["[-90, 90]"]),
]


def required_args(exe: str, out):
    """Arguments that satisfy `exe`'s required options (the inputs need not exist: a bad value
    is refused before anything is read)."""
    if exe == "prep-features":
        return ["--mesh", harness.example("square"), "--out", out]
    missing = harness.OUT / "missing-state"
    if exe == "render":
        return ["--in", missing, "--what", "qe", "--out", out]
    return ["--in", missing, "--out", out]


def case_out_of_range_values_name_the_range():
    out = harness.OUT / "never-written"
    for exe, option, value, words in BAD_VALUES:
        expect(option in OPTIONS[exe], f"{exe} {option}: not in the option table")
        args = required_args(exe, out)
        if option == "--what":
            args = args[:args.index("--what")] + args[args.index("--what") + 2:]
        expect_one_line_error(exe, [*args, option, value], [option + ":", *words], out)


def case_bench_qe_floor_usage():
    r = run("bench-qe-floor", "--help", check=False)
    expect_equal(r.code, 0, f"bench-qe-floor --help: exit status ({r.stderr.strip()})")
    expect("Usage: bench-qe-floor" in r.stdout, f"bench-qe-floor --help: {r.stdout!r}")
    expect_one_line_error("bench-qe-floor", [], ["OPS_STATE is required"])
    expect_one_line_error("bench-qe-floor", [harness.OUT, "0"], ["REPEATS:", "[1, 100] runs"])
    expect_one_line_error("bench-qe-floor", [harness.OUT, "many"], ["REPEATS:", "not a number"])
    expect_one_line_error("bench-qe-floor", [harness.OUT / "missing"], ["not a state"])


def case_huge_page_restart_keeps_command_and_bytes():
    """Every stage restarts itself once with glibc's malloc on transparent huge pages unless
    GLIBC_TUNABLES is set (docs/DESIGN.md "Huge pages"); it does so where the kernel grants huge
    pages on request (THP setting "madvise") and then says so under -v. With and without the
    restart the states are the same bytes, and the manifest records the command as typed."""
    import os
    import pathlib
    os.environ.pop("GLIBC_TUNABLES", None)
    thp = pathlib.Path("/sys/kernel/mm/transparent_hugepage/enabled")
    on_request = thp.exists() and "[madvise]" in thp.read_text()
    line = "malloc on transparent huge pages"
    states = {}
    for label, env, restarts in (("restarted", None, on_request),
                                 ("opted-out", {"GLIBC_TUNABLES": ""}, False)):
        out = harness.OUT / label
        run("prep-features", "--mesh", harness.example("square"), "--out", out / "prep",
            "--target-quads", 64, env=env)
        ops = run("build-operators", "--in", out / "prep", "--out", out / "ops", "-v", env=env)
        expect_equal(line in ops.stderr, restarts, f"{label}: '{line}' in build-operators -v")
        run("solve-qe", "--in", out / "ops", "--out", out / "qe", env=env)
        states[label] = out
    for stage in ("prep", "ops", "qe"):
        a, b = states["restarted"] / stage, states["opted-out"] / stage
        names = sorted(p.name for p in a.iterdir() if p.name != "manifest.json")
        expect(names == sorted(p.name for p in b.iterdir() if p.name != "manifest.json"),
               f"{stage}: different files")
        for name in names:
            expect((a / name).read_bytes() == (b / name).read_bytes(),
                   f"{stage}/{name} differs with and without the huge-page restart")
        command = harness.manifest(a)["command"]
        expect(command.startswith(str(harness.BIN / harness.manifest(a)["stage"])) and
               str(a) in command, f"{stage}: manifest command {command!r}")
