#include "specquad/subdivide/rotate_singularities.hpp"

#include <algorithm>
#include <array>
#include <limits>
#include <optional>
#include <set>
#include <utility>
#include <vector>

#include "quad_rows.hpp"
#include "specquad/subdivide/untangle.hpp"

namespace specquad::subdivide {
namespace {

using detail::Quad;
using detail::quad_row;
using detail::starting_at;

/// One edge rotation: quads a and b change from old to new; `lost` lose an edge, `gained` gain one.
struct EdgeRotation {
  int a = -1, b = -1;
  Quad old_a{}, old_b{}, new_a{}, new_b{};
  std::array<int, 2> lost{}, gained{};
};

/// The mesh's quads while edges rotate, with the quads around each vertex, kept in step with Q.
class RotatableQuads {
 public:
  explicit RotatableQuads(quadmesh::QuadMesh& m) : m_(m) {
    const auto nv = static_cast<std::size_t>(m.V.rows());
    vertex_quads_.resize(nv);
    for (Eigen::Index q = 0; q < m.Q.rows(); ++q)
      for (int k = 0; k < 4; ++k) vertex_quads_[m.Q(q, k)].push_back(static_cast<int>(q));
    corner_.assign(nv, 0);
    for (int c : m.corners) corner_[c] = 1;
    on_curve_.assign(nv, 0);
    for (Eigen::Index v = 0; v < m.vertex_curve.size(); ++v) on_curve_[v] = m.vertex_curve(v) >= 0;
    for (Eigen::Index i = 0; i < m.curve_edges.rows(); ++i)
      curve_edges_.insert(std::minmax(m.curve_edges(i, 0), m.curve_edges(i, 1)));
    boundary_.assign(nv, 0);
    for (int v = 0; v < static_cast<int>(nv); ++v)
      for (int w : neighbours(v))
        if (quad_with_edge(v, w) < 0 || quad_with_edge(w, v) < 0) boundary_[v] = 1;
  }

  quadmesh::QuadMesh& mesh() { return m_; }
  const quadmesh::QuadMesh& mesh() const { return m_; }
  const std::vector<int>& quads_at(int v) const { return vertex_quads_[v]; }
  bool corner(int v) const { return corner_[v] != 0; }
  bool on_curve(int v) const { return on_curve_[v] != 0; }
  /// Edges at v: one per quad inside the surface, one more on the boundary.
  int valence(int v) const { return static_cast<int>(vertex_quads_[v].size()) + boundary_[v]; }
  int irregularity_at(int v) const {
    return irregularity(valence(v), boundary_[v] != 0, corner_[v] != 0);
  }

  /// The vertices joined to v by an edge (each once, in the order of v's quads).
  std::vector<int> neighbours(int v) const {
    std::vector<int> r;
    for (int q : vertex_quads_[v]) {
      const Quad s = starting_at(quad_row(m_, q), v);
      for (int w : {s[1], s[3]})
        if (std::find(r.begin(), r.end(), w) == r.end()) r.push_back(w);
    }
    return r;
  }

  /// The quad with the directed edge from -> to (counter-clockwise), or -1.
  int quad_with_edge(int from, int to) const {
    for (int q : vertex_quads_[from])
      if (starting_at(quad_row(m_, q), from)[1] == to) return q;
    return -1;
  }

  bool is_edge(int u, int w) const {
    const std::vector<int> n = neighbours(u);
    return std::find(n.begin(), n.end(), w) != n.end();
  }

