#include <catch2/catch.hpp>
#include <cmath>

#include "grid_mesh.hpp"
#include "specquad/subdivide/catmull_clark.hpp"
#include "specquad/subdivide/refine_and_untangle.hpp"
#include "specquad/subdivide/untangle.hpp"

using namespace specquad;

using subdivide::test::grid;

namespace {

/// The plane z = 0 over [-1, 5]^2, as two triangles.
spatial::TriangleQuery plane() {
  Eigen::MatrixXd V(4, 3);
  V << -1, -1, 0, 5, -1, 0, 5, 5, 0, -1, 5, 0;
  Eigen::MatrixXi F(2, 3);
  F << 0, 1, 2, 0, 2, 3;
  return spatial::TriangleQuery(V, F);
}

}  // namespace

TEST_CASE("Catmull-Clark of a flat grid with boundary creases is the twice finer grid",
          "[subdivide]") {
  const quadmesh::QuadMesh m = grid(3);
  const quadmesh::QuadMesh s = subdivide::catmull_clark(m);
  CHECK(s.Q.rows() == 36);
  CHECK(s.V.rows() == 49);
  CHECK(s.curve_edges.rows() == 24);
  CHECK(s.corners == m.corners);
  // On a regular planar grid every rule reproduces the bilinear (here: uniform) positions.
  for (Eigen::Index v = 0; v < s.V.rows(); ++v) {
    const double x2 = 2 * s.V(v, 0), y2 = 2 * s.V(v, 1);
    CHECK(std::abs(x2 - std::round(x2)) < 1e-12);
    CHECK(std::abs(y2 - std::round(y2)) < 1e-12);
    CHECK(s.V(v, 2) == 0.0);
  }
  // New quads keep the orientation (+z normals).
  for (Eigen::Index q = 0; q < s.Q.rows(); ++q) {
    const Eigen::Vector3d a = s.V.row(s.Q(q, 0)), b = s.V.row(s.Q(q, 1)), c = s.V.row(s.Q(q, 2));
    CHECK((b - a).cross(c - b).z() > 0);
  }
  // Curve vertices stay on the boundary; corners stay put.
  for (Eigen::Index v = 0; v < s.V.rows(); ++v)
    if (s.vertex_curve(v) >= 0)
      CHECK(std::min({s.V(v, 0), s.V(v, 1), 3 - s.V(v, 0), 3 - s.V(v, 1)}) < 1e-12);
  CHECK(s.V.row(m.corners(2)) == m.V.row(m.corners(2)));
}

TEST_CASE("a crease vertex follows the crease rule and smooth vertices the smooth rule",
          "[subdivide]") {
  quadmesh::QuadMesh m = grid(2);
  m.V(4, 2) = 1.0;  // lift the centre vertex (valence 4, smooth)
  m.V(1, 1) = 0.5;  // move a boundary vertex off its neighbours' line (crease)
  const quadmesh::QuadMesh s = subdivide::catmull_clark(m);
  // Crease: (e1 + 6 P + e2) / 8 with e1 = (0,0,0), e2 = (2,0,0), P = (1,0.5,0).
  CHECK((s.V.row(1) - Eigen::RowVector3d(1.0, 6 * 0.5 / 8, 0)).norm() < 1e-12);
  // Smooth, n = 4: (Q + 2R + P) / 4 at the lifted centre.
  const double Q = (1.0 / 4) * 4 * (1.0 / 4), R = 0.5, P = 1.0;  // z components
  CHECK(s.V(4, 2) == Approx((Q + 2 * R + P) / 4));
}

TEST_CASE("projection puts vertices on the surface and curve vertices on their curve",
          "[subdivide]") {
  Eigen::MatrixXd V(4, 3);
  V << 0, 0, 0, 4, 0, 0, 4, 4, 0, 0, 4, 0;
  Eigen::MatrixXi F(2, 3);
  F << 0, 1, 2, 0, 2, 3;
  const spatial::TriangleQuery surface(V, F);
  subdivide::ProjectionTarget t{&surface, Eigen::MatrixXi(1, 2), Eigen::VectorXi(1)};
  t.curve_edges << 0, 1;
  t.curve_edge_curve << 0;
  quadmesh::QuadMesh m = grid(1);
  m.V << 1, 1, 0.5, 2, 1, 0.25, 2, 2, -1, 1, 2, 0;
  m.corners.resize(0);
  m.vertex_curve << 0, -1, -1, -1;
  const double moved = subdivide::project_onto_input(t, m);
  CHECK(moved == Approx(std::sqrt(1.25)));  // vertex 0: (1,1,0.5) -> (1,0,0)
  CHECK((m.V.row(0) - Eigen::RowVector3d(1, 0, 0)).norm() < 1e-12);  // onto curve y = 0
  CHECK((m.V.row(1) - Eigen::RowVector3d(2, 1, 0)).norm() < 1e-12);
  CHECK((m.V.row(2) - Eigen::RowVector3d(2, 2, 0)).norm() < 1e-12);
}

