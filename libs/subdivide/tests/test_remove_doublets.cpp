#include <catch2/catch.hpp>

#include <algorithm>
#include <array>
#include <map>
#include <set>

#include "grid_mesh.hpp"
#include "specquad/subdivide/remove_doublets.hpp"

using namespace specquad;

using subdivide::test::grid;

namespace {

/// Equal sizes and entries (Eigen's == needs equal sizes).
template <class Matrix>
bool same(const Matrix& a, const Matrix& b) {
  return a.rows() == b.rows() && a.cols() == b.cols() && a == b;
}

/// Appends an off-curve vertex at (x, y, 0); returns its index.
int add_vertex(quadmesh::QuadMesh& m, double x, double y) {
  const auto v = static_cast<int>(m.V.rows());
  m.V.conservativeResize(v + 1, 3);
  m.V.row(v) << x, y, 0;
  m.vertex_curve.conservativeResize(v + 1);
  m.vertex_curve(v) = -1;
  return v;
}

/// Splits quad row q = (a,b,c,d) along its diagonal a-c through v into (v,a,b,c) (row q) and
/// (v,c,d,a) (appended): v becomes a doublet.
void split_quad(quadmesh::QuadMesh& m, int q, int v) {
  const Eigen::RowVector4i abcd = m.Q.row(q);
  m.Q.row(q) << v, abcd(0), abcd(1), abcd(2);
  m.Q.conservativeResize(m.Q.rows() + 1, 4);
  m.Q.row(m.Q.rows() - 1) << v, abcd(2), abcd(3), abcd(0);
}

/// The quads as a set, each rotated to start at its smallest vertex (orientation kept).
std::set<std::array<int, 4>> quad_set(const quadmesh::QuadMesh& m) {
  std::set<std::array<int, 4>> s;
  for (Eigen::Index q = 0; q < m.Q.rows(); ++q) {
    std::array<int, 4> c{m.Q(q, 0), m.Q(q, 1), m.Q(q, 2), m.Q(q, 3)};
    std::rotate(c.begin(), std::min_element(c.begin(), c.end()), c.end());
    s.insert(c);
  }
  return s;
}

/// Valid, every directed edge used once (consistent orientation, manifold) and every quad
/// counter-clockwise seen from +z.
bool valid_and_oriented_up(const quadmesh::QuadMesh& m) {
  quadmesh::validate(m);
  std::map<std::pair<int, int>, int> directed;
  for (Eigen::Index q = 0; q < m.Q.rows(); ++q) {
    double twice_area = 0.0;
    for (int k = 0; k < 4; ++k) {
      const int a = m.Q(q, k), b = m.Q(q, (k + 1) % 4);
      if (++directed[{a, b}] > 1) return false;
      twice_area += m.V(a, 0) * m.V(b, 1) - m.V(b, 0) * m.V(a, 1);
    }
    if (twice_area <= 0) return false;
  }
  return true;
}

/// The same mesh with vertex v renumbered 0 and the vertices before it moved up by one.
quadmesh::QuadMesh with_vertex_first(const quadmesh::QuadMesh& m, int v) {
  auto renumber = [v](int u) { return u == v ? 0 : u < v ? u + 1 : u; };
  quadmesh::QuadMesh r = m;
  for (Eigen::Index u = 0; u < m.V.rows(); ++u) {
    r.V.row(renumber(static_cast<int>(u))) = m.V.row(u);
    r.vertex_curve(renumber(static_cast<int>(u))) = m.vertex_curve(u);
  }
  r.Q = m.Q.unaryExpr(renumber);
  r.curve_edges = m.curve_edges.unaryExpr(renumber);
  r.corners = m.corners.unaryExpr(renumber);
  return r;
}

/// A 2x2 grid whose bottom-left quad (0,1,4,3) is split through a new vertex 9.
quadmesh::QuadMesh grid_with_doublet() {
  quadmesh::QuadMesh m = grid(2);
  split_quad(m, 0, add_vertex(m, 0.45, 0.55));
  return m;
}

/// Appends feature curve number curve_kind.size() through the vertex chain `chain` (its edges,
/// and the curve id on its vertices; corners are left to the caller); returns the curve's first
/// edge row.
Eigen::Index add_feature_curve(quadmesh::QuadMesh& m, const std::vector<int>& chain) {
  const auto curve = static_cast<int>(m.curve_kind.size());
  m.curve_kind.push_back(quadmesh::CurveKind::Feature);
  const auto n = m.curve_edges.rows();
  const auto k = static_cast<Eigen::Index>(chain.size()) - 1;
  m.curve_edges.conservativeResize(n + k, 2);
  m.curve_edge_curve.conservativeResize(n + k);
  for (Eigen::Index i = 0; i < k; ++i) {
    m.curve_edges.row(n + i) << chain[i], chain[i + 1];
    m.curve_edge_curve(n + i) = curve;
  }
  for (int v : chain) m.vertex_curve(v) = curve;
  return n;
}

/// Appends corners to m.corners.
void add_corners(quadmesh::QuadMesh& m, const std::vector<int>& corners) {
  const auto n = m.corners.size();
  m.corners.conservativeResize(n + static_cast<Eigen::Index>(corners.size()));
  for (std::size_t i = 0; i < corners.size(); ++i)
    m.corners(n + static_cast<Eigen::Index>(i)) = corners[i];
}

}  // namespace

