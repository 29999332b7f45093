// Principal curvature, heat averaging and the curvature density, against surfaces whose curvature
// is known in closed form: a plane, a cylinder and the apex of a paraboloid.

#include <cmath>

#include <catch2/catch.hpp>

#include "specquad/features/curvature.hpp"
#include "specquad/features/density.hpp"
#include "specquad/testing/planar_grid.hpp"

using namespace specquad::features;
using specquad::test::planar_grid;
using specquad::test::PlanarGrid;

namespace {

/// The planar grid on [-1,1]^2 rolled into a cylinder of radius R around the y axis: x becomes
/// the arc length x = R theta (a third of the circumference at R = 1). Largest principal
/// curvature 1/R, the other 0.
PlanarGrid cylinder(int n, double R) {
  PlanarGrid g = planar_grid(n, 0.0);
  for (Eigen::Index v = 0; v < g.V.rows(); ++v) {
    const double theta = g.V(v, 0) / R;
    g.V(v, 0) = R * std::sin(theta);
    g.V(v, 2) = R * (1.0 - std::cos(theta));
  }
  return g;
}

bool interior(const PlanarGrid& g, int i, int j, int margin) {
  return i >= margin && j >= margin && i <= g.n - margin && j <= g.n - margin;
}

/// The grid with its boundary as curves (the only curves).
FeatureGraph boundary_graph(const PlanarGrid& g) {
  Eigen::MatrixXi edges;
  std::vector<int> corners;
  specquad::test::grid_curves(g, edges, corners);
  return build_feature_graph(
      g.V, g.F, edges, std::vector<CurveKind>(edges.rows(), CurveKind::Boundary), corners, 40.0);
}

}  // namespace

TEST_CASE("largest principal curvature: 0 on a plane, 1/R on a cylinder, c at a paraboloid's apex",
          "[features][curvature]") {
  const PlanarGrid plane = planar_grid(20, 0.3);
  const Eigen::VectorXd flat = max_principal_curvature(plane.V, plane.F);
  for (int j = 1; j < plane.n; ++j)
    for (int i = 1; i < plane.n; ++i)
      CHECK(flat(plane.index(i, j)) == Approx(0.0).margin(1e-6));  // sqrt of a rounded K

  for (double R : {0.5, 2.0}) {
    const PlanarGrid c = cylinder(40, R);
    const Eigen::VectorXd kappa = max_principal_curvature(c.V, c.F);
    for (int j = 0; j <= c.n; ++j)
      for (int i = 0; i <= c.n; ++i)
        if (interior(c, i, j, 1)) CHECK(kappa(c.index(i, j)) == Approx(1.0 / R).epsilon(0.02));
  }

  // z = c (x^2 + y^2) / 2: both principal curvatures are c at the apex.
  PlanarGrid p = planar_grid(40, 0.0);
  const double curvature = 0.8;
  for (Eigen::Index v = 0; v < p.V.rows(); ++v)
    p.V(v, 2) = 0.5 * curvature * p.V.row(v).head<2>().squaredNorm();
  CHECK(max_principal_curvature(p.V, p.F)(p.index(20, 20)) == Approx(curvature).epsilon(0.02));
}

TEST_CASE("the heat average keeps constants, ignores unweighted values and stays in range",
          "[features][curvature]") {
  const PlanarGrid g = planar_grid(20, 0.2);
  const Eigen::Index n = g.V.rows();
  // Weighted values all 1, unweighted ones 100: every vertex averages to 1.
  Eigen::VectorXd values = Eigen::VectorXd::Ones(n), weights = Eigen::VectorXd::Ones(n);
  for (Eigen::Index v = 0; v < n; ++v)
    if (g.V(v, 0) < 0) values(v) = 100.0, weights(v) = 0.0;
  const Eigen::VectorXd one = weighted_heat_average(g.V, g.F, values, weights, 0.3);
  CHECK(one.minCoeff() == Approx(1.0).epsilon(1e-10));
  CHECK(one.maxCoeff() == Approx(1.0).epsilon(1e-10));
  // A step from 0 to 1 is smoothed: monotone across it, within [0, 1], untouched far away.
  Eigen::VectorXd step(n);
  for (Eigen::Index v = 0; v < n; ++v) step(v) = g.V(v, 0) > 0 ? 1.0 : 0.0;
  const Eigen::VectorXd s = weighted_heat_average(g.V, g.F, step, Eigen::VectorXd::Ones(n), 0.1);
  CHECK(s.minCoeff() >= -1e-12);
  CHECK(s.maxCoeff() <= 1.0 + 1e-12);
  CHECK(s(g.index(0, 10)) < 0.01);
  CHECK(s(g.index(20, 10)) > 0.99);
  CHECK(s(g.index(9, 10)) > 0.05);
  CHECK(s(g.index(11, 10)) < 0.95);
}

TEST_CASE("curvature density: 1 + alpha / R on a cylinder, set by its interior only",
          "[features][curvature]") {
  const double R = 0.5, alpha = 2.0;
  const PlanarGrid c = cylinder(40, R);
  const Eigen::VectorXd r = curvature_density(c.V, c.F, boundary_graph(c), alpha, 0.1);
  for (int j = 0; j <= c.n; ++j)
    for (int i = 0; i <= c.n; ++i)  // the boundary vertices' curvature has no weight
      CHECK(r(c.index(i, j)) == Approx(1.0 + alpha / R).epsilon(0.02));
  // Through evaluate_density, as prep-features calls it.
  const Eigen::VectorXd same =
      evaluate_density(parse_density_spec("curvature:2,0.1"), c.V, c.F, boundary_graph(c), {}, 0);
  CHECK((same - r).cwiseAbs().maxCoeff() == 0.0);
  // alpha 0 is uniform.
  CHECK(curvature_density(c.V, c.F, boundary_graph(c), 0.0, 0.1) ==
        Eigen::VectorXd::Ones(c.V.rows()));
}
