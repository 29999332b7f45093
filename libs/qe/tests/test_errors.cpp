// Error paths: inconsistent input is InvalidInput, unsolvable problems are SolverError; never a
// crash or a hang.

#include <catch2/catch.hpp>

#include <chrono>
#include <limits>

#include "model_problems.hpp"
#include "specquad/core/errors.hpp"
#include "specquad/qe/quasi_eigenfunction.hpp"

using namespace specquad;
using namespace specquad::qe;
using namespace specquad::qe::test;

namespace {

QeOptions with_solver(Solver s) {
  QeOptions o;
  o.solver = s;
  return o;
}

}  // namespace

TEST_CASE("inconsistent sizes and values are InvalidInput", "[qe][errors]") {
  const QeProblem good = fd_1d_problem(20, -40.0);
  const QeOptions o;
  {
    QeProblem p = good;
    p.L.resize(21, 20);
    CHECK_THROWS_WITH(solve_quasi_eigenfunction(p, o), Catch::Contains("L is 21 x 20"));
  }
  {
    QeProblem p = good;
    p.B = SparseMatrix(4, 19);
    CHECK_THROWS_AS(solve_quasi_eigenfunction(p, o), InvalidInput);
  }
  {
    QeProblem p = good;
    p.C.resize(3);
    CHECK_THROWS_WITH(solve_quasi_eigenfunction(p, o), Catch::Contains("C has 3 entries"));
  }
  {
    QeProblem p = good;
    p.lambda = 1.0;
    CHECK_THROWS_WITH(solve_quasi_eigenfunction(p, o), Catch::Contains("lambda must be negative"));
  }
  {
    QeProblem p = good;
    p.L.coeffRef(3, 3) = std::numeric_limits<double>::quiet_NaN();
    CHECK_THROWS_WITH(solve_quasi_eigenfunction(p, o), Catch::Contains("L(3, 3)"));
  }
  {
    QeProblem p = good;
    p.C[2] = std::numeric_limits<double>::infinity();
    CHECK_THROWS_WITH(solve_quasi_eigenfunction(p, o), Catch::Contains("C[2]"));
  }
  {
    QeProblem p = good;
    p.B.coeffRef(1, 0) = 0.0;
    p.B.prune([](Eigen::Index r, Eigen::Index, double) { return r != 1; });
    CHECK_THROWS_WITH(solve_quasi_eigenfunction(p, o), Catch::Contains("row 1 of B is empty"));
  }
  {
    QeOptions bad = o;
    bad.tolerance = 0.0;
    CHECK_THROWS_AS(solve_quasi_eigenfunction(good, bad), InvalidInput);
    bad = o;
    bad.max_iterations = 0;
    CHECK_THROWS_AS(solve_quasi_eigenfunction(good, bad), InvalidInput);
  }
  {
    QeProblem p = good;
    p.B.resize(0, 21);
    p.C.resize(0);
    QeOptions constrained = o;
    constrained.mode = Mode::Constrained;
    CHECK_THROWS_WITH(solve_quasi_eigenfunction(p, constrained), Catch::Contains("B has 0 rows"));
    // auto -> eigen, which needs W and mass.
    CHECK_THROWS_WITH(solve_quasi_eigenfunction(p, o), Catch::Contains("W is 0 x 0"));
    p.W = p.L;
    p.mass = Eigen::VectorXd::Ones(21);
    p.mass[5] = 0.0;
    CHECK_THROWS_WITH(solve_quasi_eigenfunction(p, o), Catch::Contains("mass[5]"));
  }
  CHECK_THROWS_WITH(parse_solver("cholmod"), Catch::Contains("al-cholmod"));
  CHECK_THROWS_AS(parse_mode("closed"), InvalidInput);
  CHECK(parse_solver(solver_name(Solver::KktUmfpack)) == Solver::KktUmfpack);
  CHECK(parse_mode(mode_name(Mode::Eigen)) == Mode::Eigen);
}

TEST_CASE("inconsistent constraints are a SolverError for both solvers", "[qe][errors]") {
  // Row 4 repeats row 1 (f''(-1)) with a different right side: B f = C has no solution.
  QeProblem p = fd_1d_problem(30, -40.0);
  SparseMatrix B(5, p.B.cols());
  B.topRows(4) = p.B;
  B.bottomRows(1) = p.B.middleRows(1, 1);
  p.B = B;
  p.C.conservativeResize(5);
  p.C[4] = 2.0;
  const Solver solver = GENERATE(Solver::KktUmfpack, Solver::AugmentedCholmod);
  const auto start = std::chrono::steady_clock::now();
  CHECK_THROWS_AS(solve_quasi_eigenfunction(p, with_solver(solver)), SolverError);
  CHECK(std::chrono::steady_clock::now() - start < std::chrono::seconds(10));
  if (solver == Solver::KktUmfpack)
    CHECK_THROWS_WITH(solve_quasi_eigenfunction(p, with_solver(solver)), Catch::Contains("rcond"));
  else
    CHECK_THROWS_WITH(solve_quasi_eigenfunction(p, with_solver(solver)),
                      Catch::Contains("max|Bf - C|") && Catch::Contains("kkt-umfpack"));
}

TEST_CASE("a QE that the constraints do not determine is a SolverError", "[qe][errors]") {
  // L = diag(lambda, -1, -2, ...): e_0 is an eigenvector for lambda, and B never touches it,
  // so H is singular on the null space of B.
  const int n = 12;
  const double lambda = -3.5;
  Triplets l, b;
  l.emplace_back(0, 0, lambda);
  for (int i = 1; i < n; ++i) l.emplace_back(i, i, -1.0 * i);
  for (int r = 0; r < 3; ++r) b.emplace_back(r, r + 2, 1.0);
  QeProblem p;
  p.L = from_triplets(n, n, l);
  p.B = from_triplets(3, n, b);
  p.C = Eigen::Vector3d(1, 2, 3);
  p.lambda = lambda;
  const Solver solver = GENERATE(Solver::KktUmfpack, Solver::AugmentedCholmod);
  CHECK_THROWS_AS(solve_quasi_eigenfunction(p, with_solver(solver)), SolverError);
  if (solver == Solver::AugmentedCholmod)
    CHECK_THROWS_WITH(solve_quasi_eigenfunction(p, with_solver(solver)),
                      Catch::Contains("not positive definite") && Catch::Contains("--lambda"));
}
