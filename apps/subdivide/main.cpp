// subdivide: param state -> the final quad mesh (quad state + quad.obj/ply/vtu/msh/inp), in the
// input's coordinates. See PIPELINE.md ("Stages") and docs/DESIGN.md ("subdivide").

#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>

#include <CLI/CLI.hpp>

#include "specquad/core/cli_checks.hpp"
#include "specquad/core/errors.hpp"
#include "specquad/core/log.hpp"
#include "specquad/core/stage_main.hpp"
#include "specquad/quadmesh/quad_export.hpp"
#include "specquad/subdivide/catmull_clark.hpp"
#include "specquad/subdivide/refine_and_untangle.hpp"
#include "specquad/subdivide/reflex_corners.hpp"
#include "specquad/subdivide/remove_doublets.hpp"
#include "specquad/subdivide/resample_layout.hpp"
#include "specquad/subdivide/rotate_singularities.hpp"
#include "specquad/subdivide/surface_places.hpp"
#include "specquad/subdivide/untangle.hpp"

using namespace specquad;

namespace {

struct Options {
  std::string in, out;
  int resample = 0;                   ///< N x N samples per cell; 0 = not asked for
  std::string levels_asked = "auto";  ///< --levels: a count, or auto (the prep state's plan)
  int levels = 0;                     ///< Catmull-Clark levels, resolved from levels_asked
  bool untangle = true;               ///< repair inverted / badly shaped quads locally
  bool doublet_removal = true;        ///< dissolve interior valence-2 vertices of the layout
  bool rotations = true;              ///< rotate layout edges to cancel irregular vertices
  double rotation_quality = 0.3;      ///< ... keeping the quads near them at least this good
  int rotation_travel = 6;            ///< rotations per sequence of the longer search (0: none)
  bool curve_align = true;      ///< slide curve vertices onto the curves' bends (feature alignment)
  bool chord_balance = true;    ///< slide curve vertices along their curves to shorten chord gaps
  double chord_quality = 0.5;   ///< ... keeping every quad at min(its scaled Jacobian, this)
  double align_quality = 0.7;   ///< the same for the slides of curve_align
  double pillow_angle = 180.0;  ///< degrees; a cell alone in a wider sector at a corner is pillowed
};

/// The Catmull-Clark levels --levels asks for: its count, or for auto the levels prep-features
/// planned the layout for (manifest `layout_levels`; 0 in a prep state without it).
int resolve_levels(const std::string& asked, const store::StateReader& param_state) {
  if (asked != "auto") return std::stoi(asked);
  const auto prep = param_state.find_upstream("prep-features");
  if (!prep || !prep->metrics().contains("layout_levels")) return 0;
  return prep->metrics().at("layout_levels").get<int>();
}

param::CellParameterisation read_parameterisation(const store::StateReader& s) {
  param::CellParameterisation p;
  const Eigen::VectorXi cell =
      store::npy_to_matrix<std::int32_t>(s.read_array("sector_cell")).reshaped();
  p.cell.assign(cell.data(), cell.data() + cell.size());
  p.uv = store::npy_to_matrix<double>(s.read_array("sector_uv"));
  if (p.uv.rows() != cell.size() || p.uv.cols() != 6)
    throw InvalidInput(s.dir().string() + ": sector_uv must be (#sector_cell, 6)");
  return p;
}

/// param-relax's nodes: positions and their places on the prep surface.
subdivide::LayoutNodes read_nodes(const store::StateReader& s) {
  subdivide::LayoutNodes nodes;
  nodes.position = store::npy_to_matrix<double>(s.read_array("node_position"));
  nodes.face = store::npy_to_matrix<std::int32_t>(s.read_array("node_face")).reshaped();
  nodes.bary = store::npy_to_matrix<double>(s.read_array("node_bary"));
  return nodes;
}

/// The prep surface and its curves, for projecting new vertices back onto them.
subdivide::ProjectionTarget projection_target(const param::LayoutContext& ctx,
                                              const spatial::TriangleQuery& surface) {
  subdivide::ProjectionTarget t;
  t.surface = &surface;
  std::vector<int> edges;
  for (Eigen::Index e = 0; e < ctx.topo.E.rows(); ++e)
    if (ctx.edge_curve[e] >= 0) edges.push_back(static_cast<int>(e));
  t.curve_edges.resize(static_cast<Eigen::Index>(edges.size()), 2);
  t.curve_edge_curve.resize(static_cast<Eigen::Index>(edges.size()));
  for (std::size_t i = 0; i < edges.size(); ++i) {
    t.curve_edges.row(i) = ctx.topo.E.row(edges[i]);
    t.curve_edge_curve(i) = ctx.edge_curve[edges[i]];
  }
  return t;
}

/// The surface points of the vertices a doublet removal kept, in their new order.
void keep_points(const std::vector<int>& old_vertex, subdivide::SurfacePoints& points) {
  const auto n = static_cast<Eigen::Index>(old_vertex.size());
  Eigen::VectorXi face(n);
  Eigen::MatrixXd bary(n, 3);
  for (Eigen::Index v = 0; v < n; ++v) {
    face(v) = points.face(old_vertex[v]);
    bary.row(v) = points.bary.row(old_vertex[v]);
  }
  points.face = face;
  points.bary = bary;
}

/// Dissolves the layout's doublets when asked and the mesh is the layout itself (one quad per
/// cell, n == 1); finer resamplings are left as they are.
subdivide::DoubletRemoval remove_layout_doublets(const Options& o, int n, quadmesh::QuadMesh& m,
                                                 subdivide::SurfacePoints& points) {
  if (!o.doublet_removal) return {};
  if (n > 1) {
    log_info("subdivide: doublet removal skipped (it applies to the layout, --resample 1, only)");
    return {};
  }
  subdivide::DoubletRemoval r = subdivide::remove_doublets(m);
  keep_points(r.old_vertex, points);
  return r;
}

/// Rotates the layout's edges to cancel irregular vertices (the layout itself: --resample 1, like
/// the doublet removal). `m` is `unrotated`'s copy and is changed in place. The rotations are
/// chosen on it untangled (unless untangling is off): before, parts of the layout are folded (17
/// inverted quads on elephant), and a rotation is judged by the shape of its quads.
subdivide::SingularityRotation rotate_layout_singularities(
    const Options& o, const subdivide::ProjectionTarget& target,
    const quadmesh::QuadMesh& unrotated, quadmesh::QuadMesh& m, PhaseTimer& timer) {
  if (o.untangle) {
    timer.start("layout untangling");
    subdivide::untangle(target, m);
  }
  timer.start("singularity rotations");
  subdivide::SingularityRotationOptions options;
  options.min_quality = o.rotation_quality;
  options.travel_depth = o.rotation_travel;
  const subdivide::SingularityRotation r = subdivide::rotate_singularities(target, m, options);
  // At one quad per cell the layout keeps the untangled, smoothed positions. Refined, it takes the
  // new edges only: refine_and_untangle then still chooses between untangling before every level
  // and only at the end, and the end wins on bunny (CC1 min scaled Jacobian 0.36 against 0.24
  // from the untangled layout).
  if (o.levels > 0) m.V = unrotated.V;
  log_info("subdivide: " + std::to_string(r.n_rotations) +
           " edge rotations: " + std::to_string(r.n_before) + " -> " + std::to_string(r.n_after) +
           " irregular vertices in the layout (" + std::to_string(r.n_travels) +
           " sequences of the longer search), " + std::to_string(r.n_sweeps) + " sweeps");
  return r;
}

/// The rotations must not cost the final mesh its usability: if `refined` (from the rotated
/// layout) has an inverted quad or a worst scaled Jacobian below `floor`, the layout without them
/// is refined too, and replaces it if it has fewer inverted quads, or as many and a worst quad
/// better by more than 0.01 (bunny at two Catmull-Clark levels: 0.000 with them, 0.154 without).
/// Returns whether it did.
bool keep_better_without_rotations(const subdivide::ProjectionTarget& target,
                                   const quadmesh::QuadMesh& unrotated,
                                   const subdivide::RefineOptions& refine, double floor,
                                   subdivide::RefinedMesh& refined) {
  const subdivide::MeshQuality with = subdivide::mesh_quality(refined.mesh);
  if (with.n_inverted == 0 && with.worst >= floor) return false;
  subdivide::RefinedMesh plain = subdivide::refine_and_untangle(target, unrotated, refine);
  const subdivide::MeshQuality without = subdivide::mesh_quality(plain.mesh);
  const bool better = without.n_inverted < with.n_inverted ||
                      (without.n_inverted == with.n_inverted && without.worst > with.worst + 0.01);
  if (!better) return false;
  log_info("subdivide: the edge rotations are dropped: worst scaled Jacobian " +
           std::to_string(with.worst) + " with them, " + std::to_string(without.worst) +
           " without");
  refined = std::move(plain);
  return true;
}

/// The cells alone in a sector wider than `degrees` at a corner (reflex_corners.hpp), logged.
std::vector<int> reflex_cells(const param::LayoutContext& ctx, double degrees) {
  std::vector<int> cells;
  for (const subdivide::ReflexCorner& r :
       subdivide::reflex_corner_cells(ctx, degrees * std::numbers::pi / 180)) {
    log_info("subdivide: cell " + std::to_string(r.cell) + " fills " +
             std::to_string(static_cast<int>(std::lround(r.angle * 180 / std::numbers::pi))) +
             " degrees at corner vertex " + std::to_string(r.vertex) + ": pillowed");
    cells.push_back(r.cell);
  }
  return cells;
}

void write_outputs(const quadmesh::QuadMesh& m, store::StateWriter& state) {
  quadmesh::write_quad_arrays(m, state);
  state.write_file("quad_obj", "quad.obj", quadmesh::quad_obj(m), "obj");
  state.write_file("quad_ply", "quad.ply", quadmesh::quad_ply(m), "ply");
  state.write_file("quad_vtu", "quad.vtu", quadmesh::quad_vtu(m), "vtu");
  state.write_file("quad_msh", "quad.msh", quadmesh::quad_msh(m), "msh");
  state.write_file("quad_inp", "quad.inp", quadmesh::quad_inp(m), "inp");
}

void run(Options o, const std::string& command) {
  PhaseTimer timer("subdivide");
  timer.start("read states");
  const store::StateReader param_state(o.in);
  if (param_state.stage() != "param-relax")
    throw InvalidInput(o.in + ": is a " + param_state.stage() + " state, expected param-relax");
  o.levels = resolve_levels(o.levels_asked, param_state);
  const auto msc = param_state.find_upstream("extract-msc");
  if (!msc) throw InvalidInput(o.in + ": no extract-msc state upstream of it");
  const param::LayoutContext ctx = param::read_layout_context(*msc);
  const int n = o.resample > 0 ? o.resample : 1;
  const std::vector<int> pillowed = reflex_cells(ctx, o.pillow_angle);
  // The parameterisation (80 MB on beetle) is sampled only between the nodes: not at all for the
  // layout itself without pillows.
  const param::CellParameterisation p = n > 1 || !pillowed.empty()
                                            ? read_parameterisation(param_state)
                                            : param::CellParameterisation{};
  const subdivide::LayoutNodes nodes = read_nodes(param_state);
  timer.start("resample");
  subdivide::SurfacePoints points;
  quadmesh::QuadMesh m = subdivide::resample_layout(ctx, p, nodes, n, &points, pillowed);
  timer.start("doublets");
  const subdivide::DoubletRemoval doublets = remove_layout_doublets(o, n, m, points);
  double projection_move = 0.0;
  subdivide::UntangleResult untangled, settled;
  subdivide::MeshQuality final_quality;
  bool untangled_between = false;
  subdivide::ChordBalance chords;
  subdivide::CurveAlignment alignment;
  subdivide::SurfacePlaces places;
  subdivide::SingularityRotation rotated;
  bool rotations_reverted = false;
  {
    const spatial::TriangleQuery surface(ctx.V, ctx.F);
    const subdivide::ProjectionTarget target = projection_target(ctx, surface);
    if (points.n_interpolated > 0) projection_move = subdivide::project_onto_input(target, m);
    std::optional<quadmesh::QuadMesh> unrotated;  // kept for the fallback below
    if (o.rotations && n == 1) {
      unrotated = m;
      rotated = rotate_layout_singularities(o, target, *unrotated, m, timer);
    }
    timer.start("catmull-clark, projection and untangling");
    const subdivide::RefineOptions refine{o.levels,        o.untangle ? 20 : 0, o.curve_align,
                                          o.chord_balance, o.chord_quality,     o.align_quality};
    subdivide::RefinedMesh refined = subdivide::refine_and_untangle(target, m, refine);
    if (rotated.n_rotations > 0) {
      timer.start("catmull-clark, projection and untangling without the rotations");
      rotations_reverted =
          keep_better_without_rotations(target, *unrotated, refine, o.rotation_quality, refined);
      if (rotations_reverted) rotated.n_after = rotated.n_before;
    }
    m = std::move(refined.mesh);
    final_quality = subdivide::mesh_quality(m);
    settled = refined.settled;
    projection_move = std::max(projection_move, refined.projection_move);
    untangled = refined.untangled;
    untangled_between = refined.untangled_between;
    chords = refined.chords;
    alignment = refined.alignment;
    // Where each final vertex lies, after every move; the layout's places are hints only (new
    // Catmull-Clark vertices have none).
    places =
        subdivide::surface_places(surface, m.V, o.levels == 0 ? points.face : Eigen::VectorXi{});
  }
  subdivide::to_input_coordinates(ctx.to_input, m);

  store::StateWriter state(o.out, "subdivide", timer, command,
                           store::Json{{"resample", n},
                                       {"levels", o.levels},
                                       {"levels_asked", o.levels_asked},
                                       {"untangle", o.untangle},
                                       {"doublet_removal", o.doublet_removal},
                                       {"singularity_rotations", o.rotations},
                                       {"rotation_quality", o.rotation_quality},
                                       {"rotation_travel", o.rotation_travel},
                                       {"pillow_angle", o.pillow_angle},
                                       {"curve_align", o.curve_align},
                                       {"chord_balance", o.chord_balance},
                                       {"chord_quality", o.chord_quality},
                                       {"align_quality", o.align_quality}});
  state.add_input_state("param", param_state);
  write_outputs(m, state);
  state.write_array("vertex_face", store::matrix_to_npy<std::int32_t>(places.face));
  state.write_array("vertex_bary", store::matrix_to_npy<double>(places.bary));
  // Lengths in input units (the normalising map is a similarity).
  const double to_input_scale = ctx.to_input.block<3, 1>(0, 0).norm();
  auto& mt = state.metrics();
  mt["n_vertices"] = m.V.rows();
  mt["n_quads"] = m.Q.rows();
  mt["n_curve_edges"] = m.curve_edges.rows();
  mt["n_corners"] = m.corners.size();
  mt["n_samples_missed"] = points.n_missed;
  mt["worst_sample_miss"] = points.worst_miss;
  mt["n_samples_interpolated"] = points.n_interpolated;
  mt["max_projection_move"] = projection_move;
  mt["max_vertex_surface_distance"] = places.max_distance * to_input_scale;
  mt["n_corners_pillowed"] = pillowed.size();
  mt["n_doublets_removed"] = doublets.n_removed;
  mt["n_curve_end_doublets_removed"] = doublets.n_curve_ends_removed;
  mt["n_doublets_kept"] = doublets.n_kept;
  mt["n_curve_doublets_opened"] = doublets.n_curve_opened;
  mt["n_doublet_edge_rotations"] = doublets.n_rotations;
  mt["n_singularity_rotations"] = rotated.n_rotations;
  mt["n_singularity_travels"] = rotated.n_travels;
  mt["n_singularities_before_rotations"] = rotated.n_before;
  mt["n_singularities_after_rotations"] = rotated.n_after;
  mt["singularity_rotations_dropped"] = rotations_reverted;
  mt["untangle_moves"] = untangled.n_moves;
  mt["min_scaled_jacobian_before_untangle"] = untangled.min_before;
  mt["min_scaled_jacobian"] = final_quality.worst;  // of the final mesh
  mt["n_inverted_before_untangle"] = untangled.n_inverted_before;
  mt["n_inverted"] = final_quality.n_inverted;
  mt["n_patches_optimised"] = untangled.n_patches;
  mt["untangle_moves_curves_held"] = settled.n_moves;
  mt["untangled_between_levels"] = untangled_between;
  mt["n_alignment_slides"] = alignment.n_moves;
  mt["curve_alignment_before_slides"] = alignment.aligned_before;
  mt["curve_alignment"] = alignment.aligned_after;
  mt["n_chord_slides"] = chords.n_moves;
  mt["curve_chord_gap_max_before_slides"] = chords.max_gap_before * to_input_scale;
  mt["curve_chord_gap_max"] = chords.max_gap_after * to_input_scale;
  state.timer().stop();
  log_info("subdivide: " + std::to_string(m.Q.rows()) + " quads, " + std::to_string(m.V.rows()) +
           " vertices, " + std::to_string(m.curve_edges.rows()) + " curve edges");
  state.commit();
}

}  // namespace

