// Feature curves of the CAD examples at the default angles (feature 30, corner 40 degrees), on
// the meshes normalised to [-1,1]^3 as prep-features does.
//
// How the counts were verified (independently of the chaining code): the curves were dumped with
// their end vertices, lengths and centroids, and rendered (flat-shaded orthographic views with the
// curves coloured and corners dotted), and compared with the models' known geometry; the geometric
// facts that pin the counts are re-checked below.
//
// fandisk (Hoppe's CAD part): 722 sharp edges (the data sheet's 'sharp>30' column), 35 open
// curves, 25 corners, no closed curve. Corners: 4 on the flat end face x = +max (the rectangle
// outline of that face: 4 curves), 10 on the flat end face x = -max (its 10-sided profile
// outline: 10 curves); the remaining creases run along x between the two ends. 22 corners are
// T-junctions (degree 3), 2 are the well-known "darts" where a crease fades into the smooth top
// surface (degree 1), and 1 is a degree-2 vertex where a crease folds back by 160.6 degrees
// (the V on the top). The largest turning at any other curve vertex is 22.7 degrees, far from
// the 40-degree corner angle, so the count is not fragile. Degree sum 22*3 + 2*1 + 2 = 70 =
// 2 * 35 curve ends.
//
// block (box with two cylindrical bosses on +-z and two perpendicular through holes along x and
// y that intersect inside; genus 3): 1027 sharp edges (data sheet), 25 curves, 18 corners:
//  * 12 box edges, open curves of length ~1.05 between the 8 box corners (degree 3);
//  * 8 closed corner-free circles: each boss's top rim and base rim (radius ~0.368, planes
//    z = +-0.999 and +-0.527) and the 4 hole rims (radius ~0.317, planes x = +-0.526 and
//    y = +-0.526);
//  * 4 arcs of the cylinder-cylinder intersection (the two half ellipses in the planes x = y and
//    x = -y); their crease angle goes to 0 where the cylinders become tangent (top and bottom of
//    the holes), so each arc ends at two degree-1 darts: 8 corners;
//  * 1 short piece (2 edges, length 0.073 > min fragment length 0.05) of the x = y arc, cut off
//    by a small gap where the tessellated crease angle dips below 30 degrees: 2 more darts.
// 12 + 8 + 4 + 1 = 25 curves; 8 + 8 + 2 = 18 corners. Max turning at a non-corner: 19.2 degrees.

#include <algorithm>
#include <cmath>
#include <map>
#include <vector>

#include <catch2/catch.hpp>

#include "load_off.hpp"
#include "specquad/features/feature_graph.hpp"

using namespace specquad::features;
using test_support::load_example;

namespace {

/// Curve-graph degree of every vertex.
std::map<int, int> curve_degrees(const FeatureGraph& g) {
  std::map<int, int> degree;
  for (int i = 0; i < g.curve_edges.rows(); ++i) {
    ++degree[g.curve_edges(i, 0)];
    ++degree[g.curve_edges(i, 1)];
  }
  return degree;
}

/// Number of corners of each graph degree.
std::map<int, int> corner_degree_histogram(const FeatureGraph& g) {
  const auto degree = curve_degrees(g);
  std::map<int, int> histogram;
  for (int c : g.corners) ++histogram[degree.at(c)];
  return histogram;
}

int closed_curves(const FeatureGraph& g) {
  int n = 0;
  for (const auto& c : g.curves) n += c.front() == c.back();
  return n;
}

/// True if every vertex of the curve has coordinate `axis` within tol of `value`.
bool curve_on_plane(const Eigen::MatrixXd& V, const std::vector<int>& curve, int axis, double value,
                    double tol) {
  for (int v : curve)
    if (std::abs(V(v, axis) - value) > tol) return false;
  return true;
}

}  // namespace

TEST_CASE("fandisk: 722 sharp edges, 35 curves, 25 corners, closed surface", "[features]") {
  const auto m = load_example("fandisk", true);
  FeatureReport report;
  const FeatureGraph g = detect_features(m.V, m.F, FeatureOptions{}, &report);
  CHECK(report.n_sharp_edges == 722);
  CHECK(report.n_fragments_removed == 0);
  CHECK(g.n_boundary_loops == 0);
  CHECK(g.n_feature_edges() == 722);
  CHECK(g.n_curves() == 35);
  CHECK(g.corners.size() == 25);
  CHECK(closed_curves(g) == 0);
  CHECK(corner_degree_histogram(g) == std::map<int, int>{{1, 2}, {2, 1}, {3, 22}});

  // The two flat end faces x = +-max: 4 and 10 corners, outlined by 4 and 10 curves.
  const double x_max = m.V.col(0).maxCoeff(), x_min = m.V.col(0).minCoeff();
  int corners_at_max = 0, corners_at_min = 0, curves_at_max = 0, curves_at_min = 0;
  for (int c : g.corners) {
    corners_at_max += std::abs(m.V(c, 0) - x_max) < 1e-6;
    corners_at_min += std::abs(m.V(c, 0) - x_min) < 1e-6;
  }
  for (const auto& c : g.curves) {
    curves_at_max += curve_on_plane(m.V, c, 0, x_max, 1e-6);
    curves_at_min += curve_on_plane(m.V, c, 0, x_min, 1e-6);
  }
  CHECK(corners_at_max == 4);
  CHECK(corners_at_min == 10);
  CHECK(curves_at_max == 4);
  CHECK(curves_at_min == 10);
}

TEST_CASE("block: 1027 sharp edges, 25 curves (8 closed circles), 18 corners", "[features]") {
  const auto m = load_example("block", true);
  FeatureReport report;
  const FeatureGraph g = detect_features(m.V, m.F, FeatureOptions{}, &report);
  CHECK(report.n_sharp_edges == 1027);
  CHECK(report.n_fragments_removed == 0);
  CHECK(g.n_boundary_loops == 0);
  CHECK(g.n_curves() == 25);
  CHECK(g.corners.size() == 18);
  CHECK(corner_degree_histogram(g) == std::map<int, int>{{1, 10}, {3, 8}});

  // The degree-3 corners are the box corners (|x|, |y|, |z| ~ 0.525).
  const auto degree = curve_degrees(g);
  for (int c : g.corners)
    if (degree.at(c) == 3)
      for (int k = 0; k < 3; ++k) CHECK(std::abs(std::abs(m.V(c, k)) - 0.525) < 0.002);

  // 8 closed curves, each a planar circle about an axis: one coordinate constant, constant radius.
  REQUIRE(closed_curves(g) == 8);
  int boss_rims = 0, hole_rims = 0;
  for (const auto& c : g.curves) {
    if (c.front() != c.back()) continue;
    int axis = -1;
    for (int k = 0; k < 3; ++k)
      if (curve_on_plane(m.V, c, k, m.V(c[0], k), 0.01)) axis = k;
    REQUIRE(axis >= 0);
    double r_min = 1e9, r_max = 0;
    for (int v : c) {
      Eigen::RowVector3d p = m.V.row(v);
      p(axis) = 0;
      r_min = std::min(r_min, p.norm());
      r_max = std::max(r_max, p.norm());
    }
    CHECK(r_max - r_min < 0.01);
    if (axis == 2 && std::abs(r_max - 0.368) < 0.01) ++boss_rims;
    if (axis != 2 && std::abs(r_max - 0.317) < 0.01) ++hole_rims;
  }
  CHECK(boss_rims == 4);
  CHECK(hole_rims == 4);
}
