// enhance-vibration: qe state -> vib state (the QE after vibration enhancement, paper sec. 3.4,
// eq. 19). The energy's normalisation (what --omega and --xi mean) is documented at the top of
// libs/vibration/src/enhance_vibration.cpp.

#include <CLI/CLI.hpp>

#include <cstdio>

#include "specquad/core/cli_checks.hpp"
#include "specquad/core/errors.hpp"
#include "specquad/core/log.hpp"
#include "specquad/core/progress.hpp"
#include "specquad/core/stage_main.hpp"
#include "specquad/store/state.hpp"
#include "specquad/vibration/enhance_vibration.hpp"

using namespace specquad;

namespace {

struct Paths {
  std::string in, out;
};

Eigen::VectorXd read_vector(const store::StateReader& s, const std::string& name) {
  try {
    return store::npy_to_vector<double>(s.read_array(name));
  } catch (const InvalidInput& e) {
    throw InvalidInput(s.dir().string() + "/" + name + ".npy: " + e.what());
  }
}

/// Row k's size on the QE: 1 for d2f/dn2 rows (kind 1), 1/sqrt(-lambda) for slope rows.
Eigen::VectorXd constraint_scales(const store::StateReader& ops, Eigen::Index rows, double lambda) {
  const store::NpyArray kind = ops.read_array("constraint_kind");
  if (kind.size() != rows)
    throw InvalidInput(ops.dir().string() + "/constraint_kind.npy: has " +
                       std::to_string(kind.size()) + " entries, B has " + std::to_string(rows) +
                       " rows");
  const std::uint8_t* k = kind.as<std::uint8_t>();
  Eigen::VectorXd s(rows);
  for (Eigen::Index i = 0; i < rows; ++i) s(i) = k[i] == 1 ? 1.0 : 1.0 / std::sqrt(-lambda);
  return s;
}

vibration::VibrationProblem read_problem(const store::StateReader& qe) {
  if (qe.stage() != "solve-qe")
    throw InvalidInput(qe.dir().string() + ": is a " + qe.stage() + " state, expected solve-qe");
  const auto ops = qe.find_upstream("build-operators");
  if (!ops) throw InvalidInput(qe.dir().string() + ": no build-operators state upstream of it");
  vibration::VibrationProblem p;
  p.f0 = read_vector(qe, "f");
  const store::Json& m = qe.metrics();
  if (!m.contains("lambda") || !m["lambda"].is_number())
    throw InvalidInput(qe.dir().string() + "/manifest.json: metrics.lambda is missing");
  p.lambda = m["lambda"].get<double>();
  p.L = ops->read_csr("L");
  p.B = ops->read_csr("B");
  p.C = read_vector(*ops, "C");
  p.Du = ops->read_csr("Du");
  p.Dv = ops->read_csr("Dv");
  p.Duu = ops->read_csr("Duu");
  p.Duv = ops->read_csr("Duv");
  p.Dvv = ops->read_csr("Dvv");
  p.constraint_scale = constraint_scales(*ops, p.B.rows(), p.lambda);
  return p;
}

store::Json terms_json(const vibration::EnergyTerms& e) {
  return {{"energy", e.total}, {"e_l", e.e_l}, {"e_a", e.e_a}, {"penalty", e.penalty}};
}

void fill_metrics(const vibration::VibrationResult& r, const vibration::VibrationProblem& p,
                  store::Json& m) {
  const auto& start = r.history.front();
  const auto& end = r.history.back();
  m["lambda"] = p.lambda;
  m["n_vertices"] = p.f0.size();
  m["n_constraints"] = p.B.rows();
  m["iterations"] = r.iterations;
  m["rejected_steps"] = r.rejected_steps;
  m["energy_start"] = start.total;
  m["energy_end"] = end.total;
  m["e_l_start"] = start.e_l;
  m["e_l_end"] = end.e_l;
  m["e_a_start"] = start.e_a;
  m["e_a_end"] = end.e_a;
  m["penalty_start"] = start.penalty;
  m["penalty_end"] = end.penalty;
  store::Json history = store::Json::array();
  for (std::size_t i = 0; i < r.history.size(); ++i) {
    store::Json h = terms_json(r.history[i]);
    h["iteration"] = static_cast<int>(i);
    history.push_back(h);
  }
  m["energy_history"] = history;
  m["amplitude_ratio_min_before"] = r.ratio_before.min;
  m["amplitude_ratio_p05_before"] = r.ratio_before.p05;
  m["amplitude_ratio_mean_before"] = r.ratio_before.mean;
  m["amplitude_ratio_min_after"] = r.ratio_after.min;
  m["amplitude_ratio_p05_after"] = r.ratio_after.p05;
  m["amplitude_ratio_mean_after"] = r.ratio_after.mean;
  m["constraint_residual_max"] = r.constraint_residual_max;
  m["analyze_seconds"] = r.analyze_seconds;
  m["factor_seconds"] = r.factor_seconds;
  m["solve_seconds"] = r.solve_seconds;
  m["factor_nnz"] = r.factor_nnz;
  m["factor_ordering"] = r.factor_ordering;
  m["factorizations"] = r.factorizations;
  m["cg_iterations"] = r.cg_iterations;
  m["cg_seconds"] = r.cg_seconds;
  m["final_damping"] = r.final_damping;
}

std::string number(double x) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.4g", x);
  return buffer;
}

