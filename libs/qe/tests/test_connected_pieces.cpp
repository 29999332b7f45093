// A surface of several connected pieces: each piece is solved alone, in its own mode.

#include <catch2/catch.hpp>

#include "model_problems.hpp"
#include "specquad/core/errors.hpp"
#include "specquad/qe/quasi_eigenfunction.hpp"

using namespace specquad;
using namespace specquad::qe;
using namespace specquad::qe::test;

namespace {

/// The block-diagonal matrix [a 0; 0 b].
SparseMatrix block_diagonal(const SparseMatrix& a, const SparseMatrix& b) {
  Triplets t;
  for (Eigen::Index r = 0; r < a.outerSize(); ++r)
    for (SparseMatrix::InnerIterator it(a, r); it; ++it)
      t.emplace_back(it.row(), it.col(), it.value());
  for (Eigen::Index r = 0; r < b.outerSize(); ++r)
    for (SparseMatrix::InnerIterator it(b, r); it; ++it)
      t.emplace_back(a.rows() + it.row(), a.cols() + it.col(), it.value());
  return from_triplets(a.rows() + b.rows(), a.cols() + b.cols(), t);
}

/// The eigen-mode problem of a triangle mesh (no constraints).
QeProblem eigen_problem(const TriangleMesh& mesh, double lambda) {
  QeProblem p;
  auto [W, area] = cot_laplacian(mesh);
  p.W = W;
  p.mass = area;
  p.L = area.cwiseInverse().asDiagonal() * W;
  p.B.resize(0, W.cols());
  p.lambda = lambda;
  return p;
}

/// An ellipsoid (axes 1.4, 1, 0.7, 642 vertices): well separated eigenvalues.
TriangleMesh ellipsoid() {
  TriangleMesh mesh = icosphere(3, 0.1);
  mesh.V = mesh.V * Eigen::Vector3d(1.4, 1.0, 0.7).asDiagonal();
  return mesh;
}

double largest_abs(const Eigen::VectorXd& f, Eigen::Index start, Eigen::Index n) {
  return f.segment(start, n).cwiseAbs().maxCoeff();
}

}  // namespace

TEST_CASE("two disjoint ellipsoids: each piece gets the ellipsoid's own eigenfunction",
          "[qe][pieces]") {
  // The two pieces have the same spectrum, so every eigenvalue of the whole is repeated and the
  // whole surface's eigen mode could return an eigenfunction living on one piece only.
  const QeProblem one = eigen_problem(ellipsoid(), -9.0);
  const QeResult alone = solve_quasi_eigenfunction(one, QeOptions{});
  QeProblem two;
  two.W = block_diagonal(one.W, one.W);
  two.L = block_diagonal(one.L, one.L);
  two.mass.resize(2 * one.mass.size());
  two.mass << one.mass, one.mass;
  two.B.resize(0, two.L.cols());
  two.lambda = one.lambda;
  const QeResult r = solve_quasi_eigenfunction(two, QeOptions{});
  const Eigen::Index n = one.L.rows();
  CHECK(r.n_components == 2);
  CHECK(r.n_eigen_components == 2);
  CHECK(r.mode == Mode::Eigen);
  CHECK(r.eigenvalue == alone.eigenvalue);
  // Each half is the lone ellipsoid's f (the first half exactly, the second scaled to the same
  // largest |f|, which it has already).
  CHECK((r.f.head(n) - alone.f).cwiseAbs().maxCoeff() == 0.0);
  CHECK((r.f.tail(n) - alone.f).cwiseAbs().maxCoeff() <= 1e-12 * alone.f.cwiseAbs().maxCoeff());
  CHECK(r.constraint_residual_max == 0.0);
}

TEST_CASE("a piece without constraints beside a constrained one takes the eigen mode",
          "[qe][pieces]") {
  // Piece 0: the 1D model (constrained); piece 1: the ellipsoid (no constraints). Solved as one
  // constrained problem the ellipsoid's part would be f = 0.
  const QeProblem fd = fd_1d_problem(40, -9.0);
  const QeProblem ell = eigen_problem(ellipsoid(), -9.0);
  const QeResult fd_alone = solve_quasi_eigenfunction(fd, QeOptions{});
  const QeResult ell_alone = solve_quasi_eigenfunction(ell, QeOptions{});
  const Eigen::Index n0 = fd.L.rows(), n1 = ell.L.rows();
  QeProblem both;
  both.L = block_diagonal(fd.L, ell.L);
  SparseMatrix fd_W = fd.L;  // the constrained piece's W is never used; any square block will do
  both.W = block_diagonal(fd_W, ell.W);
  both.mass = Eigen::VectorXd::Ones(n0 + n1);
  both.mass.tail(n1) = ell.mass;
  Triplets b;
  for (Eigen::Index r = 0; r < fd.B.outerSize(); ++r)
    for (SparseMatrix::InnerIterator it(fd.B, r); it; ++it)
      b.emplace_back(it.row(), it.col(), it.value());
  both.B = from_triplets(fd.B.rows(), n0 + n1, b);
  both.C = fd.C;
  both.lambda = -9.0;
  const QeResult r = solve_quasi_eigenfunction(both, QeOptions{});
  CHECK(r.n_components == 2);
  CHECK(r.n_eigen_components == 1);
  CHECK(r.mode == Mode::Constrained);
  CHECK(r.eigenvalue == ell_alone.eigenvalue);
  CHECK((r.f.head(n0) - fd_alone.f).cwiseAbs().maxCoeff() == 0.0);
  CHECK(r.constraint_residual_max == fd_alone.constraint_residual_max);
  // The ellipsoid's part: its eigenfunction, scaled to the constrained piece's largest |f|.
  const double scale = largest_abs(fd_alone.f, 0, n0) / largest_abs(ell_alone.f, 0, n1);
  CHECK((r.f.tail(n1) - scale * ell_alone.f).cwiseAbs().maxCoeff() <=
        1e-12 * largest_abs(r.f, n0, n1));
  CHECK(largest_abs(r.f, n0, n1) == Approx(largest_abs(r.f, 0, n0)).epsilon(1e-12));

  SECTION("--mode constrained refuses the piece that has no constraints") {
    QeOptions o;
    o.mode = Mode::Constrained;
    CHECK_THROWS_AS(solve_quasi_eigenfunction(both, o), InvalidInput);
    CHECK_THROWS_WITH(solve_quasi_eigenfunction(both, o),
                      Catch::Contains("piece 2 of 2") && Catch::Contains("--mode auto"));
  }
}
