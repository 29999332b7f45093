#include "specquad/prep/prepare_surface.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <optional>
#include <sstream>

#include "specquad/core/errors.hpp"
#include "specquad/core/log.hpp"
#include "specquad/features/isotropic_remesh.hpp"
#include "specquad/mesh/edge_topology.hpp"
#include "specquad/prep/small_parts.hpp"

namespace specquad::prep {
namespace {

std::string number(double x) {
  std::ostringstream s;
  s << x;
  return s.str();
}

void start(PhaseTimer* timer, const std::string& phase) {
  if (timer) timer->start(phase);
}

/// User feature pairs from input numbering to clean-mesh numbering.
std::vector<std::array<int, 2>> map_user_edges(const std::vector<std::array<int, 2>>& edges,
                                               const Eigen::VectorXi& vertex_of_input) {
  std::vector<std::array<int, 2>> out;
  out.reserve(edges.size());
  for (const auto& [i, j] : edges) {
    for (int v : {i, j})
      if (v < 0 || v >= vertex_of_input.size() || vertex_of_input(v) < 0)
        throw InvalidInput("--features: input vertex " + std::to_string(v) +
                           " is not a vertex of the cleaned mesh (unreferenced or out of range)");
    out.push_back({vertex_of_input(i), vertex_of_input(j)});
  }
  return out;
}

double mesh_area(const Eigen::MatrixXd& V, const Eigen::MatrixXi& F) {
  return mesh::face_areas(V, F).sum();
}

double bounding_box_diagonal(const Eigen::MatrixXd& V) {
  return V.rows() ? (V.colwise().maxCoeff() - V.colwise().minCoeff()).norm() : 0.0;
}

/// lambda from the options, or from a target quad count (given or default).
void choose_lambda(const PrepOptions& o, int n_input_faces, PreparedSurface& s) {
  s.density_integral = features::density_integral(s.V, s.F, s.r);
  if (o.lambda) {
    s.lambda = *o.lambda;
    s.lambda_source = "lambda";
    s.target_quads = -s.lambda * s.density_integral / (std::numbers::pi * std::numbers::pi);
    return;
  }
  s.target_quads = o.target_quads ? *o.target_quads
                                  : default_target_quads(n_input_faces, mesh_area(s.V, s.F),
                                                         bounding_box_diagonal(s.V));
  s.lambda_source = o.target_quads ? "target-quads" : "default";
  s.lambda = features::lambda_for_target_quads(s.target_quads, s.V, s.F, s.r);
}

/// Density and lambda from the current curves (the density may depend on them: featuredist).
void density_and_lambda(const PrepOptions& o, int n_input_faces, PreparedSurface& s) {
  const features::DensitySpec spec = features::parse_density_spec(o.density);
  s.r = features::evaluate_density(spec, s.V, s.F, s.features, s.input_vertex, s.n_input_vertices);
  s.density_scale = features::scale_to_unit_min(s.r);
  choose_lambda(o, n_input_faces, s);
}

/// Takes a pruned feature graph if anything went: adds the report to `total`, then recomputes
/// density and lambda from the new curves.
void adopt_pruned(features::FeatureGraph pruned, const features::PruneReport& report,
                  features::PruneReport& total, const PrepOptions& o, int n_input_faces,
                  PreparedSurface& s) {
  if (report.n_curves_removed == 0) return;
  total.n_curves_removed += report.n_curves_removed;
  total.n_edges_removed += report.n_edges_removed;
  total.length_removed += report.length_removed;
  s.features = std::move(pruned);
  density_and_lambda(o, n_input_faces, s);
}

/// `quads` local quad edges pi/sqrt(-lambda r) at every vertex.
Eigen::VectorXd local_quad_edges(double quads, const PreparedSurface& s) {
  return quads * std::numbers::pi / (-s.lambda * s.r.array()).sqrt();
}

/// Drops feature curves shorter than --min-feature-quads local quad edges (prune_features.hpp),
/// then recomputes density and lambda if anything went.
/// After thin_corners, a second call sees the merged curves (a loop that lost its corners can be
/// too short); the reports add up.
void prune_short_features(const PrepOptions& o, const std::vector<std::array<int, 2>>& user_edges,
                          int n_input_faces, PreparedSurface& s) {
  if (!(o.min_feature_quads > 0)) return;
  features::PruneReport report;
  features::FeatureGraph pruned =
      features::prune_short_features(s.V, s.F, s.features, local_quad_edges(o.min_feature_quads, s),
                                     user_edges, o.corner_angle, &report, s.corner_report.removed);
  adopt_pruned(std::move(pruned), report, s.prune_report, o, n_input_faces, s);
}

/// Drops feature curves closer than --min-feature-separation local quad edges to other curves
/// along their whole length (prune_features.hpp), then recomputes density and lambda if any went.
void prune_close_features(const PrepOptions& o, const std::vector<std::array<int, 2>>& user_edges,
                          int n_input_faces, PreparedSurface& s) {
  if (!(o.min_feature_separation > 0)) return;
  features::PruneReport report;
  features::FeatureGraph pruned = features::prune_close_features(
      s.V, s.F, s.features, local_quad_edges(o.min_feature_separation, s), user_edges,
      o.corner_angle, &report, s.corner_report.removed);
  adopt_pruned(std::move(pruned), report, s.close_report, o, n_input_faces, s);
}

/// Drops feature curves that close regions smaller than --min-region-quads local quad areas
/// (prune_features.hpp), then recomputes density and lambda if any went.
void prune_small_regions(const PrepOptions& o, const std::vector<std::array<int, 2>>& user_edges,
                         int n_input_faces, PreparedSurface& s) {
  if (!(o.min_region_quads > 0)) return;
  features::PruneReport report;
  const Eigen::VectorXd quad_area = o.min_region_quads * local_quad_edges(1.0, s).array().square();
  features::FeatureGraph pruned =
      features::prune_small_regions(s.V, s.F, s.features, quad_area, user_edges, o.corner_angle,
                                    &report, s.corner_report.removed);
  adopt_pruned(std::move(pruned), report, s.region_report, o, n_input_faces, s);
}

/// Those of `parts` too small for the element size (small_parts.hpp).
std::vector<MeshPart> too_small(const std::vector<MeshPart>& parts) {
  std::vector<MeshPart> small;
  for (const MeshPart& part : parts)
    if (part.quads < fewest_quads(part)) small.push_back(part);
  return small;
}

/// "part 2 of 3 (4 vertices, 4 triangles, closed, 0.0012% of the area) would get 0.031 quads,
/// fewer than the 6 a closed part needs".
std::string describe(const MeshPart& part, std::size_t n_parts) {
  const auto two_digits = [](double x) {
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%.2g", x);
    return std::string(buffer);
  };
  std::ostringstream out;
  out << "part " << part.index + 1 << " of " << n_parts << " (" << part.n_vertices << " vertices, "
      << part.n_faces << (part.n_faces == 1 ? " triangle, " : " triangles, ")
      << (part.closed ? "closed" : "open") << ", " << two_digits(100.0 * part.area_fraction)
      << "% of the area) would get " << two_digits(part.quads) << " quads, fewer than the "
      << fewest_quads(part) << (part.closed ? " a closed" : " an open") << " part needs";
  return out.str();
}

/// The soup without the polygons of `parts` (vertex indices of `clean`); their points stay,
/// unreferenced, so the input's vertex numbering is kept.
mesh::PolygonSoup without_parts(const mesh::PolygonSoup& soup, const mesh::CleanMesh& clean,
                                const std::vector<MeshPart>& parts) {
  std::vector<char> dropped(static_cast<std::size_t>(clean.V.rows()), 0);
  for (const MeshPart& part : parts)
    for (int v : part.vertices) dropped[v] = 1;
  mesh::PolygonSoup out;
  out.points = soup.points;
  for (const auto& polygon : soup.polygons) {
    const int v = clean.vertex_of_input[polygon.front()];
    if (v < 0 || !dropped[v]) out.polygons.push_back(polygon);
  }
  return out;
}

/// How many vertices of V share their position exactly with a vertex of another of `parts`
/// (the parts touch there without being joined).
int vertices_joining_parts(const Eigen::MatrixXd& V, const std::vector<MeshPart>& parts) {
  std::vector<std::pair<std::array<double, 3>, int>> points;  // position, part
  for (const MeshPart& part : parts)
    for (int v : part.vertices) points.push_back({{V(v, 0), V(v, 1), V(v, 2)}, part.index});
  std::sort(points.begin(), points.end());
  int n = 0;
  for (std::size_t i = 1; i < points.size(); ++i)
    n += points[i].first == points[i - 1].first && points[i].second != points[i - 1].second;
  return n;
}

/// Without --repair, throws InvalidInput if parts touch at coincident vertices: an unwelded
/// triangle soup (each triangle its own part), not an assembly.
void refuse_unwelded(const Eigen::MatrixXd& V, const std::vector<MeshPart>& parts,
                     const PrepOptions& o, const std::string& label) {
  if (o.repair || parts.size() < 2) return;
  const int joining = vertices_joining_parts(V, parts);
  if (joining == 0) return;
  throw InvalidInput(label + ": the mesh falls into " + std::to_string(parts.size()) +
                     " parts that touch at " + std::to_string(joining) +
                     " coincident vertices: its triangles are not joined (an unwelded triangle "
                     "soup, as some exporters write); --repair merges them");
}

PreparedSurface prepare_features(const mesh::PolygonSoup& soup, const std::string& label,
                                 const std::vector<std::array<int, 2>>& user_edges,
                                 const PrepOptions& o, PhaseTimer* timer);

/// If parts of s are too small for its element size: without --repair (or if every part is),
/// throws InvalidInput naming the first; with it, prepares the soup again without them, so that
/// lambda, the density and the normalisation follow the parts that stay, and returns that with
/// the drop in its clean report. Returns nothing if no part is too small.
std::optional<PreparedSurface> without_small_parts(
    const mesh::PolygonSoup& soup, const mesh::CleanMesh& clean, const std::string& label,
    const std::vector<std::array<int, 2>>& user_edges, const PrepOptions& o, PhaseTimer* timer,
    const PreparedSurface& s) {
  const std::vector<MeshPart> parts = mesh_parts(s.V, s.F, s.r, s.lambda);
  refuse_unwelded(s.V, parts, o, label);
  const std::vector<MeshPart> small = too_small(parts);
  if (small.empty()) return std::nullopt;
  const std::size_t n_parts = parts.size();
  if (!o.repair || small.size() == n_parts)
    throw InvalidInput(label + ": " + describe(small.front(), n_parts) +
                       (small.size() > 1 ? " (and " + std::to_string(small.size() - 1) + " more)"
                                         : std::string()) +
                       ": ask for more quads (--target-quads, QUADS), remove it" +
                       (small.size() < n_parts ? ", or --repair to drop such parts" : ""));
  int n_faces = 0;
  for (const MeshPart& part : small) n_faces += part.n_faces;
  PreparedSurface again =
      prepare_features(without_parts(soup, clean, small), label, user_edges, o, timer);
  again.n_input_vertices = s.n_input_vertices;
  again.clean_report.input_polygons = s.clean_report.input_polygons;
  again.clean_report.dropped_small_parts += static_cast<std::int64_t>(small.size());
  again.clean_report.changes.insert(
      again.clean_report.changes.begin(),
      "dropped " + std::to_string(small.size()) + " of " + std::to_string(n_parts) +
          " connected parts too small for the element size (" + std::to_string(n_faces) +
          " triangles; the first: " + describe(small.front(), n_parts) + ")");
  return again;
}

/// Drops angle corners the element size cannot resolve (thin_corners.hpp); the window is
/// --corner-window local quad edges.
void thin_corners(const PrepOptions& o, PreparedSurface& s) {
  if (!(o.corner_window > 0)) return;
  const Eigen::VectorXd window = local_quad_edges(o.corner_window, s);
  s.features =
      features::thin_corners(s.V, s.F, s.features, window, o.corner_angle, &s.corner_report);
}

/// Whether --refine asks for isotropic remeshing before the bisection.
bool wants_remeshing(const PrepOptions& o, const PreparedSurface& s) {
  if (o.refine == "remesh") return true;
  return o.refine == "auto" && s.sliver_area_fraction > kSliverAreaFraction;
}

/// Remeshes s isotropically (isotropic_remesh.hpp) at kRemeshEdgeFraction of the bisection
/// threshold at the smallest density, keeping its curves and corners.
void remesh(const PrepOptions& o, PreparedSurface& s) {
  features::RemeshOptions ro;
  ro.target_edge_length =
      kRemeshEdgeFraction * features::max_edge_length(s.lambda, s.r.minCoeff(), o.refine_mu);
  ro.max_vertices = o.max_vertices;
  features::RemeshResult rr = features::remesh_isotropic(s.V, s.F, s.r, s.features, ro);
  Eigen::VectorXi input_vertex(rr.old_vertex.size());
  for (Eigen::Index v = 0; v < input_vertex.size(); ++v)
    input_vertex(v) = rr.old_vertex(v) >= 0 ? s.input_vertex(rr.old_vertex(v)) : -1;
  s.V = std::move(rr.V);
  s.F = std::move(rr.F);
  s.r = std::move(rr.r);
  s.input_vertex = std::move(input_vertex);
  s.features = features::build_feature_graph(s.V, s.F, rr.curve_edges, rr.edge_kind, rr.corners,
                                             features::kNoAngleCorners);
  s.n_remesh_vertices = static_cast<int>(s.V.rows());
}

/// Bisects edges longer than the threshold (refine.hpp).
void bisect(const PrepOptions& o, PreparedSurface& s) {
  features::RefineOptions ro;
  ro.mu = o.refine_mu;
  ro.max_vertices = o.max_vertices;
  features::RefineResult rr =
      features::refine_for_wavelength(s.V, s.F, s.r, s.features, s.lambda, ro);
  s.n_refine_splits = rr.n_splits;
  s.n_refine_flips = rr.n_flips;
  if (rr.n_splits == 0) return;
  const Eigen::Index n_old = s.V.rows();
  s.V = std::move(rr.V);
  s.F = std::move(rr.F);
  s.r = std::move(rr.r);
  Eigen::VectorXi input_vertex = Eigen::VectorXi::Constant(s.V.rows(), -1);
  input_vertex.head(n_old) = s.input_vertex;
  s.input_vertex = std::move(input_vertex);
  // Old corners stay corners and nothing else becomes one: new vertices sit at the midpoints of
  // straight curve edges, and the old vertices' corners were decided before (thin_corners).
  const features::FeatureGraph old = std::move(s.features);
  s.features = features::build_feature_graph(s.V, s.F, rr.curve_edges, rr.edge_kind, old.corners,
                                             features::kNoAngleCorners);
}

void refine(const PrepOptions& o, PreparedSurface& s) {
  s.refined_from_vertices = static_cast<int>(s.V.rows());
  s.refined_from_faces = static_cast<int>(s.F.rows());
  s.min_angle_before_deg = mesh::min_triangle_angle_deg(s.V, s.F);
  s.sliver_area_fraction = features::sliver_area_fraction(s.V, s.F, kSliverAngleDeg);
  if (o.refine != "none") {
    const bool remeshed = wants_remeshing(o, s);
    if (remeshed) remesh(o, s);
    bisect(o, s);
    s.refine_method = remeshed ? "remeshing and bisection" : "bisection";
  }
  s.min_angle_deg = mesh::min_triangle_angle_deg(s.V, s.F);
}

}  // namespace

void validate(const PrepOptions& o) {
  if (o.lambda && o.target_quads)
    throw InvalidInput("--lambda and --target-quads are alternatives: give one of them");
  if (o.lambda && !(*o.lambda < 0.0 && std::isfinite(*o.lambda)))
    throw InvalidInput("--lambda " + number(*o.lambda) + ": must be negative (e.g. -2000)");
  if (o.target_quads && !(*o.target_quads >= 1.0 && std::isfinite(*o.target_quads)))
    throw InvalidInput("--target-quads " + number(*o.target_quads) + ": must be at least 1");
  if (!(o.feature_angle >= 0.0 && o.feature_angle < 180.0))
    throw InvalidInput("--feature-angle " + number(o.feature_angle) +
                       ": must be in [0, 180) degrees (0 disables)");
  if (!(o.corner_angle > 0.0 && o.corner_angle < 180.0))
    throw InvalidInput("--corner-angle " + number(o.corner_angle) +
                       ": must be in (0, 180) degrees");
  if (!(o.min_fragment_length >= 0.0 && std::isfinite(o.min_fragment_length)))
    throw InvalidInput("--min-fragment-length " + number(o.min_fragment_length) +
                       ": must be >= 0 (normalised units)");
  if (!(o.min_feature_quads >= 0.0 && o.min_feature_quads <= 100.0))
    throw InvalidInput("--min-feature-quads " + number(o.min_feature_quads) +
                       ": must be in [0, 100] quad edges (0 keeps every curve)");
  if (!(o.min_feature_separation >= 0.0 && o.min_feature_separation <= 10.0))
    throw InvalidInput("--min-feature-separation " + number(o.min_feature_separation) +
                       ": must be in [0, 10] quad edges (0 keeps every curve)");
  if (!(o.min_region_quads >= 0.0 && o.min_region_quads <= 100.0))
    throw InvalidInput("--min-region-quads " + number(o.min_region_quads) +
                       ": must be in [0, 100] quad areas (0 keeps every curve)");
  if (!(o.corner_window >= 0.0 && o.corner_window <= 10.0))
    throw InvalidInput("--corner-window " + number(o.corner_window) +
                       ": must be in [0, 10] quad edges (0 keeps every angle corner)");
  if (o.refine != "auto" && o.refine != "bisect" && o.refine != "remesh" && o.refine != "none")
    throw InvalidInput("--refine '" + o.refine + "': must be auto, bisect, remesh or none");
  if (!(o.refine_mu > 0.0 && o.refine_mu <= 10.0))
    throw InvalidInput("--refine-mu " + number(o.refine_mu) + ": must be in (0, 10]");
  if (o.max_vertices < 3) throw InvalidInput("--max-vertices must be at least 3");
  if (o.layout_levels != "auto" && o.layout_levels != "0")
    throw InvalidInput("--layout-levels '" + o.layout_levels + "': must be auto or 0");
  features::parse_density_spec(o.density);  // throws on a bad spec
}

double default_target_quads(int n_input_faces, double area, double diagonal) {
  const double by_faces = n_input_faces / 25.0;
  const double edge = diagonal / kDefaultDiagonalQuadEdges;
  const double by_size = edge > 0.0 ? area / (edge * edge) : 0.0;
  return std::clamp(std::round(std::max(by_faces, by_size)), 50.0, 50000.0);
}

namespace {

/// Everything before the refinement: the cleaned mesh, its curves and corners after pruning and
/// seams, the density and lambda.
PreparedSurface prepare_features(const mesh::PolygonSoup& soup, const std::string& label,
                                 const std::vector<std::array<int, 2>>& user_edges,
                                 const PrepOptions& o, PhaseTimer* timer) {
  PreparedSurface s;
  s.n_input_vertices = static_cast<int>(soup.points.size());

  start(timer, "validate mesh");
  mesh::CleanMeshOptions co;
  co.repair = o.repair;
  mesh::CleanMesh clean = mesh::clean_mesh(soup, co, label);
  s.clean_report = clean.report;
  s.transform = mesh::fit_unit_box(clean.V);
  s.V = mesh::normalise(s.transform, clean.V);
  s.F = clean.F;
  s.input_vertex = clean.input_vertex;

  start(timer, "feature curves");
  features::FeatureOptions fo;
  fo.feature_angle_deg = o.feature_angle;
  fo.corner_angle_deg = o.corner_angle;
  fo.min_fragment_length = o.min_fragment_length;
  fo.user_edges = map_user_edges(user_edges, clean.vertex_of_input);
  s.features = features::detect_features(s.V, s.F, fo, &s.feature_report);

  start(timer, "density");
  density_and_lambda(o, static_cast<int>(clean.F.rows()), s);
  if (std::optional<PreparedSurface> rest =
          without_small_parts(soup, clean, label, user_edges, o, timer, s))
    return std::move(*rest);
  start(timer, "short features");
  prune_small_regions(o, fo.user_edges, static_cast<int>(clean.F.rows()), s);
  prune_close_features(o, fo.user_edges, static_cast<int>(clean.F.rows()), s);
  prune_short_features(o, fo.user_edges, static_cast<int>(clean.F.rows()), s);
  start(timer, "corners");
  thin_corners(o, s);
  prune_short_features(o, fo.user_edges, static_cast<int>(clean.F.rows()), s);
  // Tubes first: a tube's seam puts a corner on the rim it shares with a disk (a boss's top).
  if (o.tube_seams) s.features = features::add_tube_seams(s.V, s.F, s.features, &s.n_tube_seams);
  if (o.disk_seams) s.features = features::add_disk_seams(s.V, s.F, s.features, &s.n_disk_seams);
  s.requested_quads = s.target_quads;
  return s;
}

/// Whether two preparations of the same soup kept the same curves, corners and parts.
bool same_features(const PreparedSurface& a, const PreparedSurface& b) {
  return a.V.rows() == b.V.rows() && a.features.curve_edges == b.features.curve_edges &&
         a.features.corners == b.features.corners &&
         a.clean_report.dropped_small_parts == b.clean_report.dropped_small_parts;
}

/// s prepared for 1/4^K of its quads, to be refined by K Catmull-Clark levels, if --layout-levels
/// auto asks for that (a quad count, not --lambda): the most levels that leave the layout at
/// least kLayoutLevelMinQuads / 4 quads and whose coarser element size drops no curve, corner or
/// part; nothing if there are none.
std::optional<PreparedSurface> with_layout_levels(const mesh::PolygonSoup& soup,
                                                  const std::string& label,
                                                  const std::vector<std::array<int, 2>>& user_edges,
                                                  const PrepOptions& o, const PreparedSurface& s) {
  if (o.layout_levels != "auto" || o.lambda) return std::nullopt;
  int most = 0;
  while (s.target_quads / std::pow(4.0, most + 1) >= kLayoutLevelMinQuads / 4.0) ++most;
  for (int levels = most; levels >= 1; --levels) {
    PrepOptions coarse = o;
    coarse.target_quads = s.target_quads / std::pow(4.0, levels);
    std::optional<PreparedSurface> c;
    try {
      c = prepare_features(soup, label, user_edges, coarse, nullptr);
    } catch (const InvalidInput&) {  // a part too small for the coarser elements
      continue;
    }
    if (!same_features(*c, s)) continue;
    c->lambda_source = s.lambda_source;
    c->requested_quads = s.target_quads;
    c->layout_levels = levels;
    return c;
  }
  return std::nullopt;
}

}  // namespace

PreparedSurface prepare_surface(const mesh::PolygonSoup& soup, const std::string& label,
                                const std::vector<std::array<int, 2>>& user_edges,
                                const PrepOptions& o, PhaseTimer* timer) {
  validate(o);
  PreparedSurface s = prepare_features(soup, label, user_edges, o, timer);
  start(timer, "layout levels");
  if (std::optional<PreparedSurface> c = with_layout_levels(soup, label, user_edges, o, s))
    s = std::move(*c);
  start(timer, "refine");
  refine(o, s);
  if (timer) timer->stop();
  return s;
}

}  // namespace specquad::prep
