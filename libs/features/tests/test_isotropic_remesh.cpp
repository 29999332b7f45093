// Isotropic remeshing of a sliver mesh: the surface, the curves and the corners stay; the
// slivers go.

#include <cmath>

#include <Eigen/Geometry>
#include <catch2/catch.hpp>

#include "specquad/core/errors.hpp"
#include "specquad/features/feature_graph.hpp"
#include "specquad/features/isotropic_remesh.hpp"
#include "specquad/features/thin_corners.hpp"
#include "specquad/mesh/edge_topology.hpp"

using namespace specquad::features;

namespace {

struct Mesh {
  Eigen::MatrixXd V;
  Eigen::MatrixXi F;
};

/// An L-shaped open sheet folded along y = 1, z = 0: sheet A at z = 0 (y in [0, 1]), sheet B at
/// y = 1 (z in [0, 1]), x in [0, 1]. Each sheet is cut into `n` strips of two long triangles
/// (angles near atan(1/n)): the slivers of a coarse CAD export. Normals: +z on A, -y on B.
Mesh sliver_fold(int n) {
  Mesh m;
  m.V.resize(3 * (n + 1), 3);
  for (int i = 0; i <= n; ++i) {
    const double x = static_cast<double>(i) / n;
    m.V.row(3 * i + 0) << x, 0, 0;  // A's free edge
    m.V.row(3 * i + 1) << x, 1, 0;  // the fold
    m.V.row(3 * i + 2) << x, 1, 1;  // B's free edge
  }
  m.F.resize(4 * n, 3);
  for (int i = 0; i < n; ++i) {
    const int a = 3 * i, b = 3 * (i + 1);
    m.F.row(4 * i + 0) << a, b, b + 1;  // sheet A, counter-clockwise seen from +z
    m.F.row(4 * i + 1) << a, b + 1, a + 1;
    m.F.row(4 * i + 2) << a + 1, b + 1, b + 2;  // sheet B, normal -y
    m.F.row(4 * i + 3) << a + 1, b + 2, a + 2;
  }
  return m;
}

Eigen::Vector3d normal(const Eigen::MatrixXd& V, const Eigen::MatrixXi& F, Eigen::Index f) {
  const Eigen::Vector3d a = V.row(F(f, 0)), b = V.row(F(f, 1)), c = V.row(F(f, 2));
  return (b - a).cross(c - a).normalized();
}

bool near(double x, double y) {
  return std::abs(x - y) < 1e-9;
}

/// On sheet A or sheet B.
bool on_fold(const Eigen::RowVector3d& p) {
  const bool in_x = p(0) > -1e-9 && p(0) < 1 + 1e-9;
  return in_x && ((near(p(2), 0) && p(1) > -1e-9 && p(1) < 1 + 1e-9) ||
                  (near(p(1), 1) && p(2) > -1e-9 && p(2) < 1 + 1e-9));
}

/// On one of the fold's curves: the sides x = 0, 1, A's free edge, the fold, B's free edge.
bool on_curve(const Eigen::RowVector3d& p) {
  return on_fold(p) && (near(p(0), 0) || near(p(0), 1) || (near(p(2), 0) && near(p(1), 0)) ||
                        (near(p(2), 0) && near(p(1), 1)) || (near(p(1), 1) && near(p(2), 1)));
}

Eigen::VectorXd linear_density(const Eigen::MatrixXd& V) {
  return (1.0 + V.col(0).array() + 2.0 * V.col(1).array() + 3.0 * V.col(2).array()).matrix();
}

}  // namespace

