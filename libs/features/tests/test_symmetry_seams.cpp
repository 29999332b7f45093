// Seams that break a rotational symmetry: a tube (a region between two closed curves without
// corners) gets a feature curve from rim to rim along it, a round disk (a region bounded by one
// closed curve without corners) one across it; nothing else does.

#include <cmath>
#include <numbers>
#include <vector>

#include <catch2/catch.hpp>

#include "specquad/features/feature_graph.hpp"
#include "specquad/features/symmetry_seams.hpp"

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

/// The #F x 3 matrix of a list of triangles.
Eigen::MatrixXi face_matrix(const std::vector<Eigen::RowVector3i>& faces) {
  Eigen::MatrixXi F(static_cast<Eigen::Index>(faces.size()), 3);
  for (std::size_t f = 0; f < faces.size(); ++f) F.row(static_cast<Eigen::Index>(f)) = faces[f];
  return F;
}

/// A polar grid of the ellipse x^2/a^2 + y^2/b^2 <= 1 (a dome z = h (1 - rho^2) over it if h > 0):
/// nr rings of nt vertices around a centre vertex.
Mesh polar_disk(double a, double b, int nr, int nt, double h = 0.0) {
  Mesh m;
  m.V.resize(1 + nr * nt, 3);
  m.V.row(0) << 0, 0, h;
  for (int i = 1; i <= nr; ++i)
    for (int j = 0; j < nt; ++j) {
      const double rho = static_cast<double>(i) / nr, t = 2 * std::numbers::pi * (j + 0.5 * i) / nt;
      m.V.row(1 + (i - 1) * nt + j) << a * rho * std::cos(t), b * rho * std::sin(t),
          h * (1 - rho * rho);
    }
  std::vector<Eigen::RowVector3i> faces;
  const auto at = [&](int i, int j) { return i == 0 ? 0 : 1 + (i - 1) * nt + (j % nt); };
  for (int j = 0; j < nt; ++j) faces.emplace_back(0, at(1, j), at(1, j + 1));
  for (int i = 1; i < nr; ++i)
    for (int j = 0; j < nt; ++j) {
      faces.emplace_back(at(i, j), at(i + 1, j), at(i + 1, j + 1));
      faces.emplace_back(at(i, j), at(i + 1, j + 1), at(i, j + 1));
    }
  m.F = face_matrix(faces);
  return m;
}

/// The seam's length: the total length of g's feature edges.
double feature_length(const Mesh& m, const FeatureGraph& g) {
  double length = 0.0;
  for (Eigen::Index e = 0; e < g.curve_edges.rows(); ++e)
    if (g.edge_kind[e] == CurveKind::Feature)
      length += (m.V.row(g.curve_edges(e, 0)) - m.V.row(g.curve_edges(e, 1))).norm();
  return length;
}

}  // namespace

TEST_CASE("add_disk_seams: a round disk gets one seam across it, from rim to rim") {
  const Mesh m = polar_disk(1.0, 1.0, 12, 64);
  const FeatureGraph g = detect_features(m.V, m.F, FeatureOptions{});
  REQUIRE(g.n_curves() == 1);
  REQUIRE(g.corners.empty());
  int n_seams = -1;
  const FeatureGraph seamed = add_disk_seams(m.V, m.F, g, &n_seams);
  CHECK(n_seams == 1);
  // Its ends are two rim vertices a diameter apart (the rim's vertices are 2 pi / 64 apart), made
  // corners; the disk's rim is now two curves between them, and the seam a third.
  REQUIRE(seamed.corners.size() == 2);
  const Eigen::RowVector3d a = m.V.row(seamed.corners[0]), b = m.V.row(seamed.corners[1]);
  CHECK(a.norm() == Approx(1.0));
  CHECK(b.norm() == Approx(1.0));
  CHECK((a - b).norm() > 2.0 * std::cos(std::numbers::pi / 64));
  CHECK(seamed.n_curves() == 3);
  // A shortest chain of the grid's edges: not much longer than the diameter, and off the rim.
  CHECK(feature_length(m, seamed) < 1.1 * (a - b).norm());
  for (int c = 0; c < seamed.n_curves(); ++c)
    if (seamed.curve_kind[c] == CurveKind::Feature)
      for (std::size_t i = 1; i + 1 < seamed.curves[c].size(); ++i)
        CHECK(m.V.row(seamed.curves[c][i]).norm() < 1.0 - 1e-9);
  // Seamed again: its rim has corners now, so nothing more is added.
  int again = -1;
  add_disk_seams(m.V, m.F, seamed, &again);
  CHECK(again == 0);
}