TEST_CASE("untangle repairs a folded quad on a plane and leaves good quads alone", "[subdivide]") {
  const spatial::TriangleQuery surface = plane();
  const subdivide::ProjectionTarget t{&surface, Eigen::MatrixXi(0, 2), Eigen::VectorXi(0)};
  quadmesh::QuadMesh m = grid(3);
  m.V.row(5) << 2.6, 2.7, 0.0;  // interior vertex (1,1) pushed past (2,2): folds its quads
  CHECK(subdivide::scaled_jacobian(m, 4) <= 0);  // the centre quad (5, 6, 10, 9)
  const quadmesh::QuadMesh good = grid(3);
  const subdivide::UntangleResult r = subdivide::untangle(t, m);
  CHECK(r.n_inverted_before > 0);
  CHECK(r.n_inverted_after == 0);
  CHECK(r.min_after > r.min_before);
  for (Eigen::Index q = 0; q < m.Q.rows(); ++q) CHECK(subdivide::scaled_jacobian(m, q) > 0);
  quadmesh::QuadMesh same = good;
  const subdivide::UntangleResult none = subdivide::untangle(t, same);
  CHECK(none.n_moves == 0);
  CHECK(same.V == good.V);
}

namespace {

/// A roof: two planes meeting at the ridge x = 1.5, z = -|x - 1.5| / 2, triangulated coarsely.
spatial::TriangleQuery roof() {
  Eigen::MatrixXd V(6, 3);
  V << -2, -2, -1.75, 1.5, -2, 0, 5, -2, -1.75, -2, 5, -1.75, 1.5, 5, 0, 5, 5, -1.75;
  Eigen::MatrixXi F(4, 3);
  F << 0, 1, 4, 0, 4, 3, 1, 2, 5, 1, 5, 4;
  return spatial::TriangleQuery(V, F);
}

/// The largest distance from a quad's centre to the surface.
double worst_centre_gap(const quadmesh::QuadMesh& m, const spatial::TriangleQuery& surface) {
  double gap = 0.0;
  for (Eigen::Index q = 0; q < m.Q.rows(); ++q) {
    Eigen::Vector3d c = Eigen::Vector3d::Zero();
    for (int k = 0; k < 4; ++k) c += m.V.row(m.Q(q, k)).transpose() / 4.0;
    gap = std::max(gap, surface.closest(c).distance);
  }
  return gap;
}

}  // namespace

TEST_CASE("untangle's second pass improves poor quads without leaving the surface", "[subdivide]") {
  const spatial::TriangleQuery surface = roof();
  const subdivide::ProjectionTarget t{&surface, Eigen::MatrixXi(0, 2), Eigen::VectorXi(0)};
  quadmesh::QuadMesh m = grid(3);
  for (Eigen::Index v = 0; v < m.V.rows(); ++v) m.V(v, 2) = -std::abs(m.V(v, 0) - 1.5) / 2;
  m.vertex_curve.setConstant(-1);  // no curves to slide along: every vertex but the corners moves
  m.V.row(5) << 1.41, 1.46,
      -0.045;  // interior vertex (1, 1) moved towards (2, 2): poor, not inverted
  double before = 1.0;
  for (Eigen::Index q = 0; q < m.Q.rows(); ++q)
    before = std::min(before, subdivide::scaled_jacobian(m, static_cast<int>(q)));
  INFO("worst scaled Jacobian before " << before);
  REQUIRE(before > 0.3);  // so only the second pass (below 0.4) acts
  REQUIRE(before < 0.4);
  const double gap_before = worst_centre_gap(m, surface);
  const subdivide::UntangleResult r = subdivide::untangle(t, m);
  CHECK(r.n_moves > 0);
  CHECK(r.min_after > before);
  CHECK(r.n_inverted_after == 0);
  CHECK(worst_centre_gap(m, surface) <= std::max(gap_before, 0.01) + 1e-12);
}

TEST_CASE("optimise_patches lifts the worst quad and leaves good meshes alone", "[subdivide]") {
  const spatial::TriangleQuery surface = plane();
  const subdivide::ProjectionTarget t{&surface, Eigen::MatrixXi(0, 2), Eigen::VectorXi(0)};
  quadmesh::QuadMesh m = grid(3);
  m.vertex_curve.setConstant(-1);
  // The centre quad (5, 6, 10, 9) sheared into a thin parallelogram, with 5 and 6 fixed (corners,
  // as where a crease ends): only 9 and 10 can open it, and they must move together.
  m.corners.conservativeResize(m.corners.size() + 2);
  m.corners.tail(2) << 5, 6;
  m.V.row(9) << 1.6, 1.15, 0.0;
  m.V.row(10) << 2.6, 1.15, 0.0;
  const subdivide::MeshQuality before = subdivide::mesh_quality(m);
  REQUIRE(before.worst < 0.3);
  const Eigen::MatrixXd start = m.V;
  CHECK(subdivide::optimise_patches(t, m, 0.3) >= 1);
  const subdivide::MeshQuality after = subdivide::mesh_quality(m);
  INFO("worst " << before.worst << " -> " << after.worst);
  CHECK(after.worst > before.worst + 0.1);
  CHECK(after.n_inverted <= before.n_inverted);
  for (int c : m.corners) CHECK(m.V.row(c) == start.row(c));
  for (Eigen::Index v = 0; v < m.V.rows(); ++v) CHECK(std::abs(m.V(v, 2)) < 1e-12);  // on the plane
  quadmesh::QuadMesh good = grid(3);
  const Eigen::MatrixXd good_start = good.V;
  CHECK(subdivide::optimise_patches(t, good, 0.3) == 0);
  CHECK(good.V == good_start);
}

