#include <catch2/catch.hpp>
#include <cmath>
#include <numbers>

#include "grid_fixtures.hpp"
#include "specquad/report/valence.hpp"

using namespace specquad::report;
using specquad::quadmesh::CurveKind;

namespace {

/// A polygon with 2k vertices around a centre, split into k quads: the centre has valence k.
void star_quads(int k, Eigen::MatrixXd& V, Polygons& faces, Eigen::VectorXi& corners) {
  V.resize(2 * k + 1, 3);
  V.row(0) << 0, 0, 0;
  for (int i = 0; i < 2 * k; ++i) {
    const double a = std::numbers::pi * i / k;
    V.row(1 + i) << std::cos(a), std::sin(a), 0;
  }
  faces.clear();
  for (int q = 0; q < k; ++q) faces.push_back({0, 1 + 2 * q, 2 + 2 * q, 1 + (2 * q + 2) % (2 * k)});
  corners.resize(k);
  for (int q = 0; q < k; ++q) corners[q] = 2 + 2 * q;  // the valence-2 boundary vertices
}

}  // namespace

TEST_CASE("a regular grid has no singularities and its corners are excluded") {
  const auto m = test::grid_quad_mesh(4, 1.0);
  const auto v = valence_figures(static_cast<int>(m.V.rows()), mesh_edges(all_faces(m.Q, {})),
                                 m.corners, m.vertex_curve, m.curve_kind);
  CHECK(v.n_singularities == 0);
  CHECK(v.n_interior_vertices == 9);
  CHECK(v.n_boundary_vertices == 16);
  CHECK(v.n_corner_vertices == 4);
  CHECK(v.histogram_interior == std::vector<int>{0, 0, 0, 0, 9});
  CHECK(v.histogram_boundary == std::vector<int>{0, 0, 4, 12});
  // Without corners the four valence-2 corners are boundary singularities.
  const auto w = valence_figures(static_cast<int>(m.V.rows()), mesh_edges(all_faces(m.Q, {})),
                                 Eigen::VectorXi(0), m.vertex_curve, m.curve_kind);
  CHECK(w.n_boundary_singularities == 4);
}

TEST_CASE("valence-3 and valence-5 interior vertices are singularities") {
  for (int k : {3, 5}) {
    Eigen::MatrixXd V;
    Polygons faces;
    Eigen::VectorXi corners;
    star_quads(k, V, faces, corners);
    const auto v = valence_figures(static_cast<int>(V.rows()), mesh_edges(faces), corners,
                                   Eigen::VectorXi(0), {});
    CHECK(v.n_interior_singularities == 1);
    CHECK(v.n_boundary_singularities == 0);
    CHECK(v.n_singularities == 1);
    CHECK(v.histogram_interior[k] == 1);
  }
}

TEST_CASE("an interior vertex on a feature curve is regular at valence 4 and counted apart") {
  Eigen::MatrixXd V;
  Polygons faces;
  Eigen::VectorXi corners;
  star_quads(5, V, faces, corners);
  Eigen::VectorXi vertex_curve = Eigen::VectorXi::Constant(V.rows(), -1);
  vertex_curve[0] = 0;
  const auto v = valence_figures(static_cast<int>(V.rows()), mesh_edges(faces), corners,
                                 vertex_curve, {CurveKind::Feature});
  CHECK(v.n_interior_singularities == 1);
  CHECK(v.n_feature_singularities == 1);
}
