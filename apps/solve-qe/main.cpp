// solve-qe: ops state -> qe state (the quasi-eigenfunction f, paper eqs. 12-14).
// See PIPELINE.md ("Stages") and docs/DESIGN.md ("The qe state").

#include <CLI/CLI.hpp>

#include <cstdio>
#include <optional>

#include "qe_state.hpp"
#include "specquad/core/cli_checks.hpp"
#include "specquad/core/log.hpp"
#include "specquad/core/stage_main.hpp"

using namespace specquad;

namespace {

struct Paths {
  std::string in, out;
};

/// The flags; `lambda` stays empty unless --lambda is given.
struct Flags {
  std::optional<double> lambda;
  std::string solver = "al-cholmod";
  std::string mode = "auto";
};

void add_options(CLI::App& app, Paths& p, Flags& f, qe::QeOptions& o) {
  app.add_option("--in", p.in, "Input ops state (from build-operators)")->required();
  app.add_option("--out", p.out, "Output qe state directory (written atomically)")->required();
  app.add_option("--lambda", f.lambda,
                 "Wave number lambda (negative, on the normalised surface); default: the ops "
                 "state's metrics.lambda (from prep-features)")
      ->check(cli::negative());
  app.add_option("--solver", f.solver,
                 "al-cholmod: one supernodal Cholesky of H + rho B^T B and CG on the "
                 "multipliers (fast, exact); kkt-umfpack: the paper's KKT system with UMFPACK "
                 "(reference)")
      ->capture_default_str()
      ->check(CLI::IsMember({"al-cholmod", "kkt-umfpack"}));
  app.add_option("--mode", f.mode,
                 "constrained: minimise ||(L_r - lambda I) f||^2 subject to B f = C; eigen: the "
                 "Laplace eigenfunction whose eigenvalue is nearest lambda (unit M-norm); auto: "
                 "eigen iff there are no constraints (closed surface without features)")
      ->capture_default_str()
      ->check(CLI::IsMember({"auto", "constrained", "eigen"}));
  app.add_option("--tolerance", o.tolerance,
                 "al-cholmod stops when max|Bf - C| <= tolerance * max|C| (a fraction of max|C|; "
                 "or at the rounding error of computing Bf)")
      ->capture_default_str()
      ->check(cli::positive());
  app.add_option("--max-iterations", o.max_iterations,
                 "CG iterations al-cholmod may take in all (every refinement round)")
      ->capture_default_str()
      ->check(cli::closed(1, 1000000, "iterations"));
}

std::string number(double x) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.4g", x);
  return buffer;
}

void print_summary(const store::Json& m) {
  std::string line = "solve-qe: " + std::to_string(m["n_vertices"].get<long>()) + " vertices, " +
                     std::to_string(m["n_constraints"].get<long>()) + " constraints, " +
                     m["mode"].get<std::string>() + " mode (" + m["solver"].get<std::string>() +
                     "): energy " + number(m["energy"].get<double>());
  if (m.contains("eigenvalue"))
    line += ", eigenvalue " + number(m["eigenvalue"].get<double>());
  else
    line += ", max|Bf - C| " + number(m["constraint_residual_max"].get<double>());
  log_info(line + ", " + std::to_string(m["iterations"].get<int>()) + " iterations");
  log_detail("solve-qe: factor " + number(m["factor_seconds"].get<double>()) + " s (nnz " +
             std::to_string(m["factor_nnz"].get<long>()) + "), solve " +
             number(m["solve_seconds"].get<double>()) + " s, BLAS " + m["blas"].get<std::string>());
}

/// A factorisation estimated to take longer than this (from its symbolic analysis) gets a line
/// before it starts, e.g. "solve-qe: factorising K = H + rho B^T B (rho 1e+05), 139340 x 139340,
/// by CHOLMOD supernodal Cholesky: 17 GFlop, about 1.2 s"; --quiet drops it.
constexpr double kAnnouncedSeconds = 1.0;

void run(const Paths& p, const Flags& f, qe::QeOptions o, const std::string& command) {
  o.solver = qe::parse_solver(f.solver);
  o.mode = qe::parse_mode(f.mode);
  o.before_factorisation = [](const qe::FactorisationPlan& plan) {
    if (plan.estimated_seconds() > kAnnouncedSeconds)
      log_info("solve-qe: factorising " + plan.summary());
  };
  o.on_eigen_progress = [](int solves, double seconds) {
    log_info("solve-qe: eigen mode: shift-invert Lanczos still searching, " +
             std::to_string(solves) + " solves with the factor, " +
             std::to_string(static_cast<int>(seconds)) +
             " s so far (symmetric shapes with repeated eigenvalues take longest)");
  };
  PhaseTimer timer("solve-qe");
  timer.start("read ops state");
  const store::StateReader ops(p.in);
  const qe::QeProblem problem = qe::read_ops_state(ops, f.lambda);
  timer.start("solve");
  const qe::QeResult result = qe::solve_quasi_eigenfunction(problem, o);

  store::StateWriter state(p.out, "solve-qe", timer, command, qe::parameters_json(o, f.lambda));
  state.add_input_state("ops", ops);
  qe::write_qe_state(result, problem, ops, state);
  state.timer().stop();
  print_summary(state.metrics());
  state.commit();
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "solve-qe: the quasi-eigenfunction f minimising ||(L_r - lambda I) f||^2 subject to "
      "the curve constraints B f = C (paper eqs. 12-14), or, on a surface without "
      "boundary and feature curves, the Laplace eigenfunction whose eigenvalue is nearest "
      "lambda. Reads an ops state; writes a qe state (f.npy).",
      "solve-qe"};
  Paths paths;
  Flags flags;
  qe::QeOptions options;
  add_options(app, paths, flags, options);
  add_common_options(app);
  return stage_main(app, argc, argv, [&] { run(paths, flags, options, command_line(argc, argv)); });
}
