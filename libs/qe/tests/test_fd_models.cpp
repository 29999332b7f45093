// Known answers: the finite-difference versions of the paper's 1D and 2D models (eqs. 2-7),
// whose continuous QE at lambda = -(n pi)^2 is f(u) = -cos(k u) / (k^2 cos k), k = n pi.

#include <catch2/catch.hpp>

#include <numbers>

#include "model_problems.hpp"
#include "specquad/qe/quasi_eigenfunction.hpp"

using namespace specquad::qe;
using namespace specquad::qe::test;

namespace {

constexpr double kPi = std::numbers::pi;

QeResult solve(const QeProblem& p, Solver solver) {
  QeOptions o;
  o.solver = solver;
  o.mode = Mode::Constrained;
  return solve_quasi_eigenfunction(p, o);
}

/// || f/|f| - g/|g| || (2-norm of unit vectors; the sign of f is aligned with g).
double shape_error(const Eigen::VectorXd& f, const Eigen::VectorXd& g) {
  Eigen::VectorXd a = f.normalized(), b = g.normalized();
  if (a.dot(b) < 0) a = -a;
  return (a - b).norm();
}

double relative_difference(const Eigen::VectorXd& f1, const Eigen::VectorXd& f2) {
  return (f1 - f2).norm() / f1.norm();
}

Eigen::VectorXd exact_1d_on_grid(int N, double k) {
  Eigen::VectorXd g(N + 1);
  for (int i = 0; i <= N; ++i) g[i] = exact_1d(-1.0 + 2.0 * i / N, k);
  return g;
}

}  // namespace

TEST_CASE("1D model: the discrete QE converges to -cos(ku)/(k^2 cos k)", "[qe][fd]") {
  const int n = GENERATE(2, 3);
  const double k = n * kPi;
  double previous_error = 1.0;
  for (int N : {40, 80, 160}) {
    const QeProblem p = fd_1d_problem(N, -k * k);
    const Eigen::VectorXd exact = exact_1d_on_grid(N, k);
    const QeResult kkt = solve(p, Solver::KktUmfpack);
    const QeResult al = solve(p, Solver::AugmentedCholmod);
    const double error = shape_error(al.f, exact);
    const double amplitude_error =
        (al.f - exact).cwiseAbs().maxCoeff() / exact.cwiseAbs().maxCoeff();
    INFO("n " << n << " N " << N << " shape error " << error << " amplitude error "
              << amplitude_error << " AL iterations " << al.iterations);
    CHECK(error < 0.05);
    CHECK(error < 0.5 * previous_error);  // second order: ~0.25
    CHECK(amplitude_error < 0.1);
    CHECK(shape_error(kkt.f, exact) == Approx(error).epsilon(1e-6));
    CHECK(relative_difference(kkt.f, al.f) < 1e-8);
    CHECK(al.constraint_residual_max <= 1e-12 * 1.0);
    CHECK(kkt.constraint_residual_max <= 1e-9);
    previous_error = error;
  }
}

TEST_CASE("2D model: the QE on a square is a (cos ku + cos kv)", "[qe][fd]") {
  const double k = 4 * kPi;
  double previous_error = 1.0;
  for (int N : {32, 64}) {
    const QeProblem p = fd_2d_problem(N, -k * k);
    Eigen::VectorXd exact(p.L.rows());
    for (int i = 0; i <= N; ++i)
      for (int j = 0; j <= N; ++j)
        exact[i * (N + 1) + j] = exact_1d(-1.0 + 2.0 * i / N, k) + exact_1d(-1.0 + 2.0 * j / N, k);
    const QeResult kkt = solve(p, Solver::KktUmfpack);
    const QeResult al = solve(p, Solver::AugmentedCholmod);
    const double error = shape_error(al.f, exact);
    INFO("N " << N << " shape error " << error << " AL iterations " << al.iterations << " energy "
              << al.energy);
    CHECK(error < (N == 32 ? 0.2 : 0.03));  // 8 and 16 points per wavelength
    CHECK(error < 0.5 * previous_error);
    CHECK(relative_difference(kkt.f, al.f) < 1e-8);
    CHECK(al.constraint_residual_max <= 1e-12);
    previous_error = error;
  }
}
