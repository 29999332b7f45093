// Longest-edge bisection (Rivara) of the edges that are too long for the target wavelength
// (refine.hpp). Edges are processed longest first from a max-heap; an edge that is not the
// longest edge of an adjacent triangle first has that triangle's longest edge split (LEPP), so
// every triangle is always bisected through its longest edge and angles stay bounded below.

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <queue>
#include <sstream>
#include <string>
#include <tuple>
#include <unordered_map>
#include <vector>

#include <Eigen/Geometry>

#include "specquad/core/errors.hpp"
#include "specquad/features/delaunay_flips.hpp"
#include "specquad/features/refine.hpp"

namespace specquad::features {

double max_edge_length(double lambda, double r, double mu) {
  return mu * std::numbers::pi / std::sqrt(-lambda * r);
}

namespace {

std::uint64_t edge_key(int a, int b) {
  if (a > b) std::swap(a, b);
  return (static_cast<std::uint64_t>(a) << 32) | static_cast<std::uint32_t>(b);
}

/// An undirected edge of the mutable mesh: its (up to two) faces and its curve kind.
struct EdgeInfo {
  std::array<int, 2> face{-1, -1};
  int curve = -1;  ///< -1: not a curve edge; else a CurveKind value
};

/// A heap entry; edges are totally ordered by (length, then smaller (a, b) first).
struct EdgeEntry {
  double length;
  int a, b;  // a < b
};

/// True if x comes before y in processing order (x is "longer").
bool longer(const EdgeEntry& x, const EdgeEntry& y) {
  if (x.length != y.length) return x.length > y.length;
  return std::tie(x.a, x.b) < std::tie(y.a, y.b);
}

struct HeapOrder {
  bool operator()(const EdgeEntry& x, const EdgeEntry& y) const { return longer(y, x); }
};

/// A triangle mesh that supports edge bisection. Hash-map iteration order never reaches the
/// results: edges are found by key and the outputs are sorted.
class BisectionMesh {
 public:
  BisectionMesh(const Eigen::MatrixXd& V, const Eigen::MatrixXi& F, const Eigen::VectorXd& r) {
    for (int v = 0; v < V.rows(); ++v) {
      points_.emplace_back(V.row(v));
      r_.push_back(r(v));
      parent_.push_back({-1, -1});
    }
    edges_.reserve(static_cast<std::size_t>(F.rows()) * 3);
    for (int f = 0; f < F.rows(); ++f) {
      faces_.push_back({F(f, 0), F(f, 1), F(f, 2)});
      for (int k = 0; k < 3; ++k) attach(F(f, k), F(f, (k + 1) % 3), f);
    }
  }

  bool has_edge(int a, int b) const { return edges_.count(edge_key(a, b)) > 0; }
  EdgeEntry entry(int a, int b) const {
    if (a > b) std::swap(a, b);
    return {(points_[a] - points_[b]).norm(), a, b};
  }
  double edge_density(int a, int b) const { return 0.5 * (r_[a] + r_[b]); }
  std::size_t n_vertices() const { return points_.size(); }
  std::size_t n_edges() const { return edges_.size(); }
  std::size_t n_faces() const { return faces_.size(); }
  const std::array<int, 3>& face(int f) const { return faces_[f]; }
  const Eigen::Vector3d& point(int v) const { return points_[v]; }
  double density(int v) const { return r_[v]; }

  void mark_curve(int a, int b, CurveKind kind) {
    auto it = edges_.find(edge_key(a, b));
    if (it == edges_.end())
      throw InvalidInput("refinement: curve edge (" + std::to_string(a) + ", " + std::to_string(b) +
                         ") is not an edge of the mesh");
    it->second.curve = static_cast<int>(kind);
  }

  /// Faces adjacent to edge (a, b), -1 for none.
  std::array<int, 2> faces_of(int a, int b) const { return edges_.at(edge_key(a, b)).face; }

  /// The longest edge of face f in processing order.
  EdgeEntry longest_edge(int f) const {
    const auto& t = faces_[f];
    EdgeEntry best = entry(t[0], t[1]);
    for (int k = 1; k < 3; ++k) {
      const EdgeEntry e = entry(t[k], t[(k + 1) % 3]);
      if (longer(e, best)) best = e;
    }
    return best;
  }

