// edge_topology, boundary_loops and the per-face measures on procedural grids (exact counts).

#include <catch2/catch.hpp>

#include <algorithm>
#include <set>

#include "mesh_test_helpers.hpp"
#include "specquad/mesh/clean_mesh.hpp"
#include "specquad/mesh/edge_topology.hpp"

using namespace specquad;
using namespace specquad::mesh;

namespace {

/// The grid as V, F.
CleanMesh grid(int n) {
  return clean_mesh(test::grid_soup(n), {}, "grid");
}

}  // namespace

TEST_CASE("edge_topology of an n x n grid", "[mesh][topology]") {
  for (int n = 1; n <= 6; ++n) {
    INFO("n = " << n);
    const CleanMesh g = grid(n);
    const int nv = static_cast<int>(g.V.rows());
    REQUIRE(nv == (n + 1) * (n + 1));
    REQUIRE(g.F.rows() == 2 * n * n);
    const EdgeTopology t = edge_topology(g.F, nv);
    CHECK(t.E.rows() == 3 * n * n + 2 * n);
    int boundary = 0;
    for (int e = 0; e < t.E.rows(); ++e) {
      CHECK(t.E(e, 0) < t.E(e, 1));
      if (e > 0)
        CHECK(std::make_pair(t.E(e - 1, 0), t.E(e - 1, 1)) < std::make_pair(t.E(e, 0), t.E(e, 1)));
      CHECK(t.find(t.E(e, 0), t.E(e, 1)) == e);
      CHECK(t.find(t.E(e, 1), t.E(e, 0)) == e);
      boundary += t.is_boundary(e);
      for (int s = 0; s < 2; ++s) {
        const int f = t.EF(e, s);
        if (f < 0) continue;
        const std::set<int> corners{g.F(f, 0), g.F(f, 1), g.F(f, 2)};
        CHECK(corners.count(t.E(e, 0)) == 1);
        CHECK(corners.count(t.E(e, 1)) == 1);
      }
    }
    CHECK(boundary == 4 * n);
    for (int f = 0; f < g.F.rows(); ++f)
      for (int k = 0; k < 3; ++k) {
        const int e = t.FE(f, k);
        CHECK(t.find(g.F(f, k), g.F(f, (k + 1) % 3)) == e);
        CHECK((t.EF(e, 0) == f || t.EF(e, 1) == f));
      }
    CHECK(t.find(n, n * (n + 1)) == -1);  // corners (n,0) and (0,n): not an edge
    CHECK(t.find(-1, 0) == -1);

    const auto loops = boundary_loops(g.F, t);
    REQUIRE(loops.size() == 1);
    CHECK(loops[0].size() == static_cast<std::size_t>(4 * n));
    CHECK(*std::min_element(loops[0].begin(), loops[0].end()) == 0);
    // Counter-clockwise faces give a counter-clockwise boundary: 0 -> 1 along y = 0.
    const auto at0 = std::find(loops[0].begin(), loops[0].end(), 0);
    CHECK(loops[0][(at0 - loops[0].begin() + 1) % loops[0].size()] == 1);
    CHECK(euler_characteristic(g.F, nv) == 1);
    CHECK(face_areas(g.V, g.F).sum() == Approx(n * n));
    CHECK(face_normals(g.V, g.F).col(2).minCoeff() == Approx(1.0));
    CHECK(min_triangle_angle_deg(g.V, g.F) == Approx(45.0));
  }
}

TEST_CASE("edge_topology rejects a non-manifold edge, boundary_loops finds two holes",
          "[mesh][topology]") {
  Eigen::MatrixXi F(3, 3);
  F << 0, 1, 2, 1, 0, 3, 0, 1, 4;
  CHECK_THROWS_AS(edge_topology(F, 5), TopologyError);
  // A 3 x 3 grid minus its centre square: an annulus with 2 loops (outer 12, inner 4 vertices).
  PolygonSoup s = test::grid_soup(3);
  s.polygons.erase(s.polygons.begin() + 8, s.polygons.begin() + 10);
  const CleanMesh m = clean_mesh(s, {}, "annulus");
  const EdgeTopology t = edge_topology(m.F, static_cast<int>(m.V.rows()));
  const auto loops = boundary_loops(m.F, t);
  REQUIRE(loops.size() == 2);
  CHECK(loops[0].size() == 12);
  CHECK(loops[1].size() == 4);
  CHECK(std::set<int>(loops[1].begin(), loops[1].end()) == std::set<int>{5, 6, 9, 10});
  CHECK(euler_characteristic(m.F, static_cast<int>(m.V.rows())) == 0);
  const Eigen::MatrixXi none(0, 3);
  CHECK(edge_topology(none, 0).E.rows() == 0);
}
