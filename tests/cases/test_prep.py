"""prep-features known answers on the examples (Foundation issue, 'Tests that must exist')."""
import math

from harness import expect, expect_equal, run
import harness


def prep(model: str, *args):
    state = harness.OUT / "prep"
    r = run("prep-features", "--mesh", harness.example(model), "--out", state, *args)
    return state, harness.metrics(state), r


def case_square():
    state, m, _ = prep("square", "--lambda", -(4 * math.pi) ** 2)
    expect_equal(m["n_boundary_loops"], 1, "square boundary loops")
    expect_equal(m["n_corners"], 4, "square corners")
    expect_equal(m["n_feature_curves"], 4, "square curves")
    expect_equal(m["n_feature_edges"], 0, "square feature edges")
    expect_equal(m["euler_characteristic"], 1, "square Euler characteristic")
    # The square already fits [-1,1]^2, so normalisation is the identity.
    expect(abs(m["normalise_scale"] - 1.0) < 1e-12, f"scale {m['normalise_scale']}")
    # lambda = -(4 pi)^2 is 64 quads on an area-4 square with r = 1.
    expect(abs(m["target_quads"] - 64.0) < 1e-6, f"target quads {m['target_quads']}")
    _, shape, corners = harness.load_npy(state / "corners.npy")
    _, _, V = harness.load_npy(state / "V.npy")
    got = sorted((round(V[3 * c]), round(V[3 * c + 1])) for c in corners)
    expect_equal(got, [(-1, -1), (-1, 1), (1, -1), (1, 1)], "corner positions")


def case_square_target_quads_gives_lambda():
    _, m, _ = prep("square", "--target-quads", 64)
    expect(abs(m["lambda"] + (4 * math.pi) ** 2) < 1e-9 * (4 * math.pi) ** 2, f"lambda {m['lambda']}")


def case_star():
    _, m, _ = prep("star", "--lambda", -1200)
    expect_equal(m["n_boundary_loops"], 1, "star loops")
    expect_equal(m["n_corners"], 10, "star corners (5 tips, 5 concave)")
    expect_equal(m["n_feature_curves"], 10, "star curves")


def case_bunny_drops_unreferenced_vertices():
    _, m, r = prep("bunny", "--target-quads", 1500, "--feature-angle", 0)
    expect_equal(m["mesh_changes"]["dropped_unreferenced_vertices"], 1113, "dropped vertices")
    expect_equal(m["n_boundary_loops"], 5, "bunny boundary loops")
    expect("1113" in r.stderr and "warning" in r.stderr, f"no warning in {r.stderr!r}")


def case_bunny_hole_zigzags_are_not_corners():
    # The scan's holes zigzag from triangle to triangle: per edge, 111 of their vertices turn by
    # more than 40 degrees. Over half a quad edge either side only the sharp few do.
    _, raw, _ = prep("bunny", "--target-quads", 1500, "--feature-angle", 0, "--refine", "none",
                     "--corner-window", 0)
    expect_equal(raw["n_corners"], 111, "bunny corners by per-edge turning")
    expect_equal(raw["n_corners_thinned"], 0, "nothing thinned at --corner-window 0")
    _, m, _ = prep("bunny", "--target-quads", 1500, "--feature-angle", 0, "--refine", "none")
    expect(m["n_corners"] <= 25, f"bunny keeps {m['n_corners']} corners")
    expect_equal(m["n_corners"] + m["n_corners_thinned"], 111, "corners kept + thinned")
    expect_equal(m["n_boundary_loops"], 5, "bunny boundary loops")


def case_beetle():
    _, m, _ = prep("beetle", "--lambda", -8600, "--refine", "none")
    expect_equal(m["n_boundary_loops"], 11, "beetle loops")
    expect_equal(m["euler_characteristic"], -9, "beetle Euler characteristic")