TEST_CASE("a doublet inside a grid is dissolved into the quad it split", "[subdivide]") {
  quadmesh::QuadMesh m = grid_with_doublet();
  REQUIRE(valid_and_oriented_up(m));
  const subdivide::DoubletRemoval r = subdivide::remove_doublets(m);
  CHECK(r.n_removed == 1);
  CHECK(r.n_kept == 0);
  const quadmesh::QuadMesh expected = grid(2);
  CHECK(same(m.V, expected.V));
  CHECK(quad_set(m) == quad_set(expected));
  CHECK(m.Q.rows() == 4);
  CHECK(valid_and_oriented_up(m));
  CHECK(same(m.curve_edges, expected.curve_edges));
  CHECK(same(m.corners, expected.corners));
  CHECK(same(m.vertex_curve, expected.vertex_curve));
  CHECK(r.old_vertex == std::vector<int>{0, 1, 2, 3, 4, 5, 6, 7, 8});
}

TEST_CASE("dissolving a doublet renumbers the vertices after it, curves and corners included",
          "[subdivide]") {
  quadmesh::QuadMesh m = with_vertex_first(grid_with_doublet(), 9);
  const subdivide::DoubletRemoval r = subdivide::remove_doublets(m);
  CHECK(r.n_removed == 1);
  const quadmesh::QuadMesh expected = grid(2);
  CHECK(same(m.V, expected.V));
  CHECK(quad_set(m) == quad_set(expected));
  CHECK(same(m.curve_edges, expected.curve_edges));
  CHECK(same(m.corners, expected.corners));
  CHECK(same(m.vertex_curve, expected.vertex_curve));
  CHECK(r.old_vertex == std::vector<int>{1, 2, 3, 4, 5, 6, 7, 8, 9});
}

TEST_CASE("a doublet on a curve or at a corner is kept", "[subdivide]") {
  quadmesh::QuadMesh m = grid_with_doublet();
  SECTION("on a feature curve (both its edges are curve edges)") {
    add_feature_curve(m, {0, 9, 4});
    m.vertex_curve(0) = 0;  // 0 stays on the boundary curve
  }
  SECTION("with a curve id only") {
    m.vertex_curve(9) = 0;
  }
  SECTION("a corner") {
    m.corners.conservativeResize(5);
    m.corners(4) = 9;
  }
  const quadmesh::QuadMesh before = m;
  const subdivide::DoubletRemoval r = subdivide::remove_doublets(m);
  CHECK(r.n_removed == 0);
  CHECK(r.n_kept == 1);
  CHECK(same(m.Q, before.Q));
  CHECK(same(m.V, before.V));
  CHECK(same(m.curve_edges, before.curve_edges));
}

TEST_CASE("valence-2 vertices on the boundary are not doublets", "[subdivide]") {
  quadmesh::QuadMesh m = grid(2);  // corners 0, 2, 6, 8 have valence 2 and one quad
  m.curve_edges.resize(0, 2);
  m.curve_edge_curve.resize(0);
  m.corners.resize(0);
  m.vertex_curve.setConstant(-1);
  const subdivide::DoubletRemoval r = subdivide::remove_doublets(m);
  CHECK(r.n_removed == 0);
  CHECK(r.n_kept == 0);
  CHECK(same(m.Q, grid(2).Q));
}

