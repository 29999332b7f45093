// clean_mesh: polygon soup -> validated (optionally repaired) manifold, oriented triangle mesh.
// Order: counts, polygon structure (sizes, index range), coordinates, repeated indices,
// triangulation, zero-area faces, (repair) welding, manifoldness, orientation, compaction.
// Vertex numbers in messages are the input's (0-based), face numbers the input polygon's.

#include "specquad/mesh/clean_mesh.hpp"

#include <algorithm>
#include <climits>
#include <cmath>
#include <numeric>
#include <optional>
#include <sstream>

#include <Eigen/Geometry>

#include "clean_mesh_parts.hpp"
#include "specquad/core/errors.hpp"

namespace specquad::mesh {

namespace {

using detail::Triangle;
using detail::Triangles;

std::string str(std::int64_t i) {
  return std::to_string(i);
}

std::string short_number(double x) {
  std::ostringstream s;
  s.precision(3);
  s << x;
  return s.str();
}

void check_structure(const PolygonSoup& soup, const std::string& label) {
  if (soup.points.empty()) throw InvalidInput(label + ": no vertices");
  if (soup.polygons.empty()) throw InvalidInput(label + ": no faces");
  const auto n = static_cast<std::int64_t>(soup.points.size());
  if (n >= INT_MAX) throw InvalidInput(label + ": too many vertices (" + str(n) + ")");
  for (std::size_t f = 0; f < soup.polygons.size(); ++f) {
    const auto& p = soup.polygons[f];
    if (p.size() < 3)
      throw InvalidInput(label + ": face " + str(f) + " has " + str(p.size()) +
                         (p.size() == 1 ? " vertex" : " vertices") + " (a face needs at least 3)");
    for (std::int64_t v : p)
      if (v < 0 || v >= n)
        throw InvalidInput(label + ": face " + str(f) + " refers to vertex " + str(v) +
                           ", but there are only " + str(n) + " vertices (valid indices 0.." +
                           str(n - 1) + ")");
  }
}

void check_coordinates(const PolygonSoup& soup, const std::string& label) {
  for (std::size_t v = 0; v < soup.points.size(); ++v)
    for (int c = 0; c < 3; ++c) {
      const double x = soup.points[v][c];
      if (!std::isfinite(x))
        throw InvalidInput(label + ": vertex " + str(v) + " has a non-finite coordinate (" +
                           (std::isnan(x) ? "nan"
                            : x > 0       ? "inf"
                                          : "-inf") +
                           ")");
    }
}

/// A vertex that occurs twice in the polygon, if any.
std::optional<std::int64_t> repeated_vertex(const std::vector<std::int64_t>& p) {
  std::vector<std::int64_t> sorted = p;
  std::sort(sorted.begin(), sorted.end());
  const auto it = std::adjacent_find(sorted.begin(), sorted.end());
  if (it == sorted.end()) return std::nullopt;
  return *it;
}

/// Triangles of all polygons; polygons with a repeated vertex are errors, or dropped with repair.
Triangles triangulate(const PolygonSoup& soup, bool repair, const std::string& label,
                      CleanMeshReport& report) {
  Triangles out;
  out.tri.reserve(soup.polygons.size());
  for (std::size_t f = 0; f < soup.polygons.size(); ++f) {
    const auto& p = soup.polygons[f];
    if (const auto v = repeated_vertex(p)) {
      if (!repair)
        throw InvalidInput(label + ": face " + str(f) + " repeats vertex " + str(*v) +
                           " (a degenerate face; repair drops it)");
      ++report.dropped_degenerate_faces;
      continue;
    }
    if (p.size() == 3) {
      out.tri.push_back({int(p[0]), int(p[1]), int(p[2])});
      out.source.push_back(int(f));
      continue;
    }
    std::vector<Eigen::Vector3d> corners;
    for (std::int64_t v : p) corners.push_back(soup.points[v]);
    for (const Triangle& t : detail::triangulate_polygon(corners)) {
      out.tri.push_back({int(p[t[0]]), int(p[t[1]]), int(p[t[2]])});
      out.source.push_back(int(f));
      ++report.triangles_from_polygons;
    }
    ++report.triangulated_polygons;
  }
  return out;
}

/// Zero-area triangles (area <= relative * squared bounding-box diagonal of the referenced
/// vertices) are errors, or dropped with repair.
void handle_zero_area(const PolygonSoup& soup, const CleanMeshOptions& options,
                      const std::string& label, Triangles& faces, CleanMeshReport& report) {
  if (faces.tri.empty()) return;
  Eigen::Vector3d lo = soup.points[faces.tri[0][0]], hi = lo;
  for (const Triangle& t : faces.tri)
    for (int v : t) lo = lo.cwiseMin(soup.points[v]), hi = hi.cwiseMax(soup.points[v]);
  const double limit = options.zero_area_relative * (hi - lo).squaredNorm();
  Triangles kept;
  for (std::size_t i = 0; i < faces.tri.size(); ++i) {
    const Triangle& t = faces.tri[i];
    const Eigen::Vector3d& a = soup.points[t[0]];
    const double area = 0.5 * (soup.points[t[1]] - a).cross(soup.points[t[2]] - a).norm();
    if (area > limit) {
      kept.tri.push_back(t);
      kept.source.push_back(faces.source[i]);
      continue;
    }
    if (!options.repair) {
      const int f = faces.source[i];
      const std::size_t k = soup.polygons[f].size();
      const std::string what = k == 3 ? " has zero area (" + short_number(area)
                                      : " (a polygon of " + str(k) +
                                            " vertices) contains a zero-area triangle (" +
                                            short_number(area);
      throw InvalidInput(label + ": face " + str(f) + what + ", at most " +
                         short_number(options.zero_area_relative) +
                         " x the squared bounding-box diagonal; repair drops it)");
    }
    ++report.dropped_degenerate_faces;
  }
  faces = std::move(kept);
}

std::string face_list(const std::vector<int>& faces, const Triangles& t) {
  std::string s;
  for (std::size_t i = 0; i < faces.size(); ++i) s += (i ? ", " : "") + str(t.source[faces[i]]);
  return s;
}

void check_manifold(const Triangles& faces, int n, const std::string& label) {
  const detail::ManifoldDefects d = detail::find_manifold_defects(faces.tri, n);
  if (!d.edges.empty()) {
    const detail::NonManifoldEdge& e = d.edges.front();
    throw TopologyError(label + ": non-manifold edge between vertices " + str(e.a) + " and " +
                        str(e.b) + ": shared by " + str(e.faces.size()) + " faces (" +
                        face_list(e.faces, faces) + ")");
  }
  if (!d.vertices.empty()) {
    const detail::NonManifoldVertex& v = d.vertices.front();
    throw TopologyError(label + ": non-manifold vertex " + str(v.vertex) + ": its faces form " +
                        str(v.fans) + " separate fans (surfaces touching at a single point)");
  }
}

TopologyError not_orientable(const Triangles& faces, const detail::Orientation& o,
                             const std::string& label) {
  return TopologyError(label + ": the surface is not orientable (like a Moebius strip): the " +
                       "faces connected to face " + str(faces.source[o.stuck_face]) +
                       " admit no consistent orientation");
}

void orient(Triangles& faces, bool repair, const std::string& label, CleanMeshReport& report) {
  if (!repair) {
    const auto c = detail::find_orientation_conflict(faces.tri);
    if (!c) return;
    const detail::Orientation o = detail::orient_consistently(faces.tri);
    if (!o.orientable) throw not_orientable(faces, o, label);  // --repair cannot help
    throw TopologyError(label + ": inconsistent orientation: faces " +
                        str(faces.source[c->face_a]) + " and " + str(faces.source[c->face_b]) +
                        " both traverse the edge from vertex " + str(c->from) + " to vertex " +
                        str(c->to) + " in the same direction (repair reorients)");
  }
  const detail::Orientation o = detail::orient_consistently(faces.tri);
  if (!o.orientable) throw not_orientable(faces, o, label);
  for (std::size_t f = 0; f < faces.tri.size(); ++f)
    if (o.flip[f]) std::swap(faces.tri[f][1], faces.tri[f][2]);
  report.flipped_faces = o.flipped;
}

/// Drops unreferenced vertices, renumbers, and fills V, F and the vertex maps.
void compact(const PolygonSoup& soup, const Triangles& faces, const std::vector<int>& rep,
             CleanMesh& mesh) {
  const int n = static_cast<int>(soup.points.size());
  std::vector<char> used(n, 0);
  for (const Triangle& t : faces.tri)
    for (int v : t) used[v] = 1;
  std::vector<int> new_index(n, -1);
  std::vector<int> kept;
  for (int v = 0; v < n; ++v)
    if (used[v]) new_index[v] = static_cast<int>(kept.size()), kept.push_back(v);
  mesh.V.resize(static_cast<Eigen::Index>(kept.size()), 3);
  mesh.input_vertex.resize(static_cast<Eigen::Index>(kept.size()));
  for (std::size_t i = 0; i < kept.size(); ++i) {
    mesh.V.row(i) = soup.points[kept[i]].transpose();
    mesh.input_vertex(i) = kept[i];
  }
  mesh.vertex_of_input.resize(n);
  for (int v = 0; v < n; ++v) {
    mesh.vertex_of_input(v) = new_index[rep[v]];
    if (new_index[rep[v]] < 0)
      ++mesh.report.dropped_unreferenced_vertices;
    else if (rep[v] != v)
      ++mesh.report.merged_coincident_vertices;
  }
  mesh.F.resize(static_cast<Eigen::Index>(faces.tri.size()), 3);
  for (std::size_t f = 0; f < faces.tri.size(); ++f)
    for (int k = 0; k < 3; ++k) mesh.F(f, k) = new_index[faces.tri[f][k]];
}

void describe_changes(CleanMeshReport& r) {
  auto add = [&](std::int64_t count, const std::string& what) {
    if (count > 0) r.changes.push_back(what);
  };
  add(r.dropped_unreferenced_vertices,
      "dropped " + str(r.dropped_unreferenced_vertices) + " unreferenced vertices");
  add(r.merged_coincident_vertices,
      "merged " + str(r.merged_coincident_vertices) + " coincident vertices");
  add(r.dropped_degenerate_faces, "dropped " + str(r.dropped_degenerate_faces) +
                                      " degenerate faces (repeated vertex or zero area)");
  add(r.dropped_duplicate_faces, "dropped " + str(r.dropped_duplicate_faces) + " duplicate faces");
  add(r.flipped_faces, "flipped " + str(r.flipped_faces) + " faces to orient consistently");
  add(r.triangulated_polygons, "triangulated " + str(r.triangulated_polygons) + " polygons into " +
                                   str(r.triangles_from_polygons) + " triangles");
  if (r.dropped_unreferenced_vertices > 0)
    r.warnings.insert(r.warnings.begin(),
                      "dropped " + str(r.dropped_unreferenced_vertices) + " unreferenced vertices");
}

}  // namespace

CleanMesh clean_mesh(const PolygonSoup& soup, const CleanMeshOptions& options,
                     const std::string& label) {
  CleanMesh mesh;
  CleanMeshReport& report = mesh.report;
  report.input_vertices = static_cast<std::int64_t>(soup.points.size());
  report.input_polygons = static_cast<std::int64_t>(soup.polygons.size());
  check_structure(soup, label);
  check_coordinates(soup, label);
  Triangles faces = triangulate(soup, options.repair, label, report);
  handle_zero_area(soup, options, label, faces, report);

  const int n = static_cast<int>(soup.points.size());
  std::vector<int> rep(n);
  std::iota(rep.begin(), rep.end(), 0);
  if (options.repair) {
    detail::Weld weld = detail::weld_coincident_vertices(soup.points, faces);
    faces = std::move(weld.faces);
    rep = std::move(weld.representative);
    report.dropped_degenerate_faces += weld.degenerate_faces;
    report.dropped_duplicate_faces += weld.duplicate_faces;
    report.warnings = std::move(weld.warnings);
  }
  if (faces.tri.empty())
    throw InvalidInput(label + ": no faces left after dropping " +
                       str(report.dropped_degenerate_faces) + " degenerate faces");
  check_manifold(faces, n, label);
  orient(faces, options.repair, label, report);
  compact(soup, faces, rep, mesh);
  describe_changes(report);
  return mesh;
}

}  // namespace specquad::mesh