def case_fandisk():
    _, m, _ = prep("fandisk", "--target-quads", 1000, "--refine", "none")
    expect_equal(m["n_boundary_loops"], 0, "fandisk loops")
    expect_equal(m["euler_characteristic"], 2, "fandisk Euler characteristic")
    expect_equal(m["n_sharp_edges_detected"], 722, "fandisk edges sharper than 30 degrees")
    expect_equal(m["n_feature_curves"], FANDISK_CURVES, "fandisk feature curves")
    expect_equal(m["n_corners"], FANDISK_CORNERS, "fandisk corners")
    expect_equal(m["n_corners_thinned"], 0, "fandisk: every CAD corner turns over the window")


def case_block():
    _, m, _ = prep("block", "--target-quads", 1500, "--refine", "none", "--min-feature-quads", 0)
    expect_equal(m["euler_characteristic"], -4, "block Euler characteristic (genus 3)")
    expect_equal(m["n_sharp_edges_detected"], 1027, "block edges sharper than 30 degrees")
    # The side walls of its two round bosses are tubes (between two circles without corners):
    # each gets a seam, one more curve and two more corners (symmetry_seams.hpp).
    expect_equal(m["n_tube_seams"], 2, "block tube seams")
    # Their tops are round disks, but the tube seams put a corner on each top's rim first.
    expect_equal(m["n_disk_seams"], 0, "block disk seams")
    expect_equal(m["n_feature_curves"], BLOCK_CURVES + 2, "block feature curves")
    expect_equal(m["n_corners"], BLOCK_CORNERS + 4, "block corners")
    expect_equal(m["n_short_features_removed"], 0, "block: nothing pruned at --min-feature-quads 0")


def case_block_short_arc_piece_is_pruned():
    # The short arc piece between two darts (0.073 long in normalised units) is shorter than one
    # quad edge at 1500 quads (pi/sqrt(-lambda) = 0.082): by default it goes with its two corners.
    # (Without the seams prep-features adds along the two bosses' side walls and, those gone,
    # across their tops, symmetry_seams.hpp.)
    _, m, _ = prep("block", "--target-quads", 1500, "--refine", "none", "--no-tube-seams",
                   "--no-disk-seams")
    expect_equal(m["n_short_features_removed"], 1, "block short feature curves removed")
    expect(abs(m["short_feature_length_removed"] - 0.0726) < 0.001,
           f"removed length {m['short_feature_length_removed']}")
    expect_equal(m["n_feature_curves"], BLOCK_CURVES - 1, "block feature curves after pruning")
    expect_equal(m["n_corners"], BLOCK_CORNERS - 2, "block corners after pruning")


def case_refinement_keeps_surface_and_features():
    coarse, m0, _ = prep("square", "--lambda", -(4 * math.pi) ** 2, "--refine", "none")
    state = harness.OUT / "refined"
    run("prep-features", "--mesh", harness.example("square"), "--out", state,
        "--lambda", -4 * (16 * math.pi) ** 2)
    m = harness.metrics(state)
    expect(m["n_vertices"] > m0["n_vertices"], "refinement added no vertex")
    expect_equal(m["refined_from_vertices"], m0["n_vertices"], "refined_from_vertices")
    expect_equal(m["n_corners"], 4, "corners after refinement")
    expect_equal(m["n_feature_curves"], 4, "curves after refinement")
    expect_equal(m["euler_characteristic"], 1, "Euler characteristic after refinement")
    _, _, V0 = harness.load_npy(coarse / "V.npy")
    _, _, V = harness.load_npy(state / "V.npy")
    expect(V[:len(V0)] == V0, "old vertices moved")
    # Planar domain: every vertex stays in the square, z = 0; boundary vertices stay on it.
    expect(all(abs(z) == 0.0 for z in V[2::3]), "a vertex left the plane")
    expect(all(abs(x) <= 1.0 for x in V), "a vertex left the square")
    _, _, tags = harness.load_npy(state / "vertex_tag.npy")
    for i, t in enumerate(tags):
        if t in (1, 3):
            x, y = V[3 * i], V[3 * i + 1]
            expect(abs(abs(x) - 1) < 1e-15 or abs(abs(y) - 1) < 1e-15, f"boundary vertex {i} off")
    expect(m["min_angle_deg"] >= 0.5 * m["min_angle_before_deg"] - 1e-9, "min angle halved")