  /// Splits edge (a, b) at its midpoint; appends the new edges to `created`.
  void split(int a, int b, std::vector<EdgeEntry>& created) {
    const auto it = edges_.find(edge_key(a, b));
    const EdgeInfo info = it->second;
    edges_.erase(it);
    const int m = static_cast<int>(points_.size());
    points_.push_back(0.5 * (points_[a] + points_[b]));
    r_.push_back(0.5 * (r_[a] + r_[b]));
    parent_.push_back({std::min(a, b), std::max(a, b)});
    for (int f : info.face) {
      if (f < 0) continue;
      auto& t = faces_[f];
      int k = 0;
      while (!((t[k] == a && t[(k + 1) % 3] == b) || (t[k] == b && t[(k + 1) % 3] == a))) ++k;
      const int x = t[k], y = t[(k + 1) % 3], z = t[(k + 2) % 3];
      const int g = static_cast<int>(faces_.size());
      t[(k + 1) % 3] = m;           // f becomes (x, m, z)
      faces_.push_back({m, y, z});  // g = (m, y, z): same orientation
      replace_face(y, z, f, g);
      attach(x, m, f);
      attach(m, y, g);
      attach(m, z, f);
      attach(m, z, g);
      created.push_back(entry(m, z));
    }
    for (int end : {a, b}) {
      edges_.at(edge_key(end, m)).curve = info.curve;
      created.push_back(entry(end, m));
    }
  }

  RefineResult result(std::int64_t n_splits) const {
    RefineResult out;
    const auto n = static_cast<Eigen::Index>(points_.size());
    out.V.resize(n, 3);
    out.r.resize(n);
    out.parent_edge.resize(n, 2);
    for (Eigen::Index v = 0; v < n; ++v) {
      out.V.row(v) = points_[v];
      out.r(v) = r_[v];
      out.parent_edge.row(v) << parent_[v][0], parent_[v][1];
    }
    out.F.resize(static_cast<Eigen::Index>(faces_.size()), 3);
    for (std::size_t f = 0; f < faces_.size(); ++f)
      out.F.row(static_cast<Eigen::Index>(f)) << faces_[f][0], faces_[f][1], faces_[f][2];
    std::vector<std::array<int, 3>> curve;  // (a, b, kind)
    for (const auto& [key, info] : edges_)
      if (info.curve >= 0)
        curve.push_back(
            {static_cast<int>(key >> 32), static_cast<int>(key & 0xffffffffu), info.curve});
    std::sort(curve.begin(), curve.end());
    out.curve_edges.resize(static_cast<Eigen::Index>(curve.size()), 2);
    for (std::size_t i = 0; i < curve.size(); ++i) {
      out.curve_edges.row(static_cast<Eigen::Index>(i)) << curve[i][0], curve[i][1];
      out.edge_kind.push_back(static_cast<CurveKind>(curve[i][2]));
    }
    out.n_splits = n_splits;
    return out;
  }

 private:
  void attach(int a, int b, int f) {
    EdgeInfo& info = edges_[edge_key(a, b)];
    if (info.face[0] < 0) {
      info.face[0] = f;
    } else if (info.face[1] < 0) {
      info.face[1] = f;
    } else {
      throw TopologyError("refinement: non-manifold edge (" + std::to_string(std::min(a, b)) +
                          ", " + std::to_string(std::max(a, b)) + ") has more than two faces");
    }
  }
  void replace_face(int a, int b, int f, int g) {
    EdgeInfo& info = edges_.at(edge_key(a, b));
    for (int& x : info.face)
      if (x == f) x = g;
  }

