// extract-msc: qe (or vib) state -> msc state (nodes, arcs, cells, the coarse quad layout).
// See PIPELINE.md ("Stages") and docs/DESIGN.md ("The msc state").

#include <CLI/CLI.hpp>

#include "msc_state.hpp"
#include "specquad/core/cli_checks.hpp"
#include "specquad/core/log.hpp"
#include "specquad/core/stage_main.hpp"
#include "specquad/msc/local_amplitude.hpp"

using namespace specquad;

namespace {

struct Paths {
  std::string in, out;
};

/// Default of --amplitude-floor: where f is below this fraction of its largest local amplitude,
/// persistence is measured as if the amplitude were this (docs/DESIGN.md "Local persistence").
constexpr double kDefaultAmplitudeFloor = 0.001;

/// The manifest's warnings, those about corners that are not minima of f along a curve in one
/// line (each is also a detail line, for --verbose).
void print_warnings(const store::Json& warnings) {
  std::vector<std::string> corners;
  for (const auto& w : warnings) {
    const std::string line = w.get<std::string>();
    if (line.ends_with(msc::kCornerNotMinimum)) {
      corners.push_back(line);
      log_detail("extract-msc: " + line);
    } else {
      log_warning("extract-msc: " + line);
    }
  }
  if (corners.empty()) return;
  const std::string first = corners.front().substr(
      0, corners.front().size() - std::string_view(msc::kCornerNotMinimum).size() - 2);
  log_warning("extract-msc: " + std::to_string(corners.size()) +
              (corners.size() == 1 ? " corner is not a minimum of f along its curve"
                                   : " corners are not minima of f along their curves") +
              " (the first: " + first + "); the quads beside them may be poor; --verbose lists " +
              (corners.size() == 1 ? "it" : "them"));
}

void print_summary(const store::Json& m) {
  log_info("extract-msc: " + std::to_string(m["n_minima"].get<int>()) + " minima, " +
           std::to_string(m["n_saddles"].get<int>()) + " saddles, " +
           std::to_string(m["n_maxima"].get<int>()) + " maxima; " +
           std::to_string(m["n_quad_cells"].get<int>()) + " of " +
           std::to_string(m["n_cells"].get<int>()) + " cells are quads; Euler " +
           (m["euler_ok"].get<bool>() ? "ok" : "MISMATCH") + "; feature coverage " +
           std::to_string(m["feature_coverage"].get<double>()));
  print_warnings(m["warnings"]);
}

void run(const Paths& p, const msc::MscOptions& o, double amplitude_floor,
         const std::string& command) {
  PhaseTimer timer("extract-msc");
  timer.start("read states");
  const store::StateReader qe(p.in);
  if (qe.stage() != "solve-qe" && qe.stage() != "enhance-vibration")
    throw InvalidInput(p.in + ": is a " + qe.stage() +
                       " state, expected solve-qe or enhance-vibration");
  const auto prep = qe.find_upstream("prep-features");
  if (!prep) throw InvalidInput(p.in + ": no prep-features state upstream of it");
  const msc::MscInput in = msc::read_msc_input(qe, *prep);
  timer.start("local amplitude");
  const double lambda = qe.metrics().value("lambda", 0.0);
  const int rings = msc::wavelength_rings(in.complex, in.V, lambda);
  const Eigen::VectorXd amplitude =
      msc::relative_local_amplitude(in.complex, in.f, rings, amplitude_floor);
  timer.start("morse-smale complex");
  const msc::MorseSmaleComplex complex =
      msc::morse_smale_complex(in.complex, in.f, o, &amplitude, &in.V);

  store::StateWriter state(p.out, "extract-msc", timer, command,
                           store::Json{{"persistence", o.persistence},
                                       {"repair", o.repair},
                                       {"local_persistence", o.local_persistence},
                                       {"amplitude_floor", amplitude_floor}});
  state.add_input_state("qe", qe);
  msc::write_msc_state(in, complex, prep->metrics().value("target_quads", 0.0), state);
  state.metrics()["amplitude_rings"] = rings;
  state.metrics()["amplitude_min"] = amplitude.minCoeff();
  state.timer().stop();
  print_summary(state.metrics());
  state.commit();
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "extract-msc: the Morse-Smale complex of a quasi-eigenfunction (stratified "
      "discrete gradient: every boundary and feature curve is a chain of arcs, every "
      "corner a minimum), simplified by persistence, with its cells as the coarse quad "
      "layout. Reads a solve-qe or enhance-vibration state; writes an msc state.",
      "extract-msc"};
  Paths paths;
  msc::MscOptions options;
  double amplitude_floor = kDefaultAmplitudeFloor;
  app.add_option("--in", paths.in, "Input state (solve-qe or enhance-vibration)")->required();
  app.add_option("--out", paths.out, "Output msc state directory (written atomically)")->required();
  app.add_option("--persistence", options.persistence,
                 "Cancel min-saddle and saddle-max pairs whose persistence is below this "
                 "fraction of the range of f (corners are never cancelled)")
      ->capture_default_str()
      ->check(cli::closed(0.0, 1.0, "(a fraction of the range of f)"));
  app.add_flag("--local-persistence,!--global-persistence", options.local_persistence,
               "Measure persistence against the range of f near the pair (its largest |f| within "
               "one wavelength, relative to the largest anywhere, at least --amplitude-floor) "
               "instead of the global range alone, so weakly vibrating regions keep their cells "
               "(default on)");
  app.add_option("--amplitude-floor", amplitude_floor,
                 "The smallest relative local amplitude the local persistence assumes: where f "
                 "is weaker than this fraction of the largest amplitude, pairs are measured as if "
                 "it were this")
      ->capture_default_str()
      ->check(cli::closed(1e-6, 1.0, "(a fraction of the largest amplitude)"));
  app.add_flag("--repair,!--no-repair", options.repair,
               "Repair degenerate cells by cancelling an extremum enclosed by one saddle's two "
               "arcs (default on)");
  add_common_options(app);
  return stage_main(app, argc, argv,
                    [&] { run(paths, options, amplitude_floor, command_line(argc, argv)); });
}
