// The two constrained solvers against each other and against the optimality conditions, on
// random well-posed problems (fixed seeds).

#include <catch2/catch.hpp>

#include <Eigen/Dense>

#include "model_problems.hpp"
#include "specquad/qe/quasi_eigenfunction.hpp"

using namespace specquad::qe;
using namespace specquad::qe::test;

namespace {

QeResult solve(const QeProblem& p, Solver solver) {
  QeOptions o;
  o.solver = solver;
  return solve_quasi_eigenfunction(p, o);
}

}  // namespace

TEST_CASE("kkt-umfpack and al-cholmod agree on random problems", "[qe][agreement]") {
  const unsigned seed = GENERATE(1u, 2u, 3u, 4u);
  const int N = 10 + 5 * static_cast<int>(seed);  // 15..30 grid, 225..900 unknowns
  const int m = 4 * N;
  const QeProblem p = random_problem(N, m, -37.0 * seed, seed);
  const QeResult kkt = solve(p, Solver::KktUmfpack);
  const QeResult al = solve(p, Solver::AugmentedCholmod);
  const double c_max = p.C.cwiseAbs().maxCoeff();
  INFO("seed " << seed << " n " << p.L.rows() << " m " << m << " AL iterations " << al.iterations
               << " deflated " << al.n_deflated);
  CHECK((kkt.f - al.f).norm() / kkt.f.norm() < 1e-8);
  CHECK(kkt.constraint_residual_max <= 1e-9 * c_max);
  CHECK(al.constraint_residual_max <= 1e-9 * c_max);
  CHECK(al.constraint_residual_max == Approx((p.B * al.f - p.C).cwiseAbs().maxCoeff()));
  CHECK(al.energy == Approx((p.L * al.f - p.lambda * al.f).squaredNorm()).epsilon(1e-12));
  CHECK(kkt.energy == Approx(al.energy).epsilon(1e-8));
  CHECK(al.factor_nnz > p.L.nonZeros());
  CHECK(kkt.factor_nnz > p.L.nonZeros());
  CHECK(al.factor_seconds > 0.0);
  CHECK(al.solve_seconds > 0.0);
  CHECK(al.mode == Mode::Constrained);
  CHECK(al.solver == Solver::AugmentedCholmod);
}

TEST_CASE("the constrained solution satisfies the KKT conditions", "[qe][agreement]") {
  // Independent of both solvers: H f + B^T nu = 0 must have a solution nu (dense least squares).
  const QeProblem p = random_problem(12, 20, -55.0, 11);
  const QeResult al = solve(p, Solver::AugmentedCholmod);
  const Eigen::MatrixXd H = Eigen::MatrixXd(qe_hessian(p.L, p.lambda));
  const Eigen::MatrixXd Bt = Eigen::MatrixXd(p.B).transpose();
  const Eigen::VectorXd Hf = H * al.f;
  const Eigen::VectorXd nu = Bt.colPivHouseholderQr().solve(-Hf);
  CHECK((Hf + Bt * nu).norm() <= 1e-8 * Hf.norm());
  // A feasible perturbation (in the null space of B) can only raise the energy.
  Eigen::FullPivLU<Eigen::MatrixXd> lu(Eigen::MatrixXd(p.B));
  const Eigen::MatrixXd Z = lu.kernel();
  REQUIRE(Z.cols() == p.L.rows() - p.B.rows());
  const Eigen::VectorXd step = 1e-3 * Z.col(0).normalized() * al.f.norm();
  const auto energy = [&](const Eigen::VectorXd& f) {
    return (p.L * f - p.lambda * f).squaredNorm();
  };
  CHECK(energy(al.f + step) > al.energy);
  CHECK(energy(al.f - step) > al.energy);
}

TEST_CASE("qe_hessian is (L - lambda I)^T (L - lambda I)", "[qe]") {
  const QeProblem p = random_problem(6, 4, -20.0, 5);
  const Eigen::MatrixXd L = Eigen::MatrixXd(p.L);
  const Eigen::MatrixXd A = L - p.lambda * Eigen::MatrixXd::Identity(L.rows(), L.cols());
  const Eigen::MatrixXd expected = A.transpose() * A;
  CHECK((Eigen::MatrixXd(qe_hessian(p.L, p.lambda)) - expected).norm() <= 1e-12 * expected.norm());
}

TEST_CASE("al-cholmod is deterministic", "[qe][agreement]") {
  const QeProblem p = random_problem(20, 60, -80.0, 9);
  const QeResult a = solve(p, Solver::AugmentedCholmod);
  const QeResult b = solve(p, Solver::AugmentedCholmod);
  REQUIRE(a.f.size() == b.f.size());
  CHECK(std::memcmp(a.f.data(), b.f.data(), sizeof(double) * a.f.size()) == 0);
}
