#include <catch2/catch.hpp>
#include <cmath>
#include <numbers>

#include "grid_mesh.hpp"
#include "specquad/spatial/closest_point.hpp"
#include "specquad/subdivide/balance_curve_chords.hpp"
#include "specquad/subdivide/untangle.hpp"

using namespace specquad;

namespace {

/// A quarter disk of radius 1 in the plane z = 0 as a fan of `n` triangles around the origin;
/// its arc (spokes 1..n+1) is curve 0.
struct QuarterDisk {
  Eigen::MatrixXd V;
  Eigen::MatrixXi F;
  Eigen::MatrixXi arc;
};

QuarterDisk quarter_disk(int n) {
  QuarterDisk d;
  d.V.resize(n + 2, 3);
  d.V.row(0) << 0, 0, 0;
  for (int k = 0; k <= n; ++k) {
    const double a = 0.5 * std::numbers::pi * k / n;
    d.V.row(k + 1) << std::cos(a), std::sin(a), 0;
  }
  d.F.resize(n, 3);
  d.arc.resize(n, 2);
  for (int t = 0; t < n; ++t) d.F.row(t) << 0, t + 1, t + 2, d.arc.row(t) << t + 1, t + 2;
  return d;
}

/// A point at angle `deg` degrees and radius `r`.
Eigen::RowVector3d polar(double r, double deg) {
  const double a = deg * std::numbers::pi / 180;
  return {r * std::cos(a), r * std::sin(a), 0.0};
}

}  // namespace

TEST_CASE("balance_curve_chords spreads curve vertices along a bend and keeps quads",
          "[subdivide]") {
  const QuarterDisk d = quarter_disk(90);
  const spatial::TriangleQuery surface(d.V, d.F);
  const subdivide::ProjectionTarget t{&surface, d.arc, Eigen::VectorXi::Zero(d.arc.rows())};
  // A strip of three quads between the arc (outer vertices 0..3) and radius 0.6 (4..7); the arc's
  // vertices crowd at its start, so the last chord spans 60 of its 90 degrees.
  Eigen::MatrixXd V(8, 3);
  const double outer[4] = {0, 12, 30, 90}, inner[4] = {0, 30, 60, 90};
  for (int k = 0; k < 4; ++k) V.row(k) = polar(1.0, outer[k]), V.row(4 + k) = polar(0.6, inner[k]);
  quadmesh::QuadMesh m = subdivide::test::three_quad_strip(V);
  const std::vector<double> before = subdivide::test::quad_qualities(m);
  const quadmesh::QuadMesh start = m;

  const subdivide::ChordBalance r = subdivide::balance_curve_chords(t, m, 0.5);
  INFO("chord gap " << r.max_gap_before << " -> " << r.max_gap_after);
  CHECK(r.n_moves > 0);
  CHECK(r.max_gap_before == Approx(1 - std::cos(std::numbers::pi / 6)).epsilon(1e-3));  // 60 deg
  CHECK(r.max_gap_after < 0.6 * r.max_gap_before);
  CHECK(r.max_gap_after == Approx(subdivide::max_curve_chord_gap(t, m)));
  for (int v : {1, 2}) CHECK(std::abs(m.V.row(v).norm() - 1) < 1e-3);  // on the arc
  for (int c : m.corners) CHECK(m.V.row(c) == start.V.row(c));
  CHECK(subdivide::test::keeps_quality(m, before, 0.5));

  // min_quality 1: no quad may get worse at all.
  quadmesh::QuadMesh strict = start;
  subdivide::balance_curve_chords(t, strict, 1.0);
  CHECK(subdivide::test::keeps_quality(strict, before, 1.0));
}

TEST_CASE("balance_curve_chords leaves straight curves alone", "[subdivide]") {
  // One closed curve round the square (its corners are the grid's corners).
  const subdivide::test::SquareTarget square;
  const subdivide::ProjectionTarget& t = square.target;
  quadmesh::QuadMesh m = subdivide::test::grid(3);
  m.V.row(1) << 0.7, 0, 0;  // unevenly spaced, but every chord lies on its side
  const quadmesh::QuadMesh start = m;
  const subdivide::ChordBalance r = subdivide::balance_curve_chords(t, m);
  CHECK(r.n_moves == 0);
  CHECK(r.max_gap_before < 1e-12);
  CHECK(m.V == start.V);
}