  /// Rotation `choice` (0: onto diagonal (c, a), 1: onto (d, b)) of the edge (p, q), if allowed.
  std::optional<EdgeRotation> rotation(int p, int q, int choice) const {
    if (curve_edges_.count(std::minmax(p, q))) return std::nullopt;
    if (corner(p) || corner(q) || valence(p) < 4 || valence(q) < 4) return std::nullopt;
    EdgeRotation r;
    r.a = quad_with_edge(p, q);
    r.b = quad_with_edge(q, p);
    if (r.a < 0 || r.b < 0) return std::nullopt;
    r.old_a = quad_row(m_, r.a);
    r.old_b = quad_row(m_, r.b);
    const Quad A = starting_at(r.old_a, p), B = starting_at(r.old_b, q);  // (p,q,a,b), (q,p,c,d)
    const int a = A[2], b = A[3], c = B[2], d = B[3];
    std::array<int, 6> hexagon{p, c, d, q, a, b};
    std::sort(hexagon.begin(), hexagon.end());
    if (std::adjacent_find(hexagon.begin(), hexagon.end()) != hexagon.end()) return std::nullopt;
    if (choice == 0) {
      r.new_a = {c, d, q, a};
      r.new_b = {a, b, p, c};
      r.gained = {c, a};
    } else {
      r.new_a = {d, q, a, b};
      r.new_b = {b, p, c, d};
      r.gained = {d, b};
    }
    r.lost = {p, q};
    if (corner(r.gained[0]) || corner(r.gained[1]) || is_edge(r.gained[0], r.gained[1]))
      return std::nullopt;
    return r;
  }

  void apply(const EdgeRotation& r) { set(r.a, r.old_a, r.new_a), set(r.b, r.old_b, r.new_b); }
  void undo(const EdgeRotation& r) { set(r.a, r.new_a, r.old_a), set(r.b, r.new_b, r.old_b); }

  /// The change of the number of irregular vertices if r were applied (negative: fewer).
  int count_change(const EdgeRotation& r) const {
    return change_of(r, [](int cost) { return cost > 0 ? 1 : 0; });
  }

  /// The change of the total irregularity if r were applied (negative: better).
  int irregularity_change(const EdgeRotation& r) const {
    return change_of(r, [](int cost) { return cost; });
  }

 private:
  /// The change of the sum of f(irregularity) over the four vertices r changes if it were applied.
  template <class F>
  int change_of(const EdgeRotation& r, F f) const {
    int change = 0;
    for (int k = 0; k < 2; ++k) {
      const int l = r.lost[k], g = r.gained[k];
      change +=
          f(irregularity(valence(l) - 1, boundary_[l] != 0, corner(l))) - f(irregularity_at(l));
      change +=
          f(irregularity(valence(g) + 1, boundary_[g] != 0, corner(g))) - f(irregularity_at(g));
    }
    return change;
  }

  void set(int q, const Quad& from, const Quad& to) {
    for (int v : from) std::erase(vertex_quads_[v], q);
    for (int k = 0; k < 4; ++k) m_.Q(q, k) = to[k];
    for (int v : to) vertex_quads_[v].push_back(q);
  }

  quadmesh::QuadMesh& m_;
  std::vector<std::vector<int>> vertex_quads_;
  std::vector<char> corner_, on_curve_, boundary_;
  std::set<std::pair<int, int>> curve_edges_;
};

/// The vertices within `rings` edges of v, sorted.
std::vector<int> rings_around(const RotatableQuads& t, int v, int rings) {
  std::set<int> region{v};
  std::vector<int> front{v};
  for (int ring = 0; ring < rings; ++ring) {
    std::vector<int> next;
    for (int u : front)
      for (int w : t.neighbours(u))
        if (region.insert(w).second) next.push_back(w);
    front = std::move(next);
  }
  return {region.begin(), region.end()};
}

/// The edges with both ends in `region` (sorted), as (smaller, larger) pairs, in order.
std::vector<std::pair<int, int>> edges_within(const RotatableQuads& t,
                                              const std::vector<int>& region) {
  std::set<std::pair<int, int>> edges;
  for (int u : region)
    for (int w : t.neighbours(u))
      if (u < w && std::binary_search(region.begin(), region.end(), w)) edges.insert({u, w});
  return {edges.begin(), edges.end()};
}

/// The worst scaled Jacobian of quads `quads` of m.
double worst_quality(const quadmesh::QuadMesh& m, const std::vector<int>& quads) {
  double worst = 1.0;
  for (int q : quads) worst = std::min(worst, scaled_jacobian(m, q));
  return worst;
}

/// Closest points on the input surface, each query seeded with the face last found near a given
/// mesh vertex (the answers do not depend on the seeds; the searches are shorter).
class SurfaceLookup {
 public:
  SurfaceLookup(const ProjectionTarget& target, int n_vertices)
      : surface_(*target.surface), hint_(static_cast<std::size_t>(n_vertices), -1) {}
  spatial::SurfaceHit closest(const Eigen::Vector3d& p, int near_vertex) {
    const spatial::SurfaceHit hit = surface_.closest(p, hint_[near_vertex]);
    hint_[near_vertex] = hit.face;
    return hit;
  }