TEST_CASE("refine_and_untangle keeps the better of untangling between levels and at the end",
          "[subdivide]") {
  const spatial::TriangleQuery surface = plane();
  const subdivide::ProjectionTarget t{&surface, Eigen::MatrixXi(0, 2), Eigen::VectorXi(0)};
  quadmesh::QuadMesh m = grid(3);
  m.vertex_curve.setConstant(-1);
  m.V.row(5) << 2.6, 2.7, 0.0;  // folds the quads around (1, 1)
  // Untangling only at the end, by hand.
  quadmesh::QuadMesh at_end = subdivide::catmull_clark(m);
  subdivide::project_onto_input(t, at_end);
  subdivide::untangle(t, at_end);
  const subdivide::MeshQuality q_end = subdivide::mesh_quality(at_end);
  const subdivide::RefinedMesh r = subdivide::refine_and_untangle(t, m, {1, 20});
  const subdivide::MeshQuality q = subdivide::mesh_quality(r.mesh);
  CHECK(r.mesh.Q.rows() == 4 * m.Q.rows());
  CHECK(q.n_inverted <= q_end.n_inverted);
  CHECK(q.worst >= q_end.worst - 0.01);
  CHECK(q.n_inverted == 0);
  CHECK(r.untangled.n_inverted_after == q.n_inverted);
  // Level 0: untangle, then (no curve vertex to slide here) untangle with the curves held.
  quadmesh::QuadMesh once = m;
  subdivide::untangle(t, once);
  subdivide::untangle_with_curves_held(t, once);
  const subdivide::RefinedMesh r0 = subdivide::refine_and_untangle(t, m, {0, 20});
  CHECK(r0.mesh.V == once.V);
  CHECK_FALSE(r0.untangled_between);
}

TEST_CASE("untangle_with_curves_held moves only interior vertices", "[subdivide]") {
  const subdivide::test::SquareTarget square;  // the square's sides are curve 0, as grid(3)'s
  const subdivide::ProjectionTarget& t = square.target;
  quadmesh::QuadMesh m = grid(3);  // its boundary is curve 0
  m.V.row(1) << 1.9, 0.0, 0.0;     // a boundary vertex slid along its side, next to (2, 0)
  m.V.row(5) << 1.8, 1.7, 0.0;     // and an interior one pulled towards (2, 2)
  const quadmesh::QuadMesh start = m;
  const subdivide::MeshQuality before = subdivide::mesh_quality(m);
  const subdivide::UntangleResult r = subdivide::untangle_with_curves_held(t, m);
  const subdivide::MeshQuality after = subdivide::mesh_quality(m);
  INFO("worst scaled Jacobian " << before.worst << " -> " << after.worst);
  CHECK(r.n_moves > 0);
  CHECK(after.worst > before.worst + 0.1);
  for (Eigen::Index v = 0; v < m.V.rows(); ++v)
    if (m.vertex_curve(v) >= 0) CHECK(m.V.row(v) == start.V.row(v));
  CHECK(m.V.row(5) != start.V.row(5));
  CHECK(m.corners == start.corners);
  // Plain untangling moves the boundary vertex too.
  quadmesh::QuadMesh free = start;
  subdivide::untangle(t, free);
  CHECK(free.V.row(1) != start.V.row(1));
}

TEST_CASE("untangle's third pass lifts quads that are fair but below 0.75", "[subdivide]") {
  const spatial::TriangleQuery surface = roof();
  const subdivide::ProjectionTarget t{&surface, Eigen::MatrixXi(0, 2), Eigen::VectorXi(0)};
  quadmesh::QuadMesh m = grid(3);
  for (Eigen::Index v = 0; v < m.V.rows(); ++v) m.V(v, 2) = -std::abs(m.V(v, 0) - 1.5) / 2;
  m.vertex_curve.setConstant(-1);
  m.V.row(5) << 1.3, 1.35, -0.1;  // interior vertex (1, 1) pulled towards (2, 2), on the roof
  const subdivide::MeshQuality before = subdivide::mesh_quality(m);
  INFO("worst scaled Jacobian before " << before.worst);
  REQUIRE(before.worst > 0.4);  // so only the third pass acts
  REQUIRE(before.worst < 0.75);
  const double gap_before = worst_centre_gap(m, surface);
  const subdivide::UntangleResult r = subdivide::untangle(t, m);
  CHECK(r.n_moves > 0);
  CHECK(r.min_after > before.worst + 0.05);
  CHECK(worst_centre_gap(m, surface) <= std::max(gap_before, 0.01) + 1e-12);
}