TEST_CASE("remesh_isotropic: a folded sliver sheet keeps its surface, curves and corners") {
  const Mesh in = sliver_fold(12);
  const FeatureGraph features = detect_features(in.V, in.F, FeatureOptions{});
  REQUIRE(features.n_curves() == 7);  // six pieces of the boundary and the fold
  REQUIRE(features.corners.size() == 6);
  CHECK(sliver_area_fraction(in.V, in.F, 10.0) == Approx(1.0));

  RemeshOptions options;
  options.target_edge_length = 0.1;
  const RemeshResult out = remesh_isotropic(in.V, in.F, linear_density(in.V), features, options);

  CHECK(out.V.rows() > 100);
  CHECK(sliver_area_fraction(out.V, out.F, 10.0) < 0.01);
  CHECK(specquad::mesh::min_triangle_angle_deg(out.V, out.F) > 20.0);
  for (Eigen::Index v = 0; v < out.V.rows(); ++v) REQUIRE(on_fold(out.V.row(v)));
  for (Eigen::Index e = 0; e < out.curve_edges.rows(); ++e)
    for (int k = 0; k < 2; ++k) REQUIRE(on_curve(out.V.row(out.curve_edges(e, k))));
  // Orientation: every face keeps its sheet's normal (+z on A, -y on B).
  for (Eigen::Index f = 0; f < out.F.rows(); ++f) {
    const Eigen::Vector3d n = normal(out.V, out.F, f);
    REQUIRE((n(2) > 1.0 - 1e-9 || n(1) < -1.0 + 1e-9));
  }
  // The density is interpolated on the faces: exact for a linear field on flat faces.
  CHECK((out.r - linear_density(out.V)).cwiseAbs().maxCoeff() < 1e-9);

  // Corners are the same points, and the curves chain into the same seven curves again.
  REQUIRE(out.corners.size() == 6);
  for (int c : out.corners) {
    REQUIRE(out.old_vertex(c) >= 0);
    CHECK(out.V.row(c) == in.V.row(out.old_vertex(c)));
  }
  const FeatureGraph again = build_feature_graph(out.V, out.F, out.curve_edges, out.edge_kind,
                                                 out.corners, kNoAngleCorners);
  CHECK(again.n_curves() == 7);
  CHECK(again.corners == out.corners);
  CHECK(again.n_feature_edges() > 5);  // the fold, now in edges of about 0.1

  // Edges near the target: isotropic remeshing keeps them within [0.8, 4/3] of it, flips aside.
  const auto topo = specquad::mesh::edge_topology(out.F, static_cast<int>(out.V.rows()));
  double total = 0.0;
  for (Eigen::Index e = 0; e < topo.E.rows(); ++e)
    total += (out.V.row(topo.E(e, 0)) - out.V.row(topo.E(e, 1))).norm();
  const double mean = total / static_cast<double>(topo.E.rows());
  CHECK(mean > 0.8 * options.target_edge_length);
  CHECK(mean < 1.34 * options.target_edge_length);

  // The same input gives the same mesh.
  const RemeshResult twice = remesh_isotropic(in.V, in.F, linear_density(in.V), features, options);
  CHECK(twice.V == out.V);
  CHECK(twice.F == out.F);
}

TEST_CASE("remesh_isotropic: refuses a target that needs too many vertices") {
  const Mesh in = sliver_fold(4);
  const FeatureGraph features = detect_features(in.V, in.F, FeatureOptions{});
  RemeshOptions options;
  options.target_edge_length = 1e-4;
  options.max_vertices = 100000;
  CHECK_THROWS_AS(remesh_isotropic(in.V, in.F, linear_density(in.V), features, options),
                  specquad::InvalidInput);
  options.target_edge_length = 0.0;
  CHECK_THROWS_AS(remesh_isotropic(in.V, in.F, linear_density(in.V), features, options),
                  specquad::InvalidInput);
}

TEST_CASE("sliver_area_fraction: by area, below the angle") {
  Eigen::MatrixXd V(5, 3);
  V << 0, 0, 0, 1, 0, 0, 0, 1, 0,  // a right isosceles triangle (45 degrees), area 1/2
      10, 0, 0, 10, 0.1, 0;        // with a sliver of area 1/2 (angle atan(0.1/10)) beside it
  Eigen::MatrixXi F(2, 3);
  F << 0, 1, 2, 1, 3, 4;
  const double sliver_area = 0.5 * 9.0 * 0.1;
  CHECK(sliver_area_fraction(V, F, 10.0) == Approx(sliver_area / (0.5 + sliver_area)));
  CHECK(sliver_area_fraction(V, F, 1.0) == Approx(sliver_area / (0.5 + sliver_area)));
  CHECK(sliver_area_fraction(V, F, 0.1) == 0.0);
  CHECK(sliver_area_fraction(V, Eigen::MatrixXi(0, 3), 10.0) == 0.0);
}
