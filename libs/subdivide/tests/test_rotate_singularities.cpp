#include <catch2/catch.hpp>

#include <algorithm>
#include <array>
#include <set>

#include "grid_mesh.hpp"
#include "specquad/subdivide/rotate_singularities.hpp"

using namespace specquad;

using subdivide::test::grid;

namespace {

/// The quads of m as sorted vertex sets (orientation aside).
std::multiset<std::array<int, 4>> quad_sets(const quadmesh::QuadMesh& m) {
  std::multiset<std::array<int, 4>> s;
  for (Eigen::Index q = 0; q < m.Q.rows(); ++q) {
    std::array<int, 4> a{m.Q(q, 0), m.Q(q, 1), m.Q(q, 2), m.Q(q, 3)};
    std::sort(a.begin(), a.end());
    s.insert(a);
  }
  return s;
}

bool has_edge(const quadmesh::QuadMesh& m, int u, int w) {
  for (Eigen::Index q = 0; q < m.Q.rows(); ++q)
    for (int k = 0; k < 4; ++k)
      if (std::minmax(m.Q(q, k), m.Q(q, (k + 1) % 4)) == std::minmax(u, w)) return true;
  return false;
}

/// grid(3) (vertex j * 4 + i at (i, j)) with one edge rotated: quads 4 = (5, 6, 10, 9) and
/// 5 = (6, 7, 11, 10) share the edge (6, 10); their hexagon 5 6 7 11 10 9 is split along (5, 11)
/// instead. Vertices 6 and 10 are left with three edges, 5 with five and the boundary vertex 11
/// with four: four irregular vertices, and two flat quads (three corners on a line).
quadmesh::QuadMesh grid_with_rotated_edge() {
  quadmesh::QuadMesh m = grid(3);
  m.Q.row(4) << 5, 6, 7, 11;
  m.Q.row(5) << 11, 10, 9, 5;
  return m;
}

}  // namespace

TEST_CASE("irregularity counts irregular vertices first, then how far they are from regular",
          "[subdivide]") {
  CHECK(subdivide::irregularity(4, false, false) == 0);
  CHECK(subdivide::irregularity(3, true, false) == 0);
  CHECK(subdivide::irregularity(5, false, false) == 17);
  CHECK(subdivide::irregularity(3, false, false) == 17);
  CHECK(subdivide::irregularity(6, false, false) == 20);
  CHECK(subdivide::irregularity(4, true, false) == 17);
  CHECK(subdivide::irregularity(7, false, true) == 0);  // corners do not count
  // Two irregular vertices cost more than one further from regular.
  CHECK(2 * subdivide::irregularity(5, false, false) > subdivide::irregularity(6, false, false));
}

TEST_CASE("rotate_singularities turns a rotated edge of a grid back", "[subdivide]") {
  const quadmesh::QuadMesh regular = grid(3);
  quadmesh::QuadMesh m = grid_with_rotated_edge();
  subdivide::test::SquareTarget square;
  const subdivide::SingularityRotation r = subdivide::rotate_singularities(square.target, m);
  CHECK(r.n_before == 4);
  CHECK(r.n_after == 0);
  CHECK(r.n_rotations == 1);
  CHECK(r.n_sequences == 1);
  CHECK(quad_sets(m) == quad_sets(regular));
  for (const double q : subdivide::test::quad_qualities(m)) CHECK(q == Approx(1.0));
  CHECK(m.V == regular.V);  // the smoothing of a grid keeps it
  CHECK(m.corners == regular.corners);
  CHECK(m.curve_edges == regular.curve_edges);
  CHECK(m.vertex_curve == regular.vertex_curve);
}

TEST_CASE("rotate_singularities keeps nothing whose quads miss the quality floor", "[subdivide]") {
  quadmesh::QuadMesh m = grid_with_rotated_edge();
  const quadmesh::QuadMesh before = m;
  subdivide::test::SquareTarget square;
  subdivide::SingularityRotationOptions o;
  o.min_quality = 1.01;  // not even unit squares pass
  const subdivide::SingularityRotation r = subdivide::rotate_singularities(square.target, m, o);
  CHECK(r.n_before == 4);
  CHECK(r.n_after == 4);
  CHECK(r.n_rotations == 0);
  CHECK(m.Q == before.Q);
  CHECK(m.V == before.V);
}

TEST_CASE("rotate_singularities never turns a curve edge", "[subdivide]") {
  quadmesh::QuadMesh m = grid_with_rotated_edge();
  // The rotated edge is a feature curve now: it must stay.
  m.curve_edges.conservativeResize(m.curve_edges.rows() + 1, 2);
  m.curve_edges.row(m.curve_edges.rows() - 1) << 5, 11;
  m.curve_edge_curve.conservativeResize(m.curve_edge_curve.size() + 1);
  m.curve_edge_curve(m.curve_edge_curve.size() - 1) = 1;
  m.curve_kind.push_back(quadmesh::CurveKind::Feature);
  m.vertex_curve(5) = 1;
  subdivide::test::SquareTarget square;
  subdivide::rotate_singularities(square.target, m);
  CHECK(has_edge(m, 5, 11));
}

TEST_CASE("rotate_singularities leaves a regular grid as it is", "[subdivide]") {
  quadmesh::QuadMesh m = grid(3);
  const quadmesh::QuadMesh before = m;
  subdivide::test::SquareTarget square;
  const subdivide::SingularityRotation r = subdivide::rotate_singularities(square.target, m);
  CHECK(r.n_before == 0);
  CHECK(r.n_after == 0);
  CHECK(r.n_sweeps == 2);  // one of the short search, one of the longer
  CHECK(m.Q == before.Q);
  CHECK(m.V == before.V);
}

TEST_CASE("rotate_singularities brings two separated 3-5 pairs of a grid back together",
          "[subdivide]") {
  // grid(8) with its edge (40, 41) rotated and then two rotations that keep four irregular
  // vertices but move the pairs apart (found by a random search over the topology): the short
  // search keeps nothing here, the longer one turns the grid back.
  const quadmesh::QuadMesh regular = grid(8);
  quadmesh::QuadMesh separated = regular;
  separated.Q.row(21) << 41, 32, 23, 24;
  separated.Q.row(28) << 32, 41, 50, 49;
  separated.Q.row(29) << 24, 33, 42, 41;
  separated.Q.row(36) << 49, 40, 31, 32;
  subdivide::test::SquareTarget square(8);

  quadmesh::QuadMesh m = separated;
  subdivide::SingularityRotationOptions short_only;
  short_only.travel_depth = 0;
  const subdivide::SingularityRotation s =
      subdivide::rotate_singularities(square.target, m, short_only);
  CHECK(s.n_before == 4);
  CHECK(s.n_after == 4);
  CHECK(s.n_travels == 0);

  m = separated;
  const subdivide::SingularityRotation r = subdivide::rotate_singularities(square.target, m);
  CHECK(r.n_before == 4);
  CHECK(r.n_after == 0);
  CHECK(r.n_travels == 1);
  CHECK(r.n_rotations >= 2);
  CHECK(quad_sets(m) == quad_sets(regular));
  for (const double q : subdivide::test::quad_qualities(m)) CHECK(q > 0.99);
}