  std::vector<Eigen::Vector3d> points_;
  std::vector<double> r_;
  std::vector<std::array<int, 2>> parent_;
  std::vector<std::array<int, 3>> faces_;
  std::unordered_map<std::uint64_t, EdgeInfo> edges_;
};

std::string too_many_vertices(std::int64_t max_vertices, double lambda) {
  std::ostringstream s;
  s << "refinement would need more than " << max_vertices << " vertices: lambda " << lambda
    << " is too large for this mesh; lower |lambda| or --target-quads, or use --refine none";
  return s.str();
}

/// A lower bound on the refined vertex count: every final triangle inside face f has edges no
/// longer than the threshold at f's smallest density, so at most the equilateral area; and
/// #V >= #F / 2 + chi.
double min_vertices_needed(const BisectionMesh& mesh, double lambda, double mu) {
  double triangles = 0.0;
  for (std::size_t f = 0; f < mesh.n_faces(); ++f) {
    const auto& t = mesh.face(static_cast<int>(f));
    const double r_min = std::min({mesh.density(t[0]), mesh.density(t[1]), mesh.density(t[2])});
    const double h = max_edge_length(lambda, r_min, mu);
    const Eigen::Vector3d p0 = mesh.point(t[0]);
    const double area = 0.5 * (mesh.point(t[1]) - p0).cross(mesh.point(t[2]) - p0).norm();
    triangles += std::max(1.0, area / (std::sqrt(3.0) / 4.0 * h * h));
  }
  const double chi = static_cast<double>(mesh.n_vertices()) - static_cast<double>(mesh.n_edges()) +
                     static_cast<double>(mesh.n_faces());
  return triangles / 2.0 + chi;
}

using EdgeHeap = std::priority_queue<EdgeEntry, std::vector<EdgeEntry>, HeapOrder>;

void check_arguments(const Eigen::MatrixXd& V, const Eigen::VectorXd& r, double lambda,
                     const RefineOptions& options) {
  if (!(lambda < 0) || !std::isfinite(lambda))
    throw InvalidInput("refinement: lambda must be negative and finite, got " +
                       std::to_string(lambda));
  if (!(options.mu > 0) || !std::isfinite(options.mu))
    throw InvalidInput("refinement: mu must be positive, got " + std::to_string(options.mu));
  if (r.size() != V.rows())
    throw InvalidInput("refinement: " + std::to_string(r.size()) + " density values for " +
                       std::to_string(V.rows()) + " vertices");
  for (int v = 0; v < r.size(); ++v)
    if (!(r(v) > 0) || !std::isfinite(r(v)))
      throw InvalidInput("refinement: density r at vertex " + std::to_string(v) +
                         " is not positive and finite");
}

/// Splits `edge` by longest-edge propagation (Rivara's LEPP): while an adjacent triangle has a
/// longer edge, that edge is split first, so every triangle is bisected through its longest edge.
/// New edges go onto the heap. Returns the number of splits.
std::int64_t split_along_longest_edge_path(BisectionMesh& mesh, const EdgeEntry& edge,
                                           EdgeHeap& heap, double lambda,
                                           std::int64_t max_vertices) {
  std::int64_t n_splits = 0;
  std::vector<EdgeEntry> path{edge}, created;
  while (!path.empty()) {
    const EdgeEntry e = path.back();
    if (!mesh.has_edge(e.a, e.b)) {
      path.pop_back();
      continue;
    }
    bool terminal = true;
    for (int f : mesh.faces_of(e.a, e.b)) {
      if (f < 0) continue;
      const EdgeEntry l = mesh.longest_edge(f);
      if (l.a != e.a || l.b != e.b) {
        path.push_back(l);  // strictly longer: the path cannot cycle
        terminal = false;
        break;
      }
    }
    if (!terminal) continue;
    if (static_cast<std::int64_t>(mesh.n_vertices()) + 1 > max_vertices)
      throw InvalidInput(too_many_vertices(max_vertices, lambda));
    created.clear();
    mesh.split(e.a, e.b, created);
    ++n_splits;
    for (const EdgeEntry& c : created) heap.push(c);
    path.pop_back();
  }
  return n_splits;
}

}  // namespace

RefineResult refine_for_wavelength(const Eigen::MatrixXd& V, const Eigen::MatrixXi& F,
                                   const Eigen::VectorXd& r, const FeatureGraph& features,
                                   double lambda, const RefineOptions& options) {
  check_arguments(V, r, lambda, options);
  BisectionMesh mesh(V, F, r);
  for (int i = 0; i < features.curve_edges.rows(); ++i)
    mesh.mark_curve(features.curve_edges(i, 0), features.curve_edges(i, 1), features.edge_kind[i]);
  if (min_vertices_needed(mesh, lambda, options.mu) > static_cast<double>(options.max_vertices))
    throw InvalidInput(too_many_vertices(options.max_vertices, lambda));

  // Every half-edge: an interior edge enters twice, and its second entry is skipped as stale or
  // short. The pop order depends only on the entries, not on the order of pushing.
  EdgeHeap heap;
  for (int f = 0; f < F.rows(); ++f)
    for (int k = 0; k < 3; ++k) heap.push(mesh.entry(F(f, k), F(f, (k + 1) % 3)));

  std::int64_t n_splits = 0;
  while (!heap.empty()) {
    const EdgeEntry top = heap.top();
    heap.pop();
    if (!mesh.has_edge(top.a, top.b)) continue;  // stale: already split
    if (top.length <= max_edge_length(lambda, mesh.edge_density(top.a, top.b), options.mu))
      continue;
    n_splits += split_along_longest_edge_path(mesh, top, heap, lambda, options.max_vertices);
  }
  RefineResult out = mesh.result(n_splits);
  if (n_splits > 0) out.n_flips = flip_flat_edges_to_delaunay(out.V, out.F, out.curve_edges);
  return out;
}

}  // namespace specquad::features