TEST_CASE("a doublet whose removal makes another one is dissolved too", "[subdivide]") {
  quadmesh::QuadMesh m = grid_with_doublet();  // vertex 9 in (9,0,1,4), (9,4,3,0)
  // Split (9,0,1,4) again through 10: 9 gets valence 3 until 10 is dissolved. 9 comes first
  // in a pass over the vertices, so a single pass would leave it.
  split_quad(m, 0, add_vertex(m, 0.75, 0.3));
  REQUIRE(valid_and_oriented_up(m));
  const subdivide::DoubletRemoval r = subdivide::remove_doublets(m);
  CHECK(r.n_removed == 2);
  CHECK(r.n_kept == 0);
  CHECK(same(m.V, grid(2).V));
  CHECK(quad_set(m) == quad_set(grid(2)));
  CHECK(valid_and_oriented_up(m));
}

TEST_CASE("a doublet is kept when merging gives a degenerate or an existing quad", "[subdivide]") {
  quadmesh::QuadMesh m;
  m.V.resize(5, 3);
  m.V << 0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0, 0.45, 0.55, 0;
  m.vertex_curve = Eigen::VectorXi::Constant(5, -1);
  m.curve_edges.resize(0, 2);
  m.curve_edge_curve.resize(0);
  int expected_kept = 0;
  SECTION("two quads glued along all four edges: merging repeats a vertex") {
    m.Q.resize(2, 4);
    m.Q << 4, 0, 1, 2, 4, 2, 1, 0;
    expected_kept = 5 - 1;  // every vertex but 3, which is in no quad
  }
  SECTION("a closed mesh of three quads: merging gives the third one again") {
    m.Q.resize(3, 4);
    m.Q << 0, 3, 2, 1, 4, 0, 1, 2, 4, 2, 3, 0;
    expected_kept = 3;  // 4, and 1 and 3 (which would merge into a copy of a neighbour)
  }
  const quadmesh::QuadMesh before = m;
  const subdivide::DoubletRemoval r = subdivide::remove_doublets(m);
  CHECK(r.n_removed == 0);
  CHECK(r.n_kept == expected_kept);
  CHECK(same(m.Q, before.Q));
}

namespace {

/// grid(4) with a feature curve (curve 1) along the row y = 2, whose middle vertex 12 = (2, 2) is
/// a doublet: on each side, the two grid quads at 12 are replaced by a quad with a straight corner
/// at 12 and its neighbour, the same hexagon cut along the other diagonal.
quadmesh::QuadMesh curve_doublet_in_grid() {
  quadmesh::QuadMesh m = grid(4);
  m.curve_kind.push_back(quadmesh::CurveKind::Feature);
  const auto n = m.curve_edges.rows();
  m.curve_edges.conservativeResize(n + 4, 2);
  m.curve_edges.bottomRows(4) << 10, 11, 11, 12, 12, 13, 13, 14;
  m.curve_edge_curve.conservativeResize(n + 4);
  m.curve_edge_curve.tail(4).setConstant(1);
  m.vertex_curve(11) = m.vertex_curve(12) = m.vertex_curve(13) = 1;
  m.corners.conservativeResize(6);
  m.corners.tail(2) << 10, 14;   // where the feature meets the boundary
  m.Q.row(9) << 12, 13, 16, 11;  // above: (v, c, x, a), straight at 12
  m.Q.row(10) << 13, 18, 17, 16;
  m.Q.row(5) << 12, 11, 8, 13;  // below
  m.Q.row(6) << 11, 6, 7, 8;
  return m;
}

/// grid(4) with the same curve and no doublet.
quadmesh::QuadMesh grid_with_row_curve() {
  quadmesh::QuadMesh m = curve_doublet_in_grid();
  const quadmesh::QuadMesh g = grid(4);
  for (int q : {5, 6, 9, 10}) m.Q.row(q) = g.Q.row(q);
  return m;
}

}  // namespace

