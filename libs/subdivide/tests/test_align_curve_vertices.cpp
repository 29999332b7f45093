#include <catch2/catch.hpp>

#include "grid_mesh.hpp"
#include "specquad/spatial/closest_point.hpp"
#include "specquad/subdivide/align_curve_vertices.hpp"
#include "specquad/subdivide/untangle.hpp"

using namespace specquad;

namespace {

/// The polygon (0,0) (2,0) (4,0.7) (4,3) (0,3) in the plane z = 0, fanned from (0,3); its bottom
/// (0,0)-(2,0)-(4,0.7), bent by 19 degrees at (2,0), is curve 0.
struct BentStrip {
  Eigen::MatrixXd V;
  Eigen::MatrixXi F;
  Eigen::MatrixXi bottom;
};

BentStrip bent_strip() {
  BentStrip s;
  s.V.resize(5, 3);
  s.V << 0, 0, 0, 2, 0, 0, 4, 0.7, 0, 4, 3, 0, 0, 3, 0;
  s.F.resize(3, 3);
  s.F << 4, 0, 1, 4, 1, 2, 4, 2, 3;
  s.bottom.resize(2, 2);
  s.bottom << 0, 1, 1, 2;
  return s;
}

}  // namespace

TEST_CASE("align_curve_vertices moves a curve vertex onto the bend its chord cut", "[subdivide]") {
  const BentStrip s = bent_strip();
  const spatial::TriangleQuery surface(s.V, s.F);
  const subdivide::ProjectionTarget t{&surface, s.bottom, Eigen::VectorXi::Zero(2)};
  // Three quads on the bent bottom (vertices 0..3) below y = 2 (4..7). Vertex 1 lies 0.3 short
  // of the bend, so the chord 1-2 cuts it; the others' chords lie on the curve.
  Eigen::MatrixXd V(8, 3);
  V << 0, 0, 0, 1.7, 0, 0, 2.8, 0.28, 0, 4, 0.7, 0,  //
      0, 2, 0, 1.33, 2, 0, 2.67, 2, 0, 4, 2, 0;
  quadmesh::QuadMesh m = subdivide::test::three_quad_strip(V);
  const std::vector<double> before = subdivide::test::quad_qualities(m);
  const quadmesh::QuadMesh start = m;

  const double aligned_before = subdivide::curve_alignment(t, m);
  const subdivide::CurveAlignment r = subdivide::align_curve_vertices(t, m, 0.7);
  INFO("alignment " << r.aligned_before << " -> " << r.aligned_after);
  CHECK(r.aligned_before == Approx(aligned_before));
  CHECK(aligned_before < 0.95);
  CHECK(r.n_moves == 1);
  CHECK((m.V.row(1) - Eigen::RowVector3d(2, 0, 0)).norm() < 1e-12);
  CHECK(m.V.row(2) == start.V.row(2));  // its chords already lay on the curve
  CHECK(r.aligned_after == Approx(1.0));
  CHECK(r.aligned_after == Approx(subdivide::curve_alignment(t, m)));
  for (int c : m.corners) CHECK(m.V.row(c) == start.V.row(c));
  CHECK(subdivide::test::keeps_quality(m, before, 0.7));

  // min_quality 1: the move is kept only if no quad gets worse at all.
  quadmesh::QuadMesh strict = start;
  subdivide::align_curve_vertices(t, strict, 1.0);
  CHECK(subdivide::test::keeps_quality(strict, before, 1.0));
}

TEST_CASE("align_curve_vertices leaves curves that lie on their edges alone", "[subdivide]") {
  const subdivide::test::SquareTarget square;
  const subdivide::ProjectionTarget& t = square.target;
  quadmesh::QuadMesh m = subdivide::test::grid(3);
  m.V.row(1) << 0.7, 0, 0;  // unevenly spaced, but every chord lies on its side
  const quadmesh::QuadMesh start = m;
  const subdivide::CurveAlignment r = subdivide::align_curve_vertices(t, m);
  CHECK(r.n_moves == 0);
  CHECK(r.aligned_before == Approx(1.0));
  CHECK(m.V == start.V);
}

TEST_CASE("align_curve_vertices aligns a closed curve without corners", "[subdivide]") {
  // grid(3) with its corner marks dropped: the square's boundary is one loop of sliding
  // vertices. Vertex 3 sits 0.2 short of the square's corner (3, 0), so its chord up the right
  // side cuts the corner.
  const subdivide::test::SquareTarget square;
  const subdivide::ProjectionTarget& t = square.target;
  quadmesh::QuadMesh m = subdivide::test::grid(3);
  m.corners.resize(0);
  m.V.row(3) << 2.8, 0, 0;
  const double aligned_before = subdivide::curve_alignment(t, m);
  const subdivide::CurveAlignment r = subdivide::align_curve_vertices(t, m, 0.3);
  INFO("alignment " << aligned_before << " -> " << r.aligned_after);
  CHECK(aligned_before < 0.97);
  CHECK(r.n_moves >= 1);
  CHECK((m.V.row(3) - Eigen::RowVector3d(3, 0, 0)).norm() < 1e-12);
  CHECK(r.aligned_after == Approx(1.0));
}