 private:
  const spatial::TriangleQuery& surface_;
  std::vector<int> hint_;
};

/// How far quads `quads` of m stray from the input surface: the largest distance to it from their
/// centres and edge midpoints.
double surface_gap(SurfaceLookup& surface, const quadmesh::QuadMesh& m,
                   const std::vector<int>& quads) {
  double gap = 0.0;
  for (int q : quads) {
    Eigen::Vector3d centre = Eigen::Vector3d::Zero();
    for (int k = 0; k < 4; ++k) centre += m.V.row(m.Q(q, k)).transpose() / 4.0;
    gap = std::max(gap, surface.closest(centre, m.Q(q, 0)).distance);
    for (int k = 0; k < 4; ++k) {
      const Eigen::Vector3d mid = (m.V.row(m.Q(q, k)) + m.V.row(m.Q(q, (k + 1) % 4))) / 2;
      gap = std::max(gap, surface.closest(mid, m.Q(q, k)).distance);
    }
  }
  return gap;
}

/// Points of the input surface under quads `quads` of m: the closest points to each quad's
/// bilinear points at s, t in {1/4, 1/2, 3/4}.
std::vector<Eigen::Vector3d> surface_under(SurfaceLookup& surface, const quadmesh::QuadMesh& m,
                                           const std::vector<int>& quads) {
  std::vector<Eigen::Vector3d> points;
  for (int q : quads) {
    const Eigen::Vector3d a = m.V.row(m.Q(q, 0)), b = m.V.row(m.Q(q, 1)), c = m.V.row(m.Q(q, 2)),
                          d = m.V.row(m.Q(q, 3));
    for (double s : {0.25, 0.5, 0.75})
      for (double t : {0.25, 0.5, 0.75}) {
        const Eigen::Vector3d x =
            (1 - s) * (1 - t) * a + s * (1 - t) * b + s * t * c + (1 - s) * t * d;
        points.push_back(surface.closest(x, m.Q(q, 0)).point);
      }
  }
  return points;
}

/// The largest distance from `points` to quads `quads` of m, each quad taken as the four
/// triangles of its two diagonal splits.
double distance_to_quads(const std::vector<Eigen::Vector3d>& points, const quadmesh::QuadMesh& m,
                         const std::vector<int>& quads) {
  double worst = 0.0;
  for (const Eigen::Vector3d& p : points) {
    double nearest = std::numeric_limits<double>::infinity();
    for (int q : quads)
      for (int k = 0; k < 4; ++k) {
        const Eigen::Vector3d a = m.V.row(m.Q(q, k)), b = m.V.row(m.Q(q, (k + 1) % 4)),
                              c = m.V.row(m.Q(q, (k + 2) % 4));
        nearest = std::min(nearest, (spatial::closest_point_on_triangle(p, a, b, c) - p).norm());
      }
    worst = std::max(worst, nearest);
  }
  return worst;
}

/// The largest aspect ratio (longest edge / shortest edge) of quads `quads` of m.
double worst_aspect_ratio(const quadmesh::QuadMesh& m, const std::vector<int>& quads) {
  double worst = 1.0;
  for (int q : quads) {
    double shortest = std::numeric_limits<double>::infinity(), longest = 0.0;
    for (int k = 0; k < 4; ++k) {
      const double l = (m.V.row(m.Q(q, k)) - m.V.row(m.Q(q, (k + 1) % 4))).norm();
      shortest = std::min(shortest, l), longest = std::max(longest, l);
    }
    worst = std::max(worst,
                     shortest > 0 ? longest / shortest : std::numeric_limits<double>::infinity());
  }
  return worst;
}

/// The mean length of the edges of quads `quads` of m (shared edges counted twice).
double mean_edge_length(const quadmesh::QuadMesh& m, const std::vector<int>& quads) {
  double sum = 0.0;
  for (int q : quads)
    for (int k = 0; k < 4; ++k) sum += (m.V.row(m.Q(q, k)) - m.V.row(m.Q(q, (k + 1) % 4))).norm();
  return quads.empty() ? 0.0 : sum / static_cast<double>(4 * quads.size());
}

/// The quads a sequence of rotations reshapes, with those around the vertices it smooths.
struct Reshaped {
  std::vector<int> vertices;  ///< free vertices of the rotated quads (not corners, not on curves)
  std::vector<int> quads;     ///< rotated quads and the quads around `vertices`, sorted
};

Reshaped reshaped_by(const RotatableQuads& t, const std::vector<EdgeRotation>& sequence) {
  std::set<int> vertices, quads;
  for (const EdgeRotation& r : sequence)
    for (int q : {r.a, r.b}) {
      quads.insert(q);
      for (int v : quad_row(t.mesh(), q))
        if (!t.corner(v) && !t.on_curve(v)) vertices.insert(v);
    }
  for (int v : vertices)
    for (int q : t.quads_at(v)) quads.insert(q);
  return {{vertices.begin(), vertices.end()}, {quads.begin(), quads.end()}};
}

std::vector<Eigen::Vector3d> positions(const quadmesh::QuadMesh& m,
                                       const std::vector<int>& vertices) {
  std::vector<Eigen::Vector3d> p;
  for (int v : vertices) p.push_back(m.V.row(v).transpose());
  return p;
}

void set_positions(quadmesh::QuadMesh& m, const std::vector<int>& vertices,
                   const std::vector<Eigen::Vector3d>& p) {
  for (std::size_t i = 0; i < vertices.size(); ++i) m.V.row(vertices[i]) = p[i].transpose();
}

/// Three damped moves of every vertex of `vertices` towards the mean of its quads' parallelogram
/// points (for quad (v, a, b, c): a + c - b), each projected onto the input surface.
void smooth(SurfaceLookup& surface, const RotatableQuads& t, quadmesh::QuadMesh& m,
            const std::vector<int>& vertices) {
  for (int sweep = 0; sweep < 3; ++sweep) {
    std::vector<Eigen::Vector3d> moved;
    for (int v : vertices) {
      Eigen::Vector3d mean = Eigen::Vector3d::Zero();
      for (int q : t.quads_at(v)) {
        const Quad s = starting_at(quad_row(m, q), v);
        mean += (m.V.row(s[1]) + m.V.row(s[3]) - m.V.row(s[2])).transpose();
      }
      mean /= static_cast<double>(t.quads_at(v).size());
      moved.push_back(0.5 * (m.V.row(v).transpose() + mean));
    }
    for (std::size_t i = 0; i < vertices.size(); ++i)
      m.V.row(vertices[i]) = surface.closest(moved[i], vertices[i]).point.transpose();
  }
}

/// The search around one irregular vertex at a time (rotate_singularities): its sequences of
/// rotations that lower the irregularity, tried on the mesh best first.
class SequenceSearch {
 public:
  SequenceSearch(const ProjectionTarget& target, RotatableQuads& t,
                 const SingularityRotationOptions& o)
      : surface_(target, static_cast<int>(t.mesh().V.rows())), t_(t), o_(o) {}