TEST_CASE("a doublet on a curve is opened by rotating one edge on each side", "[subdivide]") {
  quadmesh::QuadMesh m = curve_doublet_in_grid();
  REQUIRE(valid_and_oriented_up(m));
  const std::vector<double> before = subdivide::test::quad_qualities(m);
  REQUIRE(*std::min_element(before.begin(), before.end()) < 0.01);  // the straight corners
  const subdivide::DoubletRemoval r = subdivide::remove_doublets(m);
  CHECK(r.n_removed == 0);
  CHECK(r.n_curve_opened == 1);
  CHECK(r.n_rotations == 2);
  CHECK(r.n_kept == 0);
  CHECK(valid_and_oriented_up(m));
  // Back to the grid: every quad a unit square, the vertices and curves as they were.
  const quadmesh::QuadMesh expected = grid_with_row_curve();
  CHECK(quad_set(m) == quad_set(expected));
  const std::vector<double> after = subdivide::test::quad_qualities(m);
  CHECK(*std::min_element(after.begin(), after.end()) == Approx(1.0));
  CHECK(same(m.V, expected.V));
  CHECK(same(m.curve_edges, expected.curve_edges));
  CHECK(same(m.corners, expected.corners));
}

TEST_CASE("a curve doublet at a corner, or whose rotations are refused, stays", "[subdivide]") {
  quadmesh::QuadMesh m = curve_doublet_in_grid();
  SECTION("a corner") {
    m.corners.conservativeResize(7);
    m.corners(6) = 12;
  }
  SECTION("every edge it could give up is a curve edge") {
    const auto n = m.curve_edges.rows();
    m.curve_edges.conservativeResize(n + 4, 2);
    m.curve_edges.bottomRows(4) << 13, 16, 16, 11, 11, 8, 8, 13;
    m.curve_edge_curve.conservativeResize(n + 4);
    m.curve_edge_curve.tail(4).setConstant(1);
  }
  const quadmesh::QuadMesh before = m;
  const subdivide::DoubletRemoval r = subdivide::remove_doublets(m);
  CHECK(r.n_curve_opened == 0);
  CHECK(r.n_rotations == 0);
  CHECK(r.n_kept == 1);
  CHECK(same(m.Q, before.Q));
}

TEST_CASE("a doublet at a free curve end is dissolved and its curve ends one edge earlier",
          "[subdivide]") {
  // Feature curve 1 runs from the boundary at 5 through the centre 4 to the doublet vertex 9 of
  // (9,0,1,4), (9,4,3,0), where it ends (a corner with one curve edge).
  quadmesh::QuadMesh m = grid_with_doublet();
  const Eigen::Index n = add_feature_curve(m, {5, 4, 9});
  m.vertex_curve(5) = 0;  // 5 stays on the boundary curve
  add_corners(m, {5, 9});
  REQUIRE(valid_and_oriented_up(m));
  const subdivide::DoubletRemoval r = subdivide::remove_doublets(m);
  CHECK(r.n_curve_ends_removed == 1);
  CHECK(r.n_removed == 0);
  CHECK(r.n_kept == 0);
  CHECK(quad_set(m) == quad_set(grid(2)));
  CHECK(valid_and_oriented_up(m));
  // The curve keeps 5-4 and now ends at 4, which is a corner; 9 is gone.
  CHECK(m.curve_edges.rows() == n + 1);
  CHECK(m.curve_edges.row(n) == Eigen::RowVector2i(5, 4));
  CHECK(m.curve_edge_curve(n) == 1);
  CHECK(m.vertex_curve(4) == 1);
  std::vector<int> corners(m.corners.data(), m.corners.data() + m.corners.size());
  std::sort(corners.begin(), corners.end());
  CHECK(corners == std::vector<int>{0, 2, 4, 5, 6, 8});
  CHECK(r.old_vertex == std::vector<int>{0, 1, 2, 3, 4, 5, 6, 7, 8});
}

TEST_CASE("a one-edge curve with two free ends keeps one of them", "[subdivide]") {
  // Curve 1 is the single edge 4-9, both ends corners; 9 is the doublet.
  quadmesh::QuadMesh m = grid_with_doublet();
  const Eigen::Index n = add_feature_curve(m, {4, 9});
  add_corners(m, {4, 9});
  const subdivide::DoubletRemoval r = subdivide::remove_doublets(m);
  CHECK(r.n_curve_ends_removed == 1);
  CHECK(quad_set(m) == quad_set(grid(2)));
  CHECK(m.curve_edges.rows() == n);  // the curve's one edge is gone
  CHECK(valid_and_oriented_up(m));
  std::vector<int> corners(m.corners.data(), m.corners.data() + m.corners.size());
  std::sort(corners.begin(), corners.end());
  CHECK(corners == std::vector<int>{0, 2, 4, 6, 8});
}
