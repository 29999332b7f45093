#include <cmath>
#include <numbers>

#include <catch2/catch.hpp>

#include "specquad/msc/local_amplitude.hpp"
#include "specquad/testing/planar_grid.hpp"

using namespace specquad;

TEST_CASE("the local amplitude follows a wave whose amplitude drops tenfold", "[msc]") {
  const auto g = test::planar_grid(60, 0.0);  // edge 1/30
  Eigen::MatrixXi edges;
  std::vector<int> corners;
  test::grid_curves(g, edges, corners);
  const auto c = msc::mesh_complex(g.F, static_cast<int>(g.V.rows()), edges, corners);
  const double k = 6 * std::numbers::pi;  // wavelength 1/3: 10 edges
  Eigen::VectorXd f(g.V.rows());
  for (int v = 0; v < f.size(); ++v) {
    const double x = g.V(v, 0), y = g.V(v, 1);
    f(v) = (x < 0 ? 1.0 : 0.1) * std::cos(k * x) * std::cos(k * y);
  }
  const int rings = msc::wavelength_rings(c, g.V, -k * k);
  // Mean edge: 1/30 along the grid lines, sqrt(2)/30 on the diagonals (a third of the edges).
  CHECK(rings >= 8);
  CHECK(rings <= 10);
  const Eigen::VectorXd a = msc::relative_local_amplitude(c, f, rings, 0.05);
  for (int v = 0; v < f.size(); ++v) {
    const double x = g.V(v, 0);
    if (x < -0.5) CHECK(a(v) == Approx(1.0));
    if (x > 0.5) CHECK(a(v) == Approx(0.1));
    CHECK(a(v) >= 0.05);
    CHECK(a(v) <= 1.0);
  }
  // The floor holds where f is weaker than it.
  const Eigen::VectorXd weak = msc::relative_local_amplitude(c, f, rings, 0.5);
  for (int v = 0; v < f.size(); ++v)
    if (g.V(v, 0) > 0.5) CHECK(weak(v) == 0.5);
  CHECK(msc::relative_local_amplitude(c, Eigen::VectorXd::Zero(f.size()), 3, 0.05).minCoeff() ==
        1.0);
}