  /// Keeps the first of the best sequences around v whose quads keep their shape, adding the
  /// corners of its new quads to `changed`. Returns its length, 0 if none was kept.
  int improve_around(int v, std::vector<int>& changed) {
    region_ = rings_around(t_, v, 2);
    candidates_.clear();
    current_.clear();
    search(0, 0);
    // The best first; among equals, the first found.
    std::stable_sort(candidates_.begin(), candidates_.end(),
                     [](const Candidate& a, const Candidate& b) { return a.gain > b.gain; });
    return keep_first_that_keeps_shape(changed, false);
  }

  /// The longer search from irregular vertex v (see rotate_singularities): breadth first over
  /// rotations near the irregular vertices within o.travel_rings of v that leave their number
  /// unchanged, until one lowers it. Keeps the first of the shortest sequences (the best among
  /// equal lengths) whose quads keep their shape, as improve_around. Returns its length or 0.
  int travel_from(int v, std::vector<int>& changed) {
    region_ = rings_around(t_, v, o_.travel_rings);
    candidates_.clear();
    std::set<std::vector<std::pair<int, int>>> seen{irregular_state()};
    std::vector<Candidate> layer{{0, {}}};
    for (int level = 0; level < o_.travel_depth && !layer.empty(); ++level) {
      std::vector<Candidate> next;
      for (const Candidate& path : layer) {
        for (const EdgeRotation& r : path.sequence) t_.apply(r);
        extend(path, seen, next);
        for (auto r = path.sequence.rbegin(); r != path.sequence.rend(); ++r) t_.undo(*r);
        if (next.size() >= static_cast<std::size_t>(o_.travel_states)) break;
      }
      if (candidates_.size() >= static_cast<std::size_t>(o_.travel_tries)) break;
      layer = std::move(next);
    }
    std::stable_sort(
        candidates_.begin(), candidates_.end(), [](const Candidate& a, const Candidate& b) {
          return a.sequence.size() != b.sequence.size() ? a.sequence.size() < b.sequence.size()
                                                        : a.gain > b.gain;
        });
    return keep_first_that_keeps_shape(changed, true);
  }

