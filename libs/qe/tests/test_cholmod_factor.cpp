// CholmodFactor against dense Eigen solves.

#include <catch2/catch.hpp>

#include <Eigen/Dense>

#include "model_problems.hpp"
#include "specquad/core/errors.hpp"
#include "specquad/qe/cholmod_factor.hpp"

using namespace specquad::qe;
using namespace specquad::qe::test;

namespace {

/// -W + shift M for the random grid problem: positive definite for shift > 0.
CscMatrix shifted_stiffness(const QeProblem& p, double shift) {
  SparseMatrix M(p.W.rows(), p.W.cols());
  M = SparseMatrix(p.mass.asDiagonal());
  return CscMatrix(SparseMatrix(-p.W + shift * M));
}

Eigen::VectorXd ramp(Eigen::Index n) {
  return Eigen::VectorXd::LinSpaced(n, -1.0, 2.0).array().sin();
}

}  // namespace

TEST_CASE("CholmodFactor: LL^T solves, refactorises with the same analysis", "[qe][cholmod]") {
  const QeProblem p = random_problem(12, 1, -1.0, 3);
  const auto ordering = GENERATE(CholmodFactor::Ordering::Amd, CholmodFactor::Ordering::Metis,
                                 CholmodFactor::Ordering::Auto);
  CholmodFactor chol(CholmodFactor::Method::SupernodalLLT, ordering);
  const Eigen::VectorXd b = ramp(p.W.rows());
  for (double shift : {1.0, 50.0}) {
    const CscMatrix A = shifted_stiffness(p, shift);
    chol.factorize(A, "A");  // analyses on the first call only
    const Eigen::VectorXd expected = Eigen::MatrixXd(A).llt().solve(b);
    CHECK((chol.solve(b) - expected).norm() <= 1e-10 * expected.norm());
  }
  CHECK(chol.factorized());
  CHECK(chol.rows() == p.W.rows());
  CHECK(chol.factor_nnz() >= p.W.rows());
  CHECK(chol.rcond() > 0.0);
  CHECK(chol.rcond() <= 1.0);
  // Several right-hand sides at once.
  Eigen::MatrixXd B(p.W.rows(), 3);
  B << b, 2 * b, Eigen::VectorXd::Ones(p.W.rows());
  const Eigen::MatrixXd X = chol.solve_columns(B);
  for (int k = 0; k < 3; ++k) CHECK((X.col(k) - chol.solve(B.col(k))).norm() <= 1e-14 * X.norm());
}

TEST_CASE("CholmodFactor: G^T G from G equals the formed product", "[qe][cholmod]") {
  const QeProblem p = random_problem(10, 30, -5.0, 8);
  SparseMatrix G(p.L.rows() + p.B.rows(), p.L.cols());
  G.topRows(p.L.rows()) = p.L;
  G.bottomRows(p.B.rows()) = p.B;
  G.makeCompressed();
  CholmodFactor normal, formed;
  normal.factorize_normal(G, "G^T G");
  formed.factorize(CscMatrix(SparseMatrix(SparseMatrix(G.transpose()) * G)), "G^T G");
  const Eigen::VectorXd b = ramp(G.cols());
  const Eigen::VectorXd x = formed.solve(b);
  CHECK((normal.solve(b) - x).norm() <= 1e-8 * x.norm());
}

TEST_CASE("CholmodFactor: errors name the failing pivot", "[qe][cholmod][errors]") {
  const QeProblem p = random_problem(8, 1, -1.0, 4);
  CholmodFactor chol;
  // -W + 0 M is only semi-definite (constants), -W - M indefinite.
  const CscMatrix indefinite = shifted_stiffness(p, -1.0 / p.mass.mean());
  REQUIRE_THROWS_AS(chol.factorize(indefinite, "the test matrix"), specquad::SolverError);
  REQUIRE_THROWS_WITH(chol.factorize(indefinite, "the test matrix"),
                      Catch::Contains("the test matrix") &&
                          Catch::Contains("not positive definite") && Catch::Contains("column"));
  CHECK_FALSE(chol.factorized());
  CHECK_THROWS_AS(chol.solve(ramp(p.W.rows())), specquad::SolverError);
  CHECK_THROWS_AS(chol.analyze(CscMatrix(3, 4)), specquad::InvalidInput);
}

TEST_CASE("CholmodFactor: simplicial LDL^T solves indefinite systems", "[qe][cholmod]") {
  const QeProblem p = random_problem(10, 1, -1.0, 6);
  // -W - sigma M with sigma between eigenvalues: indefinite but non-singular.
  const CscMatrix A = shifted_stiffness(p, -2.5 / p.mass.mean());
  CholmodFactor ldlt(CholmodFactor::Method::SimplicialLDLT);
  ldlt.factorize(A, "A");
  const Eigen::VectorXd b = ramp(A.rows());
  const Eigen::VectorXd expected = Eigen::MatrixXd(A).partialPivLu().solve(b);
  CHECK((ldlt.solve(b) - expected).norm() <= 1e-8 * expected.norm());
  CHECK(ldlt.factor_nnz() >= A.rows());
}

TEST_CASE("loaded_blas_libraries names a BLAS or says unknown", "[qe][cholmod]") {
  const std::string blas = loaded_blas_libraries();
  CHECK_FALSE(blas.empty());
  CHECK((blas == "unknown" || blas.find("blas") != std::string::npos ||
         blas.find("mkl") != std::string::npos || blas.find("blis") != std::string::npos));
}
