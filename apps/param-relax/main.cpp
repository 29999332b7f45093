// param-relax: msc state -> param state (each cell onto the unit square, relaxed into one
// seamless parameterisation; relaxed node positions). See PIPELINE.md ("Stages") and
// docs/DESIGN.md ("param-relax").

#include <cmath>

#include <CLI/CLI.hpp>

#include "specquad/core/log.hpp"
#include "specquad/core/stage_main.hpp"
#include "specquad/param/relax_parameterisation.hpp"

using namespace specquad;

namespace {

struct Paths {
  std::string in, out;
};

void write_arrays(const param::LayoutContext& ctx, const param::RelaxedParameterisation& r,
                  store::StateWriter& state) {
  const auto n_cells = static_cast<Eigen::Index>(ctx.patches.cells.size());
  Eigen::MatrixXi nb(n_cells, 4), nb_side(n_cells, 4);
  for (Eigen::Index c = 0; c < n_cells; ++c)
    for (int k = 0; k < 4; ++k) {
      nb(c, k) = ctx.patches.cells[c].neighbour[k].cell;
      nb_side(c, k) = ctx.patches.cells[c].neighbour[k].side;
    }
  std::vector<std::int32_t> cell(r.param.cell.begin(), r.param.cell.end());
  state.write_array("sector_cell", store::vector_to_npy(cell));
  state.write_array("sector_uv", store::matrix_to_npy<double>(r.param.uv));
  state.write_array("node_position", store::matrix_to_npy<double>(r.node_position));
  state.write_array("node_face", store::matrix_to_npy<std::int32_t>(r.node_face));
  state.write_array("node_bary", store::matrix_to_npy<double>(r.node_bary));
  state.write_array("node_move", store::matrix_to_npy<double>(r.node_move));
  state.write_array("cell_distortion", store::matrix_to_npy<double>(r.distortion_final));
  state.write_array("cell_distortion_initial", store::matrix_to_npy<double>(r.distortion_initial));
  state.write_array("cell_neighbour", store::matrix_to_npy<std::int32_t>(nb));
  state.write_array("cell_neighbour_side", store::matrix_to_npy<std::int32_t>(nb_side));
}

/// Mean and maximum over the cells that have a value (invalid cells hold NaN); 1 if none.
double valid_mean(const Eigen::VectorXd& v) {
  double sum = 0.0;
  int n = 0;
  for (double x : v)
    if (std::isfinite(x)) sum += x, ++n;
  return n ? sum / n : 1.0;
}
double valid_max(const Eigen::VectorXd& v) {
  double m = 1.0;
  for (double x : v)
    if (std::isfinite(x)) m = std::max(m, x);
  return m;
}

void fill_metrics(const param::LayoutContext& ctx, const param::RelaxedParameterisation& r,
                  bool relax, store::Json& m) {
  const double chord = param::mean_arc_chord(ctx);
  m["n_cells"] = ctx.patches.cells.size();
  m["n_nodes"] = ctx.node_type.size();
  m["iterations"] = relax ? 1 : 0;
  m["n_tails_unzipped"] = ctx.n_tails_unzipped;
  m["n_nodes_kept"] = r.n_nodes_kept;
  m["n_corners_moved_to_merge_points"] = ctx.moved_corner_points.size();
  m["n_unknowns"] = r.relaxation.n_unknowns;
  m["n_points_fixed"] = r.relaxation.n_points_fixed;
  m["n_singular_points"] = r.relaxation.n_singular_points;
  m["n_points_on_curves"] = r.relaxation.n_points_on_curves;
  m["energy_initial"] = r.relaxation.energy_initial;
  m["energy_final"] = r.relaxation.energy_final;
  m["max_node_move"] = r.node_move.size() ? r.node_move.maxCoeff() : 0.0;
  m["mean_node_move"] = r.node_move.size() ? r.node_move.mean() : 0.0;
  m["max_node_move_fraction_of_arc"] = (r.node_move.size() ? r.node_move.maxCoeff() : 0.0) / chord;
  m["mean_arc_chord"] = chord;
  m["n_cells_parameterised"] = ctx.patches.cells.size() - ctx.patches.n_invalid();
  m["distortion_mean_initial"] = valid_mean(r.distortion_initial);
  m["distortion_max_initial"] = valid_max(r.distortion_initial);
  m["distortion_mean"] = valid_mean(r.distortion_final);
  m["distortion_max"] = valid_max(r.distortion_final);
  std::vector<std::string> warnings;
  for (const auto& c : ctx.patches.cells)
    if (!c.valid && warnings.size() < 20)
      warnings.push_back(c.problem + ": left out of the parameterisation");
  m["warnings"] = warnings;
  m["n_flipped_triangles_initial"] = r.n_flipped_initial;
  m["n_flipped_triangles"] = r.n_flipped_final;
  m["solve_seconds"] = r.relaxation.solve_seconds;
}

/// One warning line for the cells left out of the parameterisation (the manifest's `warnings`
/// name up to 20 of them; each is also printed as a detail line, for --verbose).
void print_left_out(const store::Json& m) {
  const auto& warnings = m["warnings"];
  if (warnings.empty()) return;
  const int n_left = m["n_cells"].get<int>() - m["n_cells_parameterised"].get<int>();
  for (const auto& w : warnings) log_detail("param-relax: " + w.get<std::string>());
  std::string first = warnings.front().get<std::string>();
  first = first.substr(0, first.find(": left out"));
  log_warning("param-relax: " + std::to_string(n_left) + " of " +
              std::to_string(m["n_cells"].get<int>()) +
              " cells left out of the parameterisation (the first: " + first +
              "); they stay in the quad mesh as quads between their nodes, which keep their "
              "extract-msc positions (--resample fills them as Coons patches of their sides); "
              "--verbose lists them");
}

void print_summary(const store::Json& m) {
  log_info("param-relax: " + std::to_string(m["n_cells"].get<int>()) + " cells; distortion mean " +
           std::to_string(m["distortion_mean_initial"].get<double>()) + " -> " +
           std::to_string(m["distortion_mean"].get<double>()) + ", max " +
           std::to_string(m["distortion_max_initial"].get<double>()) + " -> " +
           std::to_string(m["distortion_max"].get<double>()) + "; largest node move " +
           std::to_string(m["max_node_move_fraction_of_arc"].get<double>()) + " of the mean arc; " +
           std::to_string(m["n_flipped_triangles"].get<int>()) + " flipped small triangles; " +
           std::to_string(m["n_cells_parameterised"].get<int>()) + " of the cells parameterised");
  print_left_out(m);
}

void run(const Paths& p, const param::RelaxOptions& o, const std::string& command) {
  PhaseTimer timer("param-relax");
  timer.start("read states");
  const store::StateReader msc(p.in);
  timer.start("cell patches");
  const param::LayoutContext ctx = param::read_layout_context(msc);
  const param::RelaxedParameterisation r = param::relax_parameterisation(ctx, o, &timer);

  store::StateWriter state(p.out, "param-relax", timer, command, store::Json{{"relax", o.relax}});
  state.add_input_state("msc", msc);
  write_arrays(ctx, r, state);
  fill_metrics(ctx, r, o.relax, state.metrics());
  state.timer().stop();
  print_summary(state.metrics());
  state.commit();
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "param-relax: parameterises every Morse-Smale cell onto the unit square (corners at its "
      "nodes, sides by arc length, interior harmonic with cotangent weights), then relaxes "
      "nodes and arcs by minimising the Dirichlet energy of the seamless parameterisation the "
      "cells' transition maps glue together: corners and singular nodes stay, boundary and "
      "feature nodes slide along their curves. Reads an msc state; writes a param state.",
      "param-relax"};
  Paths paths;
  param::RelaxOptions options;
  app.add_option("--in", paths.in, "Input msc state (extract-msc)")->required();
  app.add_option("--out", paths.out, "Output param state directory (written atomically)")
      ->required();
  app.add_flag("--relax,!--no-relax", options.relax,
               "Relax nodes and arcs (default on); --no-relax keeps the per-cell maps");
  add_common_options(app);
  return stage_main(app, argc, argv, [&] { run(paths, options, command_line(argc, argv)); });
}
