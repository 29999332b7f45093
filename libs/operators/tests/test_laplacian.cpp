#include <catch2/catch.hpp>

#include "specquad/operators/cotangent_laplacian.hpp"
#include "specquad/testing/planar_grid.hpp"

using namespace specquad;

TEST_CASE("cotangent Laplacian kills constants and linear functions on a planar mesh") {
  const auto g = test::planar_grid(12, 0.25);
  const auto cot = operators::cotangent_laplacian(g.V, g.F);
  const Eigen::VectorXd r = Eigen::VectorXd::Constant(g.V.rows(), 2.0);
  const auto L = operators::density_laplacian(cot, r);
  const Eigen::VectorXd one = Eigen::VectorXd::Ones(g.V.rows());
  CHECK((L * one).cwiseAbs().maxCoeff() < 1e-12);
  // A linear function is harmonic: L x = 0 at every interior vertex.
  const Eigen::VectorXd lin =
      0.3 * g.V.col(0) - 1.7 * g.V.col(1) + Eigen::VectorXd::Constant(g.V.rows(), 0.5);
  const Eigen::VectorXd Llin = L * lin;
  for (int j = 1; j < g.n; ++j)
    for (int i = 1; i < g.n; ++i) CHECK(std::abs(Llin(g.index(i, j))) < 1e-10);
  // W is symmetric and the areas sum to the square's area, 4.
  CHECK(
      (Eigen::SparseMatrix<double>(cot.W) - Eigen::SparseMatrix<double>(cot.W.transpose())).norm() <
      1e-12);
  CHECK(cot.vertex_area.sum() == Approx(4.0).epsilon(1e-12));
  CHECK(cot.n_clamped == 0);
}

TEST_CASE("L_r is W scaled by the density-weighted mass (eq. 8)") {
  const auto g = test::planar_grid(6, 0.2);
  const auto cot = operators::cotangent_laplacian(g.V, g.F);
  Eigen::VectorXd r(g.V.rows());
  for (int i = 0; i < r.size(); ++i) r(i) = 1.0 + 0.1 * i;
  const auto L = operators::density_laplacian(cot, r);
  const auto m = operators::density_mass(cot, r);
  const Eigen::VectorXd f = g.V.col(0).array().square() + g.V.col(1).array();
  const Eigen::VectorXd lhs = m.asDiagonal() * (L * f);
  CHECK((lhs - cot.W * f).cwiseAbs().maxCoeff() < 1e-12);
}

TEST_CASE("a needle triangle clamps its cotangent instead of producing Inf") {
  Eigen::MatrixXd V(4, 3);
  V << 0, 0, 0, 1, 0, 0, 0.5, 1e-9, 0, 0.5, -1, 0;
  Eigen::MatrixXi F(2, 3);
  F << 0, 1, 2, 1, 0, 3;
  const auto cot = operators::cotangent_laplacian(V, F);
  CHECK(cot.n_clamped >= 1);
  CHECK(Eigen::MatrixXd(cot.W).allFinite());
}
