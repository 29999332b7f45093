// build-operators: prep state -> ops state (L_r, mass, frames, derivative stencils, B and C).
// See PIPELINE.md ("Stages") and docs/DESIGN.md ("The ops state").

#include <string>

#include <CLI/CLI.hpp>

#include "ops_state.hpp"
#include "specquad/core/cli_checks.hpp"
#include "specquad/core/log.hpp"
#include "specquad/core/stage_main.hpp"

using namespace specquad;

namespace {

struct Paths {
  std::string in, out;
};

void add_options(CLI::App& app, Paths& p, operators::OperatorOptions& o) {
  app.add_option("--in", p.in, "Input prep state (from prep-features)")->required();
  app.add_option("--out", p.out, "Output ops state directory (written atomically)")->required();
  // transform, not check: IsMember rewrites "Voronoi" to "voronoi", which check() would discard.
  app.add_option_function<std::string>(
         "--mass",
         [&o](const std::string& name) {
           o.mass = name == "barycentric" ? operators::MassLumping::Barycentric
                                          : operators::MassLumping::Voronoi;
         },
         "Lumped vertex areas of L_r: voronoi (mixed Voronoi areas, Meyer et al. 2002) or "
         "barycentric (A_i / 3, eq. 8 literally)")
      ->transform(CLI::IsMember({"voronoi", "barycentric"}, CLI::ignore_case))
      ->default_str("voronoi");
  app.add_option("--max-stencil-condition", o.stencil.max_condition,
                 "Refit a vertex's quadratic on one more ring when the condition number of its "
                 "scaled design matrix (dimensionless) exceeds this")
      ->capture_default_str()
      ->check(cli::closed(1.0, 1e12));
  app.add_option("--max-stencil-rings", o.stencil.max_rings,
                 "Largest neighbourhood a stencil may grow to, in rings of vertices around it")
      ->capture_default_str()
      ->check(cli::closed(2, 8, "rings"));
  app.add_option("--curve-fit-degree", o.stencil.curve_fit_degree,
                 "Degree of the polynomial fitted at curve vertices for the constraint rows "
                 "(2 = the paper's quadratic; 4 cuts the one-sided truncation error)")
      ->capture_default_str()
      ->check(cli::closed(2, 4));
  app.add_option("--curve-fit-points", o.stencil.curve_fit_points,
                 "Grow a curve vertex's neighbourhood by whole rings until it has this many points "
                 "(vertices; for degree > 2)")
      ->capture_default_str()
      ->check(cli::closed(6, 200, "points"));
  app.add_option("--curve-fit-radius", o.stencil.curve_fit_radius,
                 "Wave-number-scaled neighbourhood radius c (dimensionless; 0 = off): a curve "
                 "vertex's neighbourhood takes a further ring only while k R <= c (R the ring's "
                 "radius, k = sqrt(-lambda r) the local wave number), from " +
                     std::to_string(o.stencil.curve_fit_min_points) +
                     " points up to --curve-fit-points")
      ->capture_default_str()
      ->check(cli::closed(0.0, 10.0));
  app.add_option("--dependence-tolerance", o.constraints.dependence_tolerance,
                 "Drop a constraint row whose unit-normalised distance to the span of the rows "
                 "kept before it (dimensionless) is at most this")
      ->capture_default_str()
      ->check(cli::closed(0.0, 0.5));
}

void run(const Paths& p, const operators::OperatorOptions& o, const std::string& command) {
  PhaseTimer timer("build-operators");
  timer.start("read prep state");
  const store::StateReader prep(p.in);
  if (prep.stage() != "prep-features")
    throw InvalidInput(p.in + ": is a " + prep.stage() + " state, expected prep-features");
  const operators::OperatorInput in = operators::read_prep_state(prep);
  const operators::Operators ops = operators::build_operators(in, o, &timer);

  store::StateWriter state(p.out, "build-operators", timer, command, operators::parameters_json(o));
  state.add_input_state("prep", prep);
  operators::write_ops_state(ops, in, state);
  state.timer().stop();
  const auto& m = state.metrics();
  log_info("build-operators: " + std::to_string(m["n_constraints"].get<long>()) + " constraints (" +
           std::to_string(m["n_dropped_constraints"].get<long>()) + " dependent dropped), " +
           std::to_string(m["n_enlarged_stencils"].get<long>()) + " stencils enlarged");
  state.commit();
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "build-operators: the density-modulated cotangent Laplacian L_r (paper eq. 8) and "
      "its lumped mass, local frames and charts, derivative stencils D_u D_v D_uu D_uv "
      "D_vv from local quadratic fits (eq. 9), and the curve constraints B f = C "
      "(eqs. 10-11) from a prep state. Writes an ops state.",
      "build-operators"};
  Paths paths;
  operators::OperatorOptions options;
  add_options(app, paths, options);
  add_common_options(app);
  return stage_main(app, argc, argv, [&] { run(paths, options, command_line(argc, argv)); });
}
