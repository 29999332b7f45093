#include <catch2/catch.hpp>
#include <cmath>

#include "grid_fixtures.hpp"
#include "specquad/report/size_fidelity.hpp"

using namespace specquad::report;

namespace {

/// Input: the grid [0,4]^2 (unit squares), r = 1 except r = r_k at vertices (2k, 2) for k = 0..2.
/// Quads: one square centred on each of those vertices with side s_k.
struct Setup {
  SurfaceReference input;
  Eigen::MatrixXd V;
  Eigen::MatrixXi Q;
};

Setup squares(const double (&r)[3], const double (&side)[3]) {
  Setup s;
  s.input = test::grid_surface(4, 1.0);
  s.V.resize(12, 3);
  s.Q.resize(3, 4);
  for (int k = 0; k < 3; ++k) {
    s.input.r[test::grid_index(4, 2 * k, 2)] = r[k];
    const double x = 2 * k, y = 2, h = side[k] / 2;
    s.V.row(4 * k) << x - h, y - h, 0;
    s.V.row(4 * k + 1) << x + h, y - h, 0;
    s.V.row(4 * k + 2) << x + h, y + h, 0;
    s.V.row(4 * k + 3) << x - h, y + h, 0;
    s.Q.row(k) << 4 * k, 4 * k + 1, 4 * k + 2, 4 * k + 3;
  }
  return s;
}

SizeFigures measure(const Setup& s) {
  return size_fidelity(s.V, s.Q, s.input, TriangleQuery(s.input.V, s.input.F));
}

}  // namespace

TEST_CASE("quads whose size is C / sqrt(r) have size fidelity 0") {
  const auto f = measure(squares({1.0, 4.0, 16.0}, {0.8, 0.4, 0.2}));
  CHECK(f.rms_log2_size_ratio == Approx(0.0).margin(1e-12));
  CHECK(f.max_abs_log2_size_ratio == Approx(0.0).margin(1e-12));
  CHECK(f.size_constant == Approx(0.8));
}

TEST_CASE("equal quads on a density that varies by 4 are off by half a size step") {
  // e = log2(s sqrt(r)) = {0, 1} + log2(0.5): the fitted constant takes the mean, RMS 0.5.
  const auto f = measure(squares({1.0, 4.0, 4.0}, {0.5, 0.5, 0.5}));
  const double e0 = 0.0, e1 = 1.0, c = (e0 + 2 * e1) / 3;
  CHECK(f.rms_log2_size_ratio ==
        Approx(std::sqrt(((e0 - c) * (e0 - c) + 2 * (e1 - c) * (e1 - c)) / 3)));
  CHECK(f.max_abs_log2_size_ratio == Approx(c - e0));
}

TEST_CASE("a uniform grid on uniform density has size fidelity 0") {
  const auto m = test::grid_quad_mesh(5, 0.3);
  const auto s = test::grid_surface(5, 0.3);
  const auto f = size_fidelity(m.V, m.Q, s, TriangleQuery(s.V, s.F));
  CHECK(f.rms_log2_size_ratio == Approx(0.0).margin(1e-12));
  CHECK(f.size_constant == Approx(0.3));
}
