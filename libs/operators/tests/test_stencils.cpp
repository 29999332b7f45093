#include <catch2/catch.hpp>

#include <Eigen/SVD>

#include "specquad/operators/build_operators.hpp"
#include "specquad/operators/local_chart.hpp"
#include "specquad/testing/planar_grid.hpp"

using namespace specquad;

namespace {

/// q(x,y) = c0 x^2 + c1 xy + c2 y^2 + c3 x + c4 y + c5 and its derivatives in a vertex's frame.
struct Quadratic {
  double c[6] = {0.7, -1.3, 0.4, 2.1, -0.6, 0.25};
  double operator()(double x, double y) const {
    return c[0] * x * x + c[1] * x * y + c[2] * y * y + c[3] * x + c[4] * y + c[5];
  }
  Eigen::Vector2d gradient(double x, double y) const {
    return {2 * c[0] * x + c[1] * y + c[3], c[1] * x + 2 * c[2] * y + c[4]};
  }
  Eigen::Matrix2d hessian() const {
    Eigen::Matrix2d H;
    H << 2 * c[0], c[1], c[1], 2 * c[2];
    return H;
  }
};

}  // namespace

TEST_CASE("stencils are exact for quadratics on planar meshes at every kind of vertex") {
  const auto g = test::planar_grid(10, 0.22);
  operators::OperatorInput in;
  in.V = g.V;
  in.F = g.F;
  in.r = Eigen::VectorXd::Ones(g.V.rows());
  test::grid_curves(g, in.curves.curve_edges, in.curves.corners);
  const auto ops = operators::build_operators(in, {});
  const Quadratic q;
  Eigen::VectorXd f(g.V.rows());
  for (int v = 0; v < f.size(); ++v) f(v) = q(g.V(v, 0), g.V(v, 1));
  const Eigen::VectorXd fu = ops.stencils.Du * f, fv = ops.stencils.Dv * f;
  const Eigen::VectorXd fuu = ops.stencils.Duu * f, fuv = ops.stencils.Duv * f,
                        fvv = ops.stencils.Dvv * f;
  int checked_corners = 0, checked_boundary = 0;
  for (int v = 0; v < f.size(); ++v) {
    // The chart frame in the plane: e_u, e_v as 2D vectors.
    Eigen::Matrix2d R;
    R.col(0) = ops.frames.row(v).segment<2>(0).transpose();
    R.col(1) = ops.frames.row(v).segment<2>(3).transpose();
    const Eigen::Vector2d grad = R.transpose() * q.gradient(g.V(v, 0), g.V(v, 1));
    const Eigen::Matrix2d H = R.transpose() * q.hessian() * R;
    INFO("vertex " << v << " rings " << ops.stencil_rings(v) << " scale " << ops.angle_scale(v));
    CHECK(std::abs(fu(v) - grad(0)) < 1e-10);
    CHECK(std::abs(fv(v) - grad(1)) < 1e-10);
    CHECK(std::abs(fuu(v) - H(0, 0)) < 1e-9);
    CHECK(std::abs(fuv(v) - H(0, 1)) < 1e-9);
    CHECK(std::abs(fvv(v) - H(1, 1)) < 1e-9);
    const double x = g.V(v, 0), y = g.V(v, 1);
    if (std::abs(std::abs(x) - 1) < 1e-15 && std::abs(std::abs(y) - 1) < 1e-15)
      ++checked_corners;
    else if (std::abs(std::abs(x) - 1) < 1e-15 || std::abs(std::abs(y) - 1) < 1e-15)
      ++checked_boundary;
  }
  CHECK(checked_corners == 4);
  CHECK(checked_boundary == 4 * 9);
}