def case_featuredist_density():
    state, m, _ = prep("square", "--lambda", -200, "--density", "featuredist:3,0.2", "--refine", "none")
    _, _, r = harness.load_npy(state / "r.npy")
    _, _, tags = harness.load_npy(state / "vertex_tag.npy")
    expect(abs(min(r) - 1.0) < 1e-12, f"min r {min(r)} is not 1")
    on_boundary = [r[i] for i, t in enumerate(tags) if t in (1, 3)]
    interior_max = max(r[i] for i, t in enumerate(tags) if t == 0)
    # r = (1 + 3 exp(-d/0.2)) * scale: the maximum is 4*scale on the boundary.
    top = max(r)
    expect(all(abs(x - top) < 1e-9 for x in on_boundary), "density not maximal on the boundary")
    expect(interior_max <= top, "interior density above the boundary's")
    expect(abs(m["density_scale"] * (1 + 3 * math.exp(-1 / 0.2)) - 1.0) < 0.02,
           f"density scale {m['density_scale']} (centre distance 1)")


def case_deterministic_output():
    a = harness.OUT / "a"
    b = harness.OUT / "b"
    for s in (a, b):
        run("prep-features", "--mesh", harness.example("star"), "--out", s, "--lambda", -1200,
            "--density", "featuredist:2")
    for f in sorted(a.glob("*.npy")):
        expect((b / f.name).read_bytes() == f.read_bytes(), f"{f.name} differs between runs")


# Verified by looking at the models (rendered curves and corners against the parts' known
# geometry; the reasoning is in libs/features/tests/test_feature_models.cpp), asserted here end to
# end. fandisk: 22 T-junctions, 2 darts where a crease fades out, 1 fold-back corner; the flat end
# faces are outlined by 4 and 10 curves. block: 12 box edges between 8 corners, 8 closed circles
# (4 boss rims, 4 hole rims), 4 arcs where the holes meet (8 darts) and one short arc piece (2).
FANDISK_CURVES = 35
FANDISK_CORNERS = 25
BLOCK_CURVES = 25
BLOCK_CORNERS = 18


def case_large_counts_plan_a_layout_level():
    # From 4000 quads asked on, lambda is for a quarter of them (subdivide --levels auto refines
    # that layout once; docs/DESIGN.md "Layout levels"), unless the coarser element size drops a
    # feature: block's short arc piece (0.073 long) is kept at 6000 quads (edges of 0.041) but
    # would be pruned at 1500 (0.082), so block is planned at 6000 with no level.
    _, m, _ = prep("square", "--target-quads", 4096, "--refine", "none")
    expect_equal((m["layout_levels"], m["target_quads"], m["requested_quads"]), (1, 1024.0, 4096.0),
                 "square at 4096: levels, layout and asked quads")
    expect(abs(m["lambda"] + (16 * math.pi) ** 2) < 1e-6 * (16 * math.pi) ** 2,
           f"square at 4096: lambda {m['lambda']} is that of a 32 x 32 layout")
    _, m, _ = prep("square", "--target-quads", 16384, "--refine", "none")
    expect_equal((m["layout_levels"], m["target_quads"]), (2, 1024.0), "square at 16384: two levels")
    _, m, _ = prep("square", "--target-quads", 4096, "--refine", "none", "--layout-levels", 0)
    expect_equal((m["layout_levels"], m["target_quads"]), (0, 4096.0), "--layout-levels 0")
    _, m, _ = prep("square", "--target-quads", 3999, "--refine", "none")
    expect_equal(m["layout_levels"], 0, "square below 4000 quads")
    _, m, _ = prep("square", "--lambda", -(32 * math.pi) ** 2, "--refine", "none")
    expect_equal(m["layout_levels"], 0, "square at a given lambda")
    _, m, _ = prep("block", "--target-quads", 6000, "--refine", "none")
    expect_equal(m["layout_levels"], 0, "block at 6000: the layout for 1500 would drop a curve")
    expect_equal(m["n_short_features_removed"], 0, "block at 6000: nothing pruned")
