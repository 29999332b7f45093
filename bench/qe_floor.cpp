// Benchmark of solve-qe against its floor: one supernodal Cholesky (AMD analysis + numeric
// factorisation) of H = (L - lambda I)^T (L - lambda I) on the same ops state, then each solver.
//   build/bin/bench-qe-floor out/<model>/ops [repeats]
// Prints one Markdown table row: vertices, constraints, floor (analysis / numeric), each solver's
// total (factor / solve), iterations, agreement, and the BLAS CHOLMOD runs on. Best of `repeats`.
// Unlike the stages, it leaves OpenBLAS at its own default thread count (bench/RESULTS.md).
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <string>

#include <CLI/CLI.hpp>

#include "specquad/core/cli_checks.hpp"
#include "specquad/core/stage_main.hpp"
#include "specquad/qe/cholmod_factor.hpp"
#include "specquad/qe/quasi_eigenfunction.hpp"
#include "specquad/store/state.hpp"

using namespace specquad;
using Clock = std::chrono::steady_clock;

namespace {

double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

qe::QeProblem read_problem(const std::string& dir) {
  const store::StateReader ops(dir);
  qe::QeProblem p;
  p.L = ops.read_csr("L");
  p.B = ops.read_csr("B");
  p.C = store::npy_to_vector<double>(ops.read_array("C"));
  p.W = ops.read_csr("W");
  p.mass = store::npy_to_vector<double>(ops.read_array("mass"));
  p.lambda = ops.metrics().at("lambda").get<double>();
  return p;
}

/// The floor: best AMD analysis and best numeric supernodal Cholesky of H, in seconds.
std::pair<double, double> measure_floor(const qe::QeProblem& p, int repeats) {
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
  return {best_analysis, best_numeric};
}

/// The fastest of `repeats` constrained solves with `solver`; its total time in `best`.
qe::QeResult measure_solver(const qe::QeProblem& p, qe::Solver solver, int repeats, double& best) {
  qe::QeResult fastest;
  best = 1e30;
  for (int r = 0; r < repeats; ++r) {
    qe::QeOptions o;
    o.solver = solver;
    o.mode = qe::Mode::Constrained;
    const auto t0 = Clock::now();
    qe::QeResult res = qe::solve_quasi_eigenfunction(p, o);
    const double t = seconds_since(t0);
    if (t < best) best = t, fastest = std::move(res);
  }
  return fastest;
}

void run(const std::string& dir, int repeats) {
  const qe::QeProblem p = read_problem(dir);
  const auto [best_analysis, best_numeric] = measure_floor(p, repeats);
  double best[2];
  const qe::QeResult results[2] = {
      measure_solver(p, qe::Solver::AugmentedCholmod, repeats, best[0]),
      measure_solver(p, qe::Solver::KktUmfpack, repeats, best[1])};
  const double agreement = (results[0].f - results[1].f).norm() / results[1].f.norm();
  std::printf(
      "| %lld | %lld | %.3f / %.3f | %.3f (%.3f / %.3f, %d it) | %.3f (%.3f / %.3f) | %.1e | %.2f "
      "|\n",
      static_cast<long long>(p.L.rows()), static_cast<long long>(p.B.rows()), best_analysis,
      best_numeric, best[0], results[0].factor_seconds, results[0].solve_seconds,
      results[0].iterations, best[1], results[1].factor_seconds, results[1].solve_seconds,
      agreement, best[0] / (best_analysis + best_numeric));
  std::fprintf(stderr, "BLAS: %s\n", results[0].blas.c_str());
}

}  // namespace

int main(int argc, char** argv) {
  // Huge pages and one OpenBLAS thread as every stage, so that floor and stages compare. (With
  // OpenBLAS's two threads the floor gained nothing once CHOLMOD's teams were capped, and their
  // spinning slowed al-cholmod's two-thread solves 0.06 -> 0.68 s on fandisk.)
  restart_with_huge_pages(argv, true);
  CLI::App app{
      "bench-qe-floor: times solve-qe's two solvers (al-cholmod, kkt-umfpack) against the floor, "
      "one AMD analysis plus one supernodal numeric Cholesky of H = (L - lambda I)^T (L - lambda "
      "I), on an ops state. Prints one Markdown table row (bench/RESULTS.md, 'solve-qe against "
      "its floor'): vertices, constraints, floor s (analysis / numeric), each solver's best total "
      "s (factor / solve), CG iterations, relative agreement of the two f, al-cholmod / floor; "
      "the BLAS library on stderr. OpenBLAS runs on one thread, as in the stages, unless "
      "OPENBLAS_NUM_THREADS is set.",
      "bench-qe-floor"};
  std::string dir;
  int repeats = 3;
  app.add_option("OPS_STATE", dir, "Input ops state (from build-operators)")->required();
  app.add_option("REPEATS", repeats, "Runs of each measurement; the best (fastest) is printed")
      ->capture_default_str()
      ->check(cli::closed(1, 100, "runs"));
  if (const std::optional<int> status = parse_command_line(app, argc, argv)) return *status;
  return run_reporting_errors(app.get_name(), [&] { run(dir, repeats); });
}