TEST_CASE("curve constraints: two rows per curve vertex, gradient and both normals at corners") {
  const auto g = test::planar_grid(8, 0.2);
  operators::OperatorInput in;
  in.V = g.V;
  in.F = g.F;
  in.r = Eigen::VectorXd::Ones(g.V.rows());
  test::grid_curves(g, in.curves.curve_edges, in.curves.corners);
  const auto ops = operators::build_operators(in, {});
  const auto& c = ops.constraints;
  // 28 non-corner boundary vertices x 2 rows + 4 corners x (2 slope + 2 curvature) rows.
  CHECK(c.n_candidate_rows == 28 * 2 + 4 * 4);
  // On so coarse a grid (81 unknowns for 72 rows) the 2-ring stencils make a few rows genuinely
  // dependent; what is kept must have full row rank, well above the tolerance.
  CHECK(c.n_dropped <= 2);
  CHECK(c.B.rows() == c.n_candidate_rows - c.n_dropped);
  Eigen::MatrixXd dense = Eigen::MatrixXd(Eigen::SparseMatrix<double>(c.B));
  for (int k = 0; k < dense.rows(); ++k) dense.row(k).normalize();
  const Eigen::VectorXd sv = Eigen::JacobiSVD<Eigen::MatrixXd>(dense).singularValues();
  CHECK(sv(sv.size() - 1) > 1e-5);
  // On the edges x = +-1 the normal is +-x: f = x^2/2 has d2f/dn2 = 1 there, and f = y has
  // df/dn = 0, so those rows hold exactly (the stencils are exact for quadratics).
  const Eigen::VectorXd curv = c.B * Eigen::VectorXd(0.5 * g.V.col(0).array().square()) - c.C;
  const Eigen::VectorXd slope = c.B * Eigen::VectorXd(g.V.col(1)) - c.C;
  int checked = 0;
  for (int k = 0; k < c.B.rows(); ++k) {
    const int v = c.vertex[k];
    const bool on_x_edge = std::abs(std::abs(g.V(v, 0)) - 1) < 1e-15;
    const bool on_y_edge = std::abs(std::abs(g.V(v, 1)) - 1) < 1e-15;
    if (!on_x_edge || on_y_edge) continue;
    ++checked;
    if (c.kind[k] == operators::ConstraintKind::NormalCurvature) CHECK(std::abs(curv(k)) < 1e-9);
    if (c.kind[k] == operators::ConstraintKind::NormalSlope) CHECK(std::abs(slope(k)) < 1e-9);
  }
  CHECK(checked >= 2 * 2 * 7 - c.n_dropped);
}

TEST_CASE("duplicate constraint rows are detected and dropped") {
  operators::SparseMatrix B(4, 5);
  std::vector<Eigen::Triplet<double, std::int64_t>> t = {
      {0, 0, 1.0}, {0, 1, 2.0}, {1, 2, 1.0}, {2, 0, 2.0}, {2, 1, 4.0}, {3, 3, 1.0}, {3, 4, 1e-3}};
  B.setFromTriplets(t.begin(), t.end());
  const auto keep = operators::independent_rows(B, 1e-9);
  CHECK(keep.size() == 3);
  // Rows 0 and 2 are parallel: exactly one of them survives, 1 and 3 always do.
  CHECK(std::count(keep.begin(), keep.end(), 1) == 1);
  CHECK(std::count(keep.begin(), keep.end(), 3) == 1);
}

TEST_CASE("valence-4 vertices get compact stencils that stay exact for quadratics") {
  // A 6 x 6 grid of squares on [-1,1]^2, each split into four triangles by its centre: the centres
  // have valence 4 (a one-ring too small for a quadratic), the grid vertices valence 8.
  const int n = 6;
  const double h = 2.0 / n;
  operators::OperatorInput in;
  in.V.resize((n + 1) * (n + 1) + n * n, 3);
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) in.V.row(j * (n + 1) + i) << -1 + i * h, -1 + j * h, 0;
  in.F.resize(4 * n * n, 3);
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const int c = (n + 1) * (n + 1) + j * n + i;
      in.V.row(c) << -1 + (i + 0.5) * h, -1 + (j + 0.5) * h, 0;
      const int a = j * (n + 1) + i, b = a + 1, d = a + n + 1, e = d + 1;
      const int q = 4 * (j * n + i);
      in.F.row(q) << a, b, c;
      in.F.row(q + 1) << b, e, c;
      in.F.row(q + 2) << e, d, c;
      in.F.row(q + 3) << d, a, c;
    }
  in.r = Eigen::VectorXd::Ones(in.V.rows());
  std::vector<std::pair<int, int>> edges;
  for (int i = 0; i < n; ++i) {
    edges.push_back({i, i + 1});                                // y = -1
    edges.push_back({n * (n + 1) + i, n * (n + 1) + i + 1});    // y = 1
    edges.push_back({i * (n + 1), (i + 1) * (n + 1)});          // x = -1
    edges.push_back({i * (n + 1) + n, (i + 1) * (n + 1) + n});  // x = 1
  }
  in.curves.curve_edges.resize(static_cast<int>(edges.size()), 2);
  for (std::size_t k = 0; k < edges.size(); ++k)
    in.curves.curve_edges.row(static_cast<int>(k)) << edges[k].first, edges[k].second;
  in.curves.corners = {0, n, n * (n + 1), n * (n + 1) + n};
  const auto ops = operators::build_operators(in, {});
  const Quadratic q;
  Eigen::VectorXd f(in.V.rows());
  for (int v = 0; v < f.size(); ++v) f(v) = q(in.V(v, 0), in.V(v, 1));
  const Eigen::VectorXd fuu = ops.stencils.Duu * f, fuv = ops.stencils.Duv * f,
                        fvv = ops.stencils.Dvv * f, fu = ops.stencils.Du * f;
  int checked = 0;
  for (int j = 1; j < n - 1; ++j)
    for (int i = 1; i < n - 1; ++i) {
      const int c = (n + 1) * (n + 1) + j * n + i;
      Eigen::Matrix2d R;
      R.col(0) = ops.frames.row(c).segment<2>(0).transpose();
      R.col(1) = ops.frames.row(c).segment<2>(3).transpose();
      const Eigen::Matrix2d H = R.transpose() * q.hessian() * R;
      const Eigen::Vector2d grad = R.transpose() * q.gradient(in.V(c, 0), in.V(c, 1));
      INFO("centre vertex " << c);
      CHECK(std::abs(fu(c) - grad(0)) < 1e-10);
      CHECK(std::abs(fuu(c) - H(0, 0)) < 1e-9);
      CHECK(std::abs(fuv(c) - H(0, 1)) < 1e-9);
      CHECK(std::abs(fvv(c) - H(1, 1)) < 1e-9);
      // The whole second ring has 25 points (8 centres, 12 grid vertices round the 4 corners and
      // the vertex itself); the compact stencil keeps the 8 nearest.
      const auto row_nnz =
          ops.stencils.Duu.outerIndexPtr()[c + 1] - ops.stencils.Duu.outerIndexPtr()[c];
      CHECK(row_nnz == 8);
      ++checked;
    }
  CHECK(checked == (n - 2) * (n - 2));
  CHECK(ops.stencils.n_enlarged >= n * n);
}