TEST_CASE("add_disk_seams: an ellipse's seam is its major axis, a dome's runs over the top") {
  const Mesh ellipse = polar_disk(2.0, 1.0, 12, 64);
  const FeatureGraph e =
      add_disk_seams(ellipse.V, ellipse.F, detect_features(ellipse.V, ellipse.F, FeatureOptions{}));
  REQUIRE(e.corners.size() == 2);
  for (int v : e.corners) CHECK(std::abs(ellipse.V(v, 0)) > 1.99);

  // A paraboloid cap of height 1 over the unit disk: no sharp edge, one boundary loop. The seam
  // is a chain over the cap, about as long as the parabola's arc from rim to rim (2.96).
  const Mesh dome = polar_disk(1.0, 1.0, 12, 64, 1.0);
  int n_seams = -1;
  const FeatureGraph d =
      add_disk_seams(dome.V, dome.F, detect_features(dome.V, dome.F, FeatureOptions{}), &n_seams);
  CHECK(n_seams == 1);
  CHECK(feature_length(dome, d) > 2.9);
  CHECK(feature_length(dome, d) < 3.3);
}

TEST_CASE("add_disk_seams: a test tube's seam runs over its top, not around its rim") {
  // A hemisphere on an open cylinder of height 1.5: the half rim (pi) is shorter than the way
  // over the top (pi + 3), so the shortest chain between the seam's ends would hug the rim.
  const int nu = 64, nv = 40;
  Mesh m;
  m.V.resize(nu * nv + 1, 3);
  const double height = 1.5, length = height + std::numbers::pi / 2;
  for (int i = 0; i < nu; ++i)
    for (int j = 0; j < nv; ++j) {
      const double s = length * j / nv, t = 2 * std::numbers::pi * i / nu;
      const double r = s < height ? 1.0 : std::cos(s - height);
      const double z = s < height ? s : height + std::sin(s - height);
      m.V.row(i * nv + j) << r * std::cos(t), r * std::sin(t), z;
    }
  m.V.row(nu * nv) << 0, 0, height + 1;  // the pole
  std::vector<Eigen::RowVector3i> faces;
  for (int i = 0; i < nu; ++i) {
    const int i1 = (i + 1) % nu;
    for (int j = 0; j + 1 < nv; ++j) {
      const int a = i * nv + j, b = i1 * nv + j;
      faces.emplace_back(a, b, b + 1);
      faces.emplace_back(a, b + 1, a + 1);
    }
    faces.emplace_back(i * nv + nv - 1, i1 * nv + nv - 1, nu * nv);
  }
  m.F = face_matrix(faces);
  int n_seams = -1;
  const FeatureGraph seamed =
      add_disk_seams(m.V, m.F, detect_features(m.V, m.F, FeatureOptions{}), &n_seams);
  REQUIRE(n_seams == 1);
  double top = 0.0;
  for (Eigen::Index e = 0; e < seamed.curve_edges.rows(); ++e)
    if (seamed.edge_kind[e] == CurveKind::Feature)
      top = std::max(top, m.V(seamed.curve_edges(e, 0), 2));
  CHECK(top > height + 0.9);
  CHECK(feature_length(m, seamed) > 5.5);  // up, over and down: about 2 x 1.5 + pi
}

TEST_CASE("add_disk_seams: not on a tube, a square or a closed surface") {
  int n_seams = -1;
  const Mesh tube = open_cylinder(40, 10);
  add_disk_seams(tube.V, tube.F, detect_features(tube.V, tube.F, FeatureOptions{}), &n_seams);
  CHECK(n_seams == 0);

  // A disk whose rim has corners (the square [0,1]^2 as a grid): nothing to break.
  Mesh square;
  square.V.resize(36, 3);
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6; ++j) square.V.row(i * 6 + j) << i / 5.0, j / 5.0, 0.0;
  square.F.resize(50, 3);
  for (int i = 0, f = 0; i < 5; ++i)
    for (int j = 0; j < 5; ++j) {
      const int a = i * 6 + j;
      square.F.row(f++) << a, a + 6, a + 7;
      square.F.row(f++) << a, a + 7, a + 1;
    }
  const FeatureGraph g = detect_features(square.V, square.F, FeatureOptions{});
  REQUIRE(g.corners.size() == 4);
  add_disk_seams(square.V, square.F, g, &n_seams);
  CHECK(n_seams == 0);

  // A closed tetrahedron has no border at all (and four sharp-edged regions with corners).
  Eigen::MatrixXd V(4, 3);
  V << 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1;
  Eigen::MatrixXi F(4, 3);
  F << 0, 2, 1, 0, 1, 3, 0, 3, 2, 1, 2, 3;
  add_disk_seams(V, F, detect_features(V, F, FeatureOptions{}), &n_seams);
  CHECK(n_seams == 0);
}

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