/// The option `name` for the quality floor of the slides of `slides` (a scaled Jacobian in [0, 1]).
void add_slide_quality(CLI::App& app, const std::string& name, const std::string& slides,
                       double& floor) {
  app.add_option(name, floor,
                 "A slide of " + slides +
                     " is kept only if every quad it changes keeps a scaled Jacobian of at least "
                     "min(its value before, this); 1: no quad gets worse")
      ->capture_default_str()
      ->check(cli::closed(0.0, 1.0, "scaled Jacobian"));
}

int main(int argc, char** argv) {
  CLI::App app{
      "subdivide: the final quad mesh from a param state, in the input's coordinates, as a "
      "quad state plus quad.obj, quad.ply, quad.vtu, quad.msh (Gmsh 4.1, a physical group per "
      "boundary and feature curve) and quad.inp (Abaqus S4 with NSET/ELSET per curve).",
      "subdivide"};
  Options o;
  app.add_option("--in", o.in, "Input param state (param-relax)")->required();
  app.add_option("--out", o.out, "Output quad state directory (written atomically)")->required();
  app.add_option("--resample", o.resample,
                 "Sample each cell's parameterisation on an N x N grid: N quads along each cell "
                 "side, N^2 per cell (1: one quad per cell; 0 is the same as 1)")
      ->default_str("1")
      ->check(cli::closed(0, 64, "quads per cell side"));
  app.add_option("--levels", o.levels_asked,
                 "Catmull-Clark levels after resampling (4^K quads per quad), with crease rules on "
                 "boundary and feature curves and every new vertex projected onto the input "
                 "surface (curve vertices onto their curve), 0 to 6; auto: the levels "
                 "prep-features planned the layout for (--layout-levels: 1 from 4000 quads asked "
                 "on, 2 from 16000, ...; else 0)")
      ->capture_default_str()
      ->check(CLI::Validator(
          [](std::string& v) -> std::string {
            if (v == "auto" || (v.size() == 1 && v[0] >= '0' && v[0] <= '6')) return "";
            return "'" + v + "' is out of range: must be auto or an integer in [0, 6] levels";
          },
          "auto or in [0, 6]"));
  app.add_flag("--untangle,!--no-untangle", o.untangle,
               "Move vertices of quads with scaled Jacobian below 0.3 towards the parallelogram "
               "point, projected back onto the input (curve vertices along their curve, corners "
               "fixed), keeping a move only if the worst quad around the vertex improves; then "
               "those of quads below 0.4, without taking quads further from the input surface "
               "(default on)");
  app.add_flag("--doublet-removal,!--no-doublet-removal", o.doublet_removal,
               "Before Catmull-Clark and untangling, dissolve every interior vertex of valence 2 "
               "that is not on a curve nor a corner (its two quads become one), repeatedly, and "
               "open those on a curve by rotating a neighbour's edge onto them from each side; "
               "only on the layout itself (--resample 1) (default on)");
  app.add_flag("--singularity-rotations,!--no-singularity-rotations", o.rotations,
               "After the doublets, around each irregular vertex of the layout try every sequence "
               "of at most two rotations of non-curve edges (an edge's two quads re-split along "
               "another diagonal of their hexagon; corners keep their edges) and keep the one that "
               "brings the valences nearest to regular, after smoothing the vertices around it, "
               "if its quads keep a scaled Jacobian of --rotation-quality; then the longer search "
               "of --rotation-travel; only on the layout itself (--resample 1) (default on)");
  app.add_option(
         "--rotation-travel", o.rotation_travel,
         "After the short sequences, let irregular vertices travel to a partner: from each, "
         "breadth first, sequences of up to this many rotations within five edge rings, "
         "each but the last keeping the number of irregular vertices and the last lowering "
         "it, kept on the same geometry tests and if no quad's aspect ratio grows past 3 "
         "(0: none)")
      ->capture_default_str()
      ->check(cli::closed(0, 12, "rotations"));
  app.add_option("--rotation-quality", o.rotation_quality,
                 "The scaled Jacobian every quad a kept rotation reshapes must reach (or the worst "
                 "of them before, if lower)")
      ->capture_default_str()
      ->check(cli::closed(0.0, 1.0, "scaled Jacobian"));
  app.add_option("--pillow-angle", o.pillow_angle,
                 "Where one layout cell alone fills more than this many degrees of the surface "
                 "between two curves at a corner, pillow its corner quad (an inner quad joined to "
                 "its four sides by four quads), so that two quads share the corner; 360: never")
      ->capture_default_str()
      ->check(cli::closed(90.0, 360.0, "degrees"));
  app.add_flag("--curve-align,!--no-curve-align", o.curve_align,
               "After untangling, slide the curve vertices along their curves (each within 0.4 "
               "of its curve edges) to where the most curve length lies within 1% of an edge's "
               "length from its edge, as mesh-report's feature alignment counts it: chosen per "
               "run of curve vertices by dynamic programming over the input polyline's vertices; "
               "interior neighbours may follow half-way (default on)");
  app.add_flag("--chord-balance,!--no-chord-balance", o.chord_balance,
               "After untangling, slide each curve vertex along its curve, between its two curve "
               "neighbours, to lower the larger distance from the curve to its two edges "
               "(chords), where one exceeds 3% of the edges' length, down to 1%; its interior "
               "neighbours may follow half-way (default on)");
  add_slide_quality(app, "--chord-quality", "--chord-balance", o.chord_quality);
  add_slide_quality(app, "--align-quality", "--curve-align", o.align_quality);
  add_common_options(app);
  return stage_main(app, argc, argv, [&] { run(o, command_line(argc, argv)); });
}