 private:
  struct Candidate {
    int gain = 0;
    std::vector<EdgeRotation> sequence;
  };

  /// Tries the candidates in order on the geometry (at most o.max_tries, o.travel_tries for the
  /// longer search's) and keeps the first whose quads keep their shape, adding the corners of its
  /// new quads to `changed`. Returns its length.
  int keep_first_that_keeps_shape(std::vector<int>& changed, bool travel) {
    // The longer sequences also keep their quads' aspect ratios (without this they made quads of
    // aspect 11 on fandisk and 29 on block).
    const std::size_t tries =
        std::min<std::size_t>(candidates_.size(), travel ? o_.travel_tries : o_.max_tries);
    for (std::size_t i = 0; i < tries; ++i) {
      const std::vector<EdgeRotation>& sequence = candidates_[i].sequence;
      for (const EdgeRotation& r : sequence) t_.apply(r);
      if (keeps_shape(sequence, travel)) {
        for (const EdgeRotation& r : sequence) {
          changed.insert(changed.end(), r.new_a.begin(), r.new_a.end());
          changed.insert(changed.end(), r.new_b.begin(), r.new_b.end());
        }
        return static_cast<int>(sequence.size());
      }
      for (auto r = sequence.rbegin(); r != sequence.rend(); ++r) t_.undo(*r);
    }
    return 0;
  }

  /// The irregular vertices of region_ with their valences: what the travel search tells its
  /// states apart by.
  std::vector<std::pair<int, int>> irregular_state() const {
    std::vector<std::pair<int, int>> state;
    for (int u : region_)
      if (t_.irregularity_at(u) > 0) state.emplace_back(u, t_.valence(u));
    return state;
  }

  /// The edges of the quads at the irregular vertices of region_, as (smaller, larger), sorted.
  std::vector<std::pair<int, int>> edges_near_irregular() const {
    std::set<std::pair<int, int>> edges;
    for (int u : region_) {
      if (t_.irregularity_at(u) == 0) continue;
      for (int q : t_.quads_at(u)) {
        const Quad s = quad_row(t_.mesh(), q);
        for (int k = 0; k < 4; ++k) edges.insert(std::minmax(s[k], s[(k + 1) % 4]));
      }
    }
    return {edges.begin(), edges.end()};
  }