TEST_CASE("a wave-number-scaled radius limits the curve vertices' neighbourhoods") {
  // h = 0.1: two rings reach about 0.2 from a boundary vertex, four about 0.4.
  const auto g = test::planar_grid(20, 0.22);
  operators::OperatorInput in;
  in.V = g.V;
  in.F = g.F;
  in.r = Eigen::VectorXd::Ones(g.V.rows());
  test::grid_curves(g, in.curves.curve_edges, in.curves.corners);
  operators::OperatorOptions o;
  const auto by_points = operators::build_operators(in, o);
  CHECK(by_points.stencils.curve_fit_points_min >= o.stencil.curve_fit_points);

  o.stencil.curve_fit_radius = 1.0;
  in.lambda = -1e-4;  // k R far below c: grown to the same point count as without a radius
  const auto long_wave = operators::build_operators(in, o);
  CHECK(long_wave.stencils.curve_fit_points_mean == by_points.stencils.curve_fit_points_mean);

  in.lambda = -400.0;  // k = 20: k R > 1 beyond two rings, so only the floor of points is taken
  const auto short_wave = operators::build_operators(in, o);
  const auto& s = short_wave.stencils;
  CHECK(s.curve_fit_points_min >= static_cast<int>(o.stencil.curve_fit_min_points));
  CHECK(s.curve_fit_points_max < o.stencil.curve_fit_points);
  CHECK(s.curve_fit_points_mean < by_points.stencils.curve_fit_points_mean);
  // Still exact for quadratics: f = x^2/2 has f_uu + f_vv = 1 at every vertex.
  const Eigen::VectorXd f = 0.5 * g.V.col(0).array().square();
  const Eigen::VectorXd laplacian = s.Duu * f + s.Dvv * f;
  CHECK((laplacian.array() - 1.0).abs().maxCoeff() < 1e-9);
}

TEST_CASE("a chart grown by one ring is the chart built with one more ring") {
  const auto g = test::planar_grid(10, 0.22);
  const auto fans = operators::vertex_fans(g.V, g.F);
  const operators::RowPositions V = g.V;
  const operators::RowFaces F = g.F;
  const operators::ChartMesh mesh{&V, &F, &fans};
  for (int v : {0, 5, 27, 55, 60}) {  // a corner, boundary vertices and interior ones
    for (int rings = 1; rings <= 3; ++rings) {
      const auto scaling = operators::AngleScaling::None;
      const operators::LocalChart grown =
          operators::grown_chart(mesh, operators::local_chart(mesh, v, rings, scaling));
      const operators::LocalChart built = operators::local_chart(mesh, v, rings + 1, scaling);
      CHECK(grown.rings == built.rings);
      CHECK(grown.vertices == built.vertices);
      REQUIRE(grown.uv.size() == built.uv.size());
      for (std::size_t i = 0; i < grown.uv.size(); ++i) CHECK(grown.uv[i] == built.uv[i]);
    }
  }
}
