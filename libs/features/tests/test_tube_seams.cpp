// Seams across tubes: a region between two closed curves without corners gets a feature curve
// from rim to rim; nothing else does.

#include <cmath>
#include <numbers>

#include <catch2/catch.hpp>

#include "specquad/features/feature_graph.hpp"
#include "specquad/features/tube_seams.hpp"

using namespace specquad::features;

namespace {

struct Mesh {
  Eigen::MatrixXd V;
  Eigen::MatrixXi F;
};

/// An open cylinder of radius 1 and height 2: nu x nv squares split into two triangles.
Mesh open_cylinder(int nu, int nv) {
  Mesh m;
  m.V.resize(nu * (nv + 1), 3);
  for (int i = 0; i < nu; ++i)
    for (int j = 0; j <= nv; ++j) {
      const double t = 2 * std::numbers::pi * i / nu;
      m.V.row(i * (nv + 1) + j) << std::cos(t), std::sin(t), 2.0 * j / nv;
    }
  m.F.resize(2 * nu * nv, 3);
  int f = 0;
  for (int i = 0; i < nu; ++i)
    for (int j = 0; j < nv; ++j) {
      const int a = i * (nv + 1) + j, b = ((i + 1) % nu) * (nv + 1) + j;
      m.F.row(f++) << a, b, b + 1;
      m.F.row(f++) << a, b + 1, a + 1;
    }
  return m;
}

}  // namespace

TEST_CASE("add_tube_seams: an open cylinder gets one seam from rim to rim") {
  const Mesh m = open_cylinder(40, 10);
  const FeatureGraph g = detect_features(m.V, m.F, FeatureOptions{});
  REQUIRE(g.n_curves() == 2);
  REQUIRE(g.corners.empty());
  int n_seams = -1;
  const FeatureGraph seamed = add_tube_seams(m.V, m.F, g, &n_seams);
  CHECK(n_seams == 1);
  // The seam is the straight line of 10 axial edges (the shortest path); its ends are corners,
  // one on each rim, which split each rim into one curve from the corner back to itself.
  CHECK(seamed.n_feature_edges() == 10);
  REQUIRE(seamed.corners.size() == 2);
  const double z0 = m.V(seamed.corners[0], 2), z1 = m.V(seamed.corners[1], 2);
  CHECK(std::min(z0, z1) == 0.0);
  CHECK(std::max(z0, z1) == 2.0);
  CHECK(seamed.n_curves() == 3);
  for (int c = 0; c < seamed.n_curves(); ++c) {
    const auto& chain = seamed.curves[c];
    if (seamed.curve_kind[c] == CurveKind::Feature) {
      for (int v : chain)
        CHECK(std::hypot(m.V(v, 0) - m.V(chain[0], 0), m.V(v, 1) - m.V(chain[0], 1)) < 1e-12);
    }
  }
  // Seamed again: the rims have corners now, so nothing more is added.
  int again = -1;
  add_tube_seams(m.V, m.F, seamed, &again);
  CHECK(again == 0);
}

TEST_CASE("add_tube_seams: not on a disk, nor on a tube whose rim has a corner") {
  // A disk: one boundary loop.
  const int n = 24;
  Eigen::MatrixXd V(n + 1, 3);
  Eigen::MatrixXi F(n, 3);
  V.row(n) << 0, 0, 0;
  for (int i = 0; i < n; ++i) {
    const double t = 2 * std::numbers::pi * i / n;
    V.row(i) << std::cos(t), std::sin(t), 0;
    F.row(i) << i, (i + 1) % n, n;
  }
  int n_seams = -1;
  add_tube_seams(V, F, detect_features(V, F, FeatureOptions{}), &n_seams);
  CHECK(n_seams == 0);

  // A cylinder with a kink in its bottom rim (a corner there): symmetry is broken already.
  Mesh m = open_cylinder(40, 10);
  m.V(0, 2) = 0.5;  // vertex 0 is on the bottom rim
  const FeatureGraph g = detect_features(m.V, m.F, FeatureOptions{});
  REQUIRE(!g.corners.empty());
  add_tube_seams(m.V, m.F, g, &n_seams);
  CHECK(n_seams == 0);
}