  bool inside_region(const EdgeRotation& r) const {
    for (const Quad& quad : {r.new_a, r.new_b})
      for (int u : quad)
        if (!std::binary_search(region_.begin(), region_.end(), u)) return false;
    return true;
  }

  /// With `path` applied: its one-rotation extensions inside region_. Those that lower the number
  /// of irregular vertices become candidates; those that keep it and reach an unseen state go to
  /// `next`.
  void extend(const Candidate& path, std::set<std::vector<std::pair<int, int>>>& seen,
              std::vector<Candidate>& next) {
    for (const auto& [p, q] : edges_near_irregular())
      for (int choice : {0, 1}) {
        const std::optional<EdgeRotation> r = t_.rotation(p, q, choice);
        if (!r || !inside_region(*r)) continue;
        const int count = t_.count_change(*r);
        if (count > 0) continue;
        Candidate longer{path.gain - t_.irregularity_change(*r), path.sequence};
        longer.sequence.push_back(*r);
        if (count < 0) {
          candidates_.push_back(std::move(longer));
          continue;
        }
        t_.apply(*r);
        const bool unseen = seen.insert(irregular_state()).second;
        t_.undo(*r);
        if (unseen) next.push_back(std::move(longer));
      }
  }

  void search(int gain, int level) {
    if (gain > 0) candidates_.push_back({gain, current_});
    if (level == o_.depth) return;
    for (const auto& [p, q] : edges_within(t_, region_))
      for (int choice : {0, 1}) {
        const std::optional<EdgeRotation> r = t_.rotation(p, q, choice);
        if (!r) continue;
        const int g = gain - t_.irregularity_change(*r);
        t_.apply(*r);
        current_.push_back(*r);
        search(g, level + 1);
        current_.pop_back();
        t_.undo(*r);
      }
  }

  /// With `sequence` applied: smooths around it, and keeps the positions if its quads keep
  /// their shape; else restores them. With `limit_aspect` their worst aspect ratio must stay at
  /// most o.max_aspect_ratio or what it was.
  bool keeps_shape(const std::vector<EdgeRotation>& sequence, bool limit_aspect) {
    quadmesh::QuadMesh& m = t_.mesh();
    const Reshaped reshaped = reshaped_by(t_, sequence);
    const std::vector<Eigen::Vector3d> saved = positions(m, reshaped.vertices);
    smooth(surface_, t_, m, reshaped.vertices);
    const double aspect_after = limit_aspect ? worst_aspect_ratio(m, reshaped.quads) : 0.0;
    if (worst_quality(m, reshaped.quads) < o_.min_quality) {
      set_positions(m, reshaped.vertices, saved);
      return false;
    }
    // The shapes pass (the cheap test first). The same quads with their old rows and positions:
    // how far they strayed from the surface, and how far the surface under them was from them.
    const std::vector<Eigen::Vector3d> smoothed = positions(m, reshaped.vertices);
    set_positions(m, reshaped.vertices, saved);
    for (auto r = sequence.rbegin(); r != sequence.rend(); ++r) t_.undo(*r);
    if (limit_aspect &&
        aspect_after > std::max(worst_aspect_ratio(m, reshaped.quads), o_.max_aspect_ratio)) {
      for (const EdgeRotation& r : sequence) t_.apply(r);  // positions are `saved` already
      return false;
    }
    const double gap_before = surface_gap(surface_, m, reshaped.quads);
    const std::vector<Eigen::Vector3d> under = surface_under(surface_, m, reshaped.quads);
    const double reach_before = distance_to_quads(under, m, reshaped.quads);
    for (const EdgeRotation& r : sequence) t_.apply(r);
    set_positions(m, reshaped.vertices, smoothed);
    // Each distance may grow by the slack: a region that already strays (a coarse quad over a
    // curved part) would otherwise admit no change at all (bunny 254 -> 222 singularities,
    // beetle 199 -> 180; docs/DESIGN.md "Rotations: surface slack added").
    const double slack = o_.surface_slack * mean_edge_length(m, reshaped.quads);
    if (surface_gap(surface_, m, reshaped.quads) <= gap_before + slack &&
        distance_to_quads(under, m, reshaped.quads) <= reach_before + slack)
      return true;
    set_positions(m, reshaped.vertices, saved);
    return false;
  }

