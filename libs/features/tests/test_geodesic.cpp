// Fast-marching geodesic distance against exact distances on the planar square.

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include <catch2/catch.hpp>

#include "load_off.hpp"
#include "specquad/core/errors.hpp"
#include "specquad/features/density.hpp"

using namespace specquad::features;
using test_support::load_example;

namespace {

struct ErrorStats {
  double max_abs = 0;       ///< max |d - exact|
  double max_below = 0;     ///< max (exact - d): how far d falls below the exact distance
  double max_relative = 0;  ///< max |d - exact| / exact over vertices with exact > 0.05
};

template <class Exact>
ErrorStats compare(const Eigen::MatrixXd& V, const Eigen::VectorXd& d, Exact exact) {
  ErrorStats s;
  for (int v = 0; v < V.rows(); ++v) {
    const double e = exact(V(v, 0), V(v, 1));
    s.max_abs = std::max(s.max_abs, std::abs(d(v) - e));
    s.max_below = std::max(s.max_below, e - d(v));
    if (e > 0.05) s.max_relative = std::max(s.max_relative, std::abs(d(v) - e) / e);
  }
  return s;
}

std::vector<int> vertices_where(const Eigen::MatrixXd& V, auto predicate) {
  std::vector<int> out;
  for (int v = 0; v < V.rows(); ++v)
    if (predicate(V(v, 0), V(v, 1))) out.push_back(v);
  return out;
}

}  // namespace

TEST_CASE("geodesic distance from a straight line of seeds is exact", "[features]") {
  const auto m = load_example("square", false);
  const auto seeds = vertices_where(m.V, [](double, double y) { return y == -1.0; });
  REQUIRE(seeds.size() > 100);
  const Eigen::VectorXd d = geodesic_distance(m.V, m.F, seeds);
  const ErrorStats s = compare(m.V, d, [](double, double y) { return y + 1.0; });
  // A planar front is reproduced exactly by the planar update. Measured: max abs error below
  // 1e-12 over distances up to 2, never below exact.
  CHECK(s.max_relative < 1e-9);
  CHECK(s.max_abs < 1e-9);
  CHECK(s.max_below < 1e-12);
}

TEST_CASE("geodesic distance from the square's boundary matches min(1-|x|, 1-|y|)", "[features]") {
  const auto m = load_example("square", false);
  const auto seeds = vertices_where(
      m.V, [](double x, double y) { return std::abs(x) == 1.0 || std::abs(y) == 1.0; });
  const Eigen::VectorXd d = geodesic_distance(m.V, m.F, seeds);
  const ErrorStats s = compare(
      m.V, d, [](double x, double y) { return std::min(1.0 - std::abs(x), 1.0 - std::abs(y)); });
  // Measured: max abs error 2.2e-6 (mean edge 0.017), relative 3.7e-5, never below exact. (Without
  // the front-agreement test, updates mixing the fronts from two sides near the diagonals fell
  // 2.5e-3 below the exact distance.)
  CHECK(s.max_abs < 1e-5);
  CHECK(s.max_relative < 1e-4);
  CHECK(s.max_below < 1e-12);
}

TEST_CASE("geodesic distance from one point is Euclidean to a few %, never below it",
          "[features]") {
  const auto m = load_example("square", false);
  Eigen::Index centre = 0;
  m.V.rowwise().squaredNorm().minCoeff(&centre);
  const Eigen::RowVector3d c = m.V.row(centre);
  const Eigen::VectorXd d = geodesic_distance(m.V, m.F, {int(centre)});
  double near_relative = 0, far_relative = 0, below = 0;
  for (int v = 0; v < m.V.rows(); ++v) {
    const double e = (m.V.row(v) - c).norm();
    below = std::max(below, e - d(v));
    if (e > 0.05) near_relative = std::max(near_relative, (d(v) - e) / e);
    if (e > 0.5) far_relative = std::max(far_relative, (d(v) - e) / e);
  }
  // First-order fast marching near a point source. Measured: 5.6% at 3.5 edge lengths from the
  // source, 1.7% beyond 0.5 (30 edge lengths); never below Euclidean.
  CHECK(near_relative < 0.07);
  CHECK(far_relative < 0.02);
  CHECK(below < 1e-12);
}

TEST_CASE("geodesic distance: unreachable vertices are infinite; bad seeds rejected",
          "[features]") {
  Eigen::MatrixXd V(6, 3);
  V << 0, 0, 0, 1, 0, 0, 0, 1, 0, 5, 0, 0, 6, 0, 0, 5, 1, 0;
  Eigen::MatrixXi F(2, 3);
  F << 0, 1, 2, 3, 4, 5;
  const Eigen::VectorXd d = geodesic_distance(V, F, {0});
  CHECK(d(0) == 0);
  CHECK(d(1) == Approx(1.0));
  CHECK(std::isinf(d(4)));
  CHECK_THROWS_AS(geodesic_distance(V, F, {6}), specquad::InvalidInput);
}

TEST_CASE("geodesic distance is deterministic", "[features]") {
  const auto m = load_example("fandisk", true);
  const Eigen::VectorXd a = geodesic_distance(m.V, m.F, {0, 100, 2000});
  const Eigen::VectorXd b = geodesic_distance(m.V, m.F, {2000, 0, 100});
  CHECK((a.array() == b.array()).all());
  CHECK(a.allFinite());
}
