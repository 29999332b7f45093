// Benchmark of solve-qe against its floor: one supernodal Cholesky (AMD analysis + numeric
// factorisation) of H = (L - lambda I)^T (L - lambda I) on the same ops state, then each solver.
//   build/bin/bench-qe-floor out/<model>/ops [repeats]
// Prints one Markdown table row: vertices, constraints, floor (analysis / numeric), each solver's
// total (factor / solve), iterations, agreement, and the BLAS CHOLMOD runs on. Best of `repeats`.
#include <chrono>
#include <cstdio>
#include <string>

#include "specquad/qe/cholmod_factor.hpp"
#include "specquad/qe/quasi_eigenfunction.hpp"
#include "specquad/store/state.hpp"

using namespace specquad;
using Clock = std::chrono::steady_clock;

static double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: bench-qe-floor OPS_STATE [repeats]\n");
    return 2;
  }
  const int repeats = argc > 2 ? std::stoi(argv[2]) : 3;
  const store::StateReader ops(argv[1]);
  qe::QeProblem p;
  p.L = ops.read_csr("L");
  p.B = ops.read_csr("B");
  p.C = store::npy_to_vector<double>(ops.read_array("C"));
  p.W = ops.read_csr("W");
  p.mass = store::npy_to_vector<double>(ops.read_array("mass"));
  p.lambda = ops.metrics().at("lambda").get<double>();
  const qe::CscMatrix H = qe::CscMatrix(qe::qe_hessian(p.L, p.lambda));

  double best_analysis = 1e30, best_numeric = 1e30;
  for (int r = 0; r < repeats; ++r) {
    qe::CholmodFactor chol(qe::CholmodFactor::Method::SupernodalLLT,
                           qe::CholmodFactor::Ordering::Amd);
    auto t0 = Clock::now();
    chol.analyze(H);
    best_analysis = std::min(best_analysis, seconds_since(t0));
    t0 = Clock::now();
    chol.factorize(H, "H");
    best_numeric = std::min(best_numeric, seconds_since(t0));
  }
  qe::QeResult results[2];
  double best[2] = {1e30, 1e30};
  const qe::Solver solvers[2] = {qe::Solver::AugmentedCholmod, qe::Solver::KktUmfpack};
  for (int s = 0; s < 2; ++s)
    for (int r = 0; r < repeats; ++r) {
      qe::QeOptions o;
      o.solver = solvers[s];
      o.mode = qe::Mode::Constrained;
      const auto t0 = Clock::now();
      qe::QeResult res = qe::solve_quasi_eigenfunction(p, o);
      const double t = seconds_since(t0);
      if (t < best[s]) best[s] = t, results[s] = std::move(res);
    }
  const double agreement = (results[0].f - results[1].f).norm() / results[1].f.norm();
  std::printf(
      "| %lld | %lld | %.3f / %.3f | %.3f (%.3f / %.3f, %d it) | %.3f (%.3f / %.3f) | %.1e | %.2f "
      "|\n",
      static_cast<long long>(p.L.rows()), static_cast<long long>(p.B.rows()), best_analysis,
      best_numeric, best[0], results[0].factor_seconds, results[0].solve_seconds,
      results[0].iterations, best[1], results[1].factor_seconds, results[1].solve_seconds,
      agreement, best[0] / (best_analysis + best_numeric));
  std::fprintf(stderr, "BLAS: %s\n", results[0].blas.c_str());
  return 0;
}