  SurfaceLookup surface_;
  RotatableQuads& t_;
  const SingularityRotationOptions& o_;
  std::vector<int> region_;
  std::vector<Candidate> candidates_;
  std::vector<EdgeRotation> current_;
};

/// Per vertex: whether it lies within `rings` edges of a vertex of `seeds`.
std::vector<char> within_rings(const RotatableQuads& t, int n, const std::vector<int>& seeds,
                               int rings) {
  std::vector<char> near(static_cast<std::size_t>(n), 0);
  std::vector<int> front;
  for (int v : seeds)
    if (!near[v]) near[v] = 1, front.push_back(v);
  for (int ring = 0; ring < rings; ++ring) {
    std::vector<int> next;
    for (int v : front)
      for (int w : t.neighbours(v))
        if (!near[w]) near[w] = 1, next.push_back(w);
    front = std::move(next);
  }
  return near;
}

/// Sweeps over the irregular vertices in index order, calling improve(v, changed) (which returns
/// the rotations it kept and adds the vertices it changed), until a sweep keeps nothing or
/// `max_sweeps`; after the first, a sweep retries only the vertices within `retry_rings` of a
/// change of the sweep before. Adds to result's sweeps, sequences and rotations.
template <class Improve>
void sweep_until_settled(const RotatableQuads& t, int n, int max_sweeps, int retry_rings,
                         SingularityRotation& result, Improve improve) {
  std::vector<char> retry(static_cast<std::size_t>(n), 1);
  for (int sweep = 0; sweep < max_sweeps; ++sweep) {
    ++result.n_sweeps;
    int kept = 0;
    std::vector<int> changed;
    for (int v = 0; v < n; ++v) {
      if (!retry[v] || t.irregularity_at(v) == 0) continue;
      const int rotations = improve(v, changed);
      kept += rotations > 0;
      result.n_rotations += rotations;
    }
    result.n_sequences += kept;
    if (kept == 0) return;
    retry = within_rings(t, n, changed, retry_rings);
  }
}

int irregular_vertices(const RotatableQuads& t, int n) {
  int count = 0;
  for (int v = 0; v < n; ++v) count += t.irregularity_at(v) > 0;
  return count;
}

}  // namespace

int irregularity(int valence, bool on_boundary, bool corner) {
  if (corner) return 0;
  const int d = valence - (on_boundary ? 3 : 4);
  return d == 0 ? 0 : 16 + d * d;
}

SingularityRotation rotate_singularities(const ProjectionTarget& target, quadmesh::QuadMesh& mesh,
                                         const SingularityRotationOptions& o) {
  quadmesh::validate(mesh);
  RotatableQuads t(mesh);
  const int n = static_cast<int>(mesh.V.rows());
  SingularityRotation result;
  result.n_before = irregular_vertices(t, n);
  SequenceSearch search(target, t, o);
  // A vertex's search sees its two edge rings and the geometry checks the quads one ring
  // further: a vertex farther than four rings from every change of a sweep would find what it
  // found in that sweep, so the next sweep retries only the vertices nearer than that.
  sweep_until_settled(t, n, o.max_sweeps, 4, result, [&](int v, std::vector<int>& changed) {
    return search.improve_around(v, changed);
  });
  // Then the longer search. From a vertex it sees o.travel_rings edge rings and its geometry
  // checks three more.
  if (o.travel_depth > 0) {
    const int before = result.n_sequences;
    sweep_until_settled(
        t, n, o.max_sweeps, o.travel_rings + 3, result,
        [&](int v, std::vector<int>& changed) { return search.travel_from(v, changed); });
    result.n_travels = result.n_sequences - before;
  }
  result.n_after = irregular_vertices(t, n);
  quadmesh::validate(mesh);
  return result;
}

}  // namespace specquad::subdivide