void print_summary(const store::Json& m) {
  log_info("enhance-vibration: " + std::to_string(m["iterations"].get<int>()) + " iterations, E " +
           number(m["energy_start"].get<double>()) + " -> " +
           number(m["energy_end"].get<double>()) + "; amplitude ratio mean " +
           number(m["amplitude_ratio_mean_before"].get<double>()) + " -> " +
           number(m["amplitude_ratio_mean_after"].get<double>()) + ", 5th percentile " +
           number(m["amplitude_ratio_p05_before"].get<double>()) + " -> " +
           number(m["amplitude_ratio_p05_after"].get<double>()) + "; max|Bf - C| " +
           number(m["constraint_residual_max"].get<double>()));
  log_detail("enhance-vibration: factor " + number(m["factor_seconds"].get<double>()) +
             " s, whole optimisation " + number(m["solve_seconds"].get<double>()) + " s");
}

void run(const Paths& paths, const vibration::VibrationOptions& o, const std::string& command) {
  PhaseTimer timer("enhance-vibration");
  timer.start("read states");
  const store::StateReader qe(paths.in);
  const vibration::VibrationProblem problem = read_problem(qe);
  timer.start("optimise");
  ProgressMeter progress("enhance-vibration", "iteration", o.iterations);
  vibration::VibrationOptions with_progress = o;
  with_progress.on_iteration = [&](int it, double e) { progress.step(it, "E " + number(e)); };
  const vibration::VibrationResult result = vibration::enhance_vibration(problem, with_progress);

  store::StateWriter state(paths.out, "enhance-vibration", timer, command,
                           store::Json{{"iters", o.iterations},
                                       {"omega", o.omega},
                                       {"xi", o.xi},
                                       {"step_tolerance", o.step_tolerance}});
  state.add_input_state("qe", qe);
  state.write_array("f", store::matrix_to_npy<double>(result.f));
  state.write_array("amplitude_ratio", store::matrix_to_npy<double>(result.ratio));
  fill_metrics(result, problem, state.metrics());
  state.timer().stop();
  print_summary(state.metrics());
  state.commit();
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "enhance-vibration: vibration enhancement of a quasi-eigenfunction (paper sec. 3.4): "
      "minimises E = e_L + omega e_a + xi e_p (eq. 19, normalised: Laplacian residual relative "
      "to the QE's, mean amplitude imbalance, mean relative constraint violation) by damped "
      "Gauss-Newton. Reads a solve-qe state; writes a vib state (f.npy, amplitude_ratio.npy).",
      "enhance-vibration"};
  Paths paths;
  vibration::VibrationOptions options;
  app.add_option("--in", paths.in, "Input qe state (from solve-qe)")->required();
  app.add_option("--out", paths.out, "Output vib state directory (written atomically)")->required();
  app.add_option("--iters", options.iterations,
                 "Gauss-Newton iterations (0: f passes through unchanged)")
      ->capture_default_str()
      ->check(CLI::Range(0, 1000));
  app.add_option("--omega", options.omega, "Weight of the amplitude-imbalance term")
      ->capture_default_str()
      ->check(cli::non_negative());
  app.add_option("--xi", options.xi, "Weight of the constraint penalty")
      ->capture_default_str()
      ->check(cli::non_negative());
  app.add_option("--step-tolerance", options.step_tolerance,
                 "Relative residual at which a Gauss-Newton step solved by conjugate gradients on "
                 "the last CHOLMOD factorisation is accepted (the factor is renewed when CG needs "
                 "more than 20 iterations, or the step before needed more than 12); dimensionless "
                 "fraction in [0, 0.5]; 0 factorises J^T J at every step (exact Gauss-Newton, "
                 "as the paper)")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 0.5));
  add_common_options(app);
  return stage_main(app, argc, argv, [&] { run(paths, options, command_line(argc, argv)); });
}
