// prep-features: input mesh -> prep state (normalised mesh, curves, corners, density, lambda).
// See PIPELINE.md ("Stages") and docs/DESIGN.md ("The prep state").

#include <CLI/CLI.hpp>

#include "prep_state.hpp"
#include "specquad/core/cli_checks.hpp"
#include "specquad/core/log.hpp"
#include "specquad/core/stage_main.hpp"
#include "specquad/features/feature_graph.hpp"
#include "specquad/mesh/mesh_io.hpp"

using namespace specquad;

namespace {

struct Paths {
  std::string mesh, out, features;
};

void add_options(CLI::App& app, Paths& p, prep::PrepOptions& o) {
  app.add_option("--mesh", p.mesh, "Input surface mesh: .obj, .off, .ply (ascii/binary), .stl")
      ->required();
  app.add_option("--out", p.out, "Output state directory (written atomically)")->required();
  app.add_option("--features", p.features,
                 "Extra feature edges: lines 'i j' of 0-based input vertex indices, '#' comments "
                 "(default: none)");
  app.add_option("--feature-angle", o.feature_angle,
                 "Sharp-edge threshold: angle between adjacent face normals, degrees; 0 disables")
      ->capture_default_str()
      ->check(cli::closed_open(0.0, 180.0, "degrees"));
  app.add_option("--corner-angle", o.corner_angle,
                 "A curve vertex turning by more than this is a corner, degrees")
      ->capture_default_str()
      ->check(cli::open(0.0, 180.0, "degrees"));
  app.add_option("--min-fragment-length", o.min_fragment_length,
                 "Drop isolated feature fragments shorter than this, normalised units (the mesh "
                 "scaled into [-1,1]^3, largest half-extent 1)")
      ->capture_default_str()
      ->check(cli::non_negative("normalised units"));
  app.add_option("--min-feature-quads", o.min_feature_quads,
                 "Drop feature curves that end inside the surface, and isolated groups of them, "
                 "shorter than this many local quad edges (pi/sqrt(-lambda r)); 0 keeps them")
      ->capture_default_str()
      ->check(cli::closed(0.0, 100.0, "quad edges"));
  app.add_option("--min-feature-separation", o.min_feature_separation,
                 "Drop feature curves that run closer than this many local quad edges to other "
                 "curves along their whole length (a crease beside a boundary); 0 keeps them")
      ->capture_default_str()
      ->check(cli::closed(0.0, 10.0, "quad edges"));
  app.add_option("--min-region-quads", o.min_region_quads,
                 "Drop, one at a time (the shortest on its border), feature curves enclosing a "
                 "region smaller than this many local quad areas (pi^2/(-lambda r)), which no quad "
                 "fits; 0 keeps them")
      ->capture_default_str()
      ->check(cli::closed(0.0, 100.0, "quad areas"));
  app.add_flag("--tube-seams,!--no-tube-seams", o.tube_seams,
               "Add a feature curve along every tube (a region between two closed curves without "
               "corners, of Euler characteristic 0: an open cylinder, a boss's side wall), from "
               "rim to rim, whose symmetric QE would be an axial wave with rings of crests "
               "(default on)");
  app.add_flag("--disk-seams,!--no-disk-seams", o.disk_seams,
               "Add a feature curve across every round disk (a region bounded by one closed curve "
               "without corners, of Euler characteristic 1: a circular plate, a dome), from rim "
               "to rim, whose symmetric QE would be a radial wave with rings of crests (default "
               "on)");
  app.add_option("--layout-levels", o.layout_levels,
                 "auto: from " + std::to_string(static_cast<int>(prep::kLayoutLevelMinQuads)) +
                     " quads asked (--target-quads or the default count) on, lambda for a "
                     "quarter of them, which subdivide --levels auto refines by one Catmull-Clark "
                     "level (a sixteenth and two levels from 4 times as many, and so on), if the "
                     "coarser element size drops no curve, corner or part (fewer irregular "
                     "vertices, a third of the time); 0: lambda for them all")
      ->capture_default_str()
      ->check(CLI::IsMember({"auto", "0"}));
  app.add_option("--corner-window", o.corner_window,
                 "Keep an angle corner only if the curve turns by more than --corner-angle "
                 "between the points this many local quad edges before and after it, and no "
                 "sharper corner is that close; 0 keeps every angle corner")
      ->capture_default_str()
      ->check(cli::closed(0.0, 10.0, "quad edges"));
  app.add_option("--density", o.density,
                 "Density r (quad edge ~ 1/sqrt(r)): uniform | file:PATH | "
                 "featuredist:ALPHA[,SIGMA] (r = 1 + ALPHA exp(-d/SIGMA), d the geodesic distance "
                 "to the nearest curve and SIGMA in normalised units, SIGMA default 0.1) | "
                 "sizing:PATH (target edge length h per vertex, r = 1/h^2; any unit, only ratios "
                 "matter: r is scaled to min 1) | curvature:ALPHA[,SIGMA] (r = 1 + ALPHA kappa, "
                 "kappa the largest principal curvature in 1/normalised units averaged over "
                 "SIGMA normalised units, default 0.05, away from the curves)")
      ->capture_default_str();
  app.add_option("--lambda", o.lambda,
                 "Wave number lambda (negative, on the normalised surface); quad edge ~ "
                 "pi/sqrt(-lambda r) normalised units. Default: from --target-quads")
      ->check(cli::negative());
  app.add_option(
         "--target-quads", o.target_quads,
         "Target quad count N instead of --lambda: lambda = -N pi^2 / integral(r dA). "
         "Default when neither is given: input faces / 25 or, if more, quad edges of 1/20 of "
         "the bounding-box diagonal; clamped to [50, 50000]")
      ->check(cli::at_least(1.0, "quads"));
  app.add_option(
         "--refine", o.refine,
         "bisect: split edges longer than mu*pi/sqrt(-lambda r) (longest-edge bisection); "
         "remesh: first remesh isotropically (edges 0.75 of that at the smallest r, curves and "
         "corners kept), then bisect; auto: remesh if more than 10% of the area is in triangles "
         "with an angle below 10 degrees (coarse CAD/STL exports), else bisect; none")
      ->capture_default_str()
      ->check(CLI::IsMember({"auto", "bisect", "remesh", "none"}));
  app.add_option("--refine-mu", o.refine_mu,
                 "mu of the refinement threshold: the longest edge kept, as a fraction of the "
                 "target quad edge pi/sqrt(-lambda r)")
      ->capture_default_str()
      ->check(cli::open_closed(0.0, 10.0));
  app.add_option("--max-vertices", o.max_vertices, "Refuse to refine beyond this many vertices")
      ->capture_default_str()
      ->check(cli::at_least(3.0, "vertices"));
  app.add_flag("--repair", o.repair,
               "Repair what can be repaired without guessing: merge coincident vertices, drop "
               "degenerate and duplicate faces, orient consistently, drop disjoint parts too "
               "small for the element size (fewer than 6 quads for a closed part, 1 for an open "
               "one) (listed in the manifest; default off)");
}

void print_summary(const store::Json& m) {
  log_info("prep-features: " + std::to_string(m["n_vertices"].get<long>()) + " vertices, " +
           std::to_string(m["n_faces"].get<long>()) + " faces, " +
           std::to_string(m["n_feature_curves"].get<long>()) + " curves, " +
           std::to_string(m["n_corners"].get<long>()) + " corners, lambda " +
           std::to_string(m["lambda"].get<double>()));
}

void run(const Paths& p, const prep::PrepOptions& o, const std::string& command) {
  prep::validate(o);
  PhaseTimer timer("prep-features");
  timer.start("read mesh");
  const mesh::PolygonSoup soup = mesh::read_polygon_soup(p.mesh);
  std::vector<std::array<int, 2>> user_edges;
  if (!p.features.empty())
    user_edges = features::read_feature_edges(p.features, static_cast<int>(soup.points.size()));
  prep::PreparedSurface s = prep::prepare_surface(soup, p.mesh, user_edges, o, &timer);
  for (const auto& w : s.clean_report.warnings) log_warning(p.mesh + ": " + w);

  store::StateWriter state(p.out, "prep-features", timer, command,
                           prep::parameters_json(o, p.mesh, p.features));
  state.add_input_file("mesh", p.mesh);
  if (!p.features.empty()) state.add_input_file("features", p.features);
  const features::DensitySpec spec = features::parse_density_spec(o.density);
  if (!spec.path.empty()) state.add_input_file("density", spec.path);
  prep::write_prep_state(s, state);
  state.timer().stop();
  print_summary(state.metrics());
  state.commit();
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "prep-features: validate and normalise a surface mesh, find its boundary and "
      "feature curves and corners, evaluate the density r, choose lambda, and refine the "
      "mesh where it is too coarse for the target quad size. Writes a prep state.",
      "prep-features"};
  Paths paths;
  prep::PrepOptions options;
  add_options(app, paths, options);
  add_common_options(app);
  return stage_main(app, argc, argv, [&] { run(paths, options, command_line(argc, argv)); });
}
