#include <catch2/catch.hpp>
#include <cmath>
#include <numbers>

#include "specquad/subdivide/reflex_corners.hpp"

using namespace specquad;

namespace {

/// A fan of `n` triangles (0, k, k+1) around vertex 0 at the origin, counter-clockwise seen from
/// +z, spokes k = 1..n at angle (k - 1) * step; closed (the last triangle back to spoke 1) when
/// `closed`.
struct Fan {
  Eigen::MatrixXd V;
  Eigen::MatrixXi F;
  std::vector<int> faces;
};

Fan fan(int n, double step, bool closed) {
  const int spokes = closed ? n : n + 1;
  Fan f;
  f.V.resize(spokes + 1, 3);
  f.V.row(0) << 0, 0, 0;
  for (int k = 0; k < spokes; ++k) f.V.row(k + 1) << std::cos(k * step), std::sin(k * step), 0;
  f.F.resize(n, 3);
  for (int t = 0; t < n; ++t) {
    f.F.row(t) << 0, t + 1, (t + 1) % spokes + 1;
    f.faces.push_back(t);
  }
  return f;
}

}  // namespace

TEST_CASE("the sector angle sums the triangles' angles counter-clockwise from one edge to another",
          "[subdivide][reflex]") {
  const double pi = std::numbers::pi;
  const Fan f = fan(8, pi / 4, true);
  // Spokes 1..8 at 0, 45, ..., 315 degrees.
  CHECK(subdivide::surface_sector_angle(f.V, f.F, f.faces, 0, 1, 4) == Approx(3 * pi / 4));
  CHECK(subdivide::surface_sector_angle(f.V, f.F, f.faces, 0, 4, 1) == Approx(5 * pi / 4));
  CHECK(subdivide::surface_sector_angle(f.V, f.F, f.faces, 0, 8, 1) == Approx(pi / 4));
  CHECK(std::isnan(subdivide::surface_sector_angle(f.V, f.F, f.faces, 0, 3, 3)));
}

TEST_CASE("the sector angle is NaN when the walk reaches the boundary first",
          "[subdivide][reflex]") {
  const double pi = std::numbers::pi;
  const Fan f = fan(4, pi / 4, false);  // a half disc: spokes 1..5 at 0, 45, ..., 180 degrees
  CHECK(subdivide::surface_sector_angle(f.V, f.F, f.faces, 0, 1, 5) == Approx(pi));
  CHECK(subdivide::surface_sector_angle(f.V, f.F, f.faces, 0, 2, 4) == Approx(pi / 2));
  CHECK(std::isnan(subdivide::surface_sector_angle(f.V, f.F, f.faces, 0, 4, 2)));
}
