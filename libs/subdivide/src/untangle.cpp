#include "specquad/subdivide/untangle.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include <Eigen/Geometry>

namespace specquad::subdivide {
namespace {

/// Pattern-search distances, in mean edge lengths at the vertex: around an inverted quad, and
/// around quads that are only below the threshold (shorter, so that the surface chords move less).
const std::vector<double> kInvertedRadii{0.5, 0.25, 0.125, 0.0625};
const std::vector<double> kLowQualityRadii{0.25, 0.125, 0.0625};
/// How much worse the restrained order's worst quad may be before the free order is kept.
constexpr double kWorstTolerance = 0.01;
/// The second pass treats quads below the threshold plus this, keeping to the input surface.
constexpr double kSecondPassMargin = 0.1;
/// The third pass: quads below this, restrained, in at most kSmoothSweeps sweeps.
constexpr double kSmoothThreshold = 0.75;
constexpr int kSmoothSweeps = 4;
/// optimise_patch's soft minimum: exp(-t (s - min)) weighs a quad 0.05 above the worst by 1/20.
constexpr double kSoftMinimumSharpness = 60.0;
/// optimise_patch gives up after this many trial positions per patch.
constexpr int kPatchEvaluations = 20000;
/// And patches_below after this many quad evaluations in all (about a second): a layout whose
/// QE has gone wrong (a nearly one-dimensional wave on a cylinder) has hundreds of poor quads
/// around nodes of high valence, and patched them for minutes. The examples use under 0.2M.
constexpr std::int64_t kPatchQuadEvaluations = 20'000'000;
/// No move leaves a vertex's edge shorter than this fraction of the mean of its edges before
/// (shortest_edge_allowed).
constexpr double kShortestEdge = 0.05;

struct Incidence {
  std::vector<std::vector<std::pair<int, int>>> quads;  ///< per vertex: (quad, corner k)
};

Incidence incidence(const quadmesh::QuadMesh& m) {
  Incidence inc{std::vector<std::vector<std::pair<int, int>>>(m.V.rows())};
  for (Eigen::Index q = 0; q < m.Q.rows(); ++q)
    for (int k = 0; k < 4; ++k) inc.quads[m.Q(q, k)].emplace_back(static_cast<int>(q), k);
  return inc;
}

/// How good the quads around v are: fewer inverted (scaled Jacobian <= 0) first, then the worst
/// scaled Jacobian.
struct Local {
  int inverted = 0;
  double worst = 1.0;
  bool better_than(const Local& o) const {
    return inverted < o.inverted || (inverted == o.inverted && worst > o.worst + 1e-9);
  }
};

Local around(const quadmesh::QuadMesh& m, const Incidence& inc, int v) {
  Local l;
  for (const auto& [q, k] : inc.quads[v]) {
    const double s = scaled_jacobian(m, q);
    l.worst = std::min(l.worst, s);
    l.inverted += s <= 0;
  }
  return l;
}

/// The average over v's quads of the corner that would make each a parallelogram.
Eigen::Vector3d parallelogram_target(const quadmesh::QuadMesh& m, const Incidence& inc, int v) {
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (const auto& [q, k] : inc.quads[v]) {
    const Eigen::Vector3d a = m.V.row(m.Q(q, (k + 1) % 4)), c = m.V.row(m.Q(q, (k + 2) % 4)),
                          b = m.V.row(m.Q(q, (k + 3) % 4));
    sum += a + b - c;
  }
  return sum / static_cast<double>(inc.quads[v].size());
}

/// The average of v's neighbours along its quads' edges (each edge counted once per quad side).
Eigen::Vector3d neighbour_average(const quadmesh::QuadMesh& m, const Incidence& inc, int v) {
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (const auto& [q, k] : inc.quads[v])
    sum += m.V.row(m.Q(q, (k + 1) % 4)).transpose() + m.V.row(m.Q(q, (k + 3) % 4)).transpose();
  return sum / static_cast<double>(2 * inc.quads[v].size());
}

/// The mean of v's quads' normals (diagonal cross products), unit length (or z if they cancel).
Eigen::Vector3d average_normal(const quadmesh::QuadMesh& m, const Incidence& inc, int v) {
  Eigen::Vector3d n = Eigen::Vector3d::Zero();
  for (const auto& [q, k] : inc.quads[v]) {
    const Eigen::Vector3d a = m.V.row(m.Q(q, 0)), b = m.V.row(m.Q(q, 1)), c = m.V.row(m.Q(q, 2)),
                          d = m.V.row(m.Q(q, 3));
    n += (c - a).cross(d - b);
  }
  return n.norm() > 0 ? Eigen::Vector3d(n.normalized()) : Eigen::Vector3d::UnitZ();
}

/// A unit vector perpendicular to n.
Eigen::Vector3d any_perpendicular(const Eigen::Vector3d& n) {
  const Eigen::Vector3d axis =
      std::abs(n.x()) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
  return n.cross(axis).normalized();
}

/// Mean length of the quad edges at v.
double mean_edge_length(const quadmesh::QuadMesh& m, const Incidence& inc, int v) {
  double sum = 0.0;
  for (const auto& [q, k] : inc.quads[v])
    sum += (m.V.row(m.Q(q, (k + 1) % 4)) - m.V.row(v)).norm() +
           (m.V.row(m.Q(q, (k + 3) % 4)) - m.V.row(v)).norm();
  return sum / static_cast<double>(2 * inc.quads[v].size());
}

/// Length of the shortest quad edge at v.
double shortest_edge_length(const quadmesh::QuadMesh& m, const Incidence& inc, int v) {
  double shortest = std::numeric_limits<double>::infinity();
  for (const auto& [q, k] : inc.quads[v])
    shortest = std::min({shortest, (m.V.row(m.Q(q, (k + 1) % 4)) - m.V.row(v)).norm(),
                         (m.V.row(m.Q(q, (k + 3) % 4)) - m.V.row(v)).norm()});
  return shortest;
}

/// How short a move may leave v's edges: kShortestEdge of their mean length before the move, or
/// the shortest before if that was shorter still. The scaled Jacobian judges a corner by its
/// edges' directions alone, so it cannot see an edge collapse: judged by it alone, untangling
/// slid a curve vertex of bunny onto the corner beside it (an edge of 5e-5 against a mean of
/// 0.085, a quad of aspect ratio 1908 that still had a scaled Jacobian above 0.3).
double shortest_edge_allowed(const quadmesh::QuadMesh& m, const Incidence& inc, int v) {
  return std::min(shortest_edge_length(m, inc, v), kShortestEdge * mean_edge_length(m, inc, v));
}

/// How far v's quads stray from the input surface: the largest distance to it from their
/// centres and from the midpoints of their edges at v.
double surface_gap(const ProjectionTarget& t, const quadmesh::QuadMesh& m, const Incidence& inc,
                   int v) {
  double gap = 0.0;
  const Eigen::Vector3d x = m.V.row(v);
  for (const auto& [q, k] : inc.quads[v]) {
    Eigen::Vector3d centre = Eigen::Vector3d::Zero();
    for (int j = 0; j < 4; ++j) centre += m.V.row(m.Q(q, j)).transpose() / 4.0;
    const Eigen::Vector3d a = m.V.row(m.Q(q, (k + 1) % 4)), b = m.V.row(m.Q(q, (k + 3) % 4));
    for (const Eigen::Vector3d& p :
         {centre, Eigen::Vector3d((x + a) / 2), Eigen::Vector3d((x + b) / 2)})
      gap = std::max(gap, t.surface->closest(p).distance);
  }
  return gap;
}

/// The projection of p for vertex v (onto its curve or the surface).
Eigen::Vector3d project(const ProjectionTarget& t, const quadmesh::QuadMesh& m, int v,
                        const Eigen::Vector3d& p) {
  quadmesh::QuadMesh one;
  one.V = p.transpose();
  one.vertex_curve = Eigen::VectorXi::Constant(1, m.vertex_curve(v));
  project_onto_input(t, one);
  return one.V.row(0).transpose();
}

}  // namespace

double scaled_jacobian(const quadmesh::QuadMesh& m, int q) {
  Eigen::Vector3d p[4];
  for (int k = 0; k < 4; ++k) p[k] = m.V.row(m.Q(q, k));
  const Eigen::Vector3d n = (p[2] - p[0]).cross(p[3] - p[1]);
  if (n.norm() == 0) return -1.0;
  const Eigen::Vector3d u = n.normalized();
  double worst = 1.0;
  for (int k = 0; k < 4; ++k) {
    const Eigen::Vector3d a = p[(k + 1) % 4] - p[k], b = p[(k + 3) % 4] - p[k];
    const double la = a.norm(), lb = b.norm();
    worst = std::min(worst, la > 0 && lb > 0 ? a.cross(b).dot(u) / (la * lb) : -1.0);
  }
  return worst;
}

namespace {

/// Where untangling may move vertex v: the best of the parallelogram point, the neighbours'
/// average (full and half steps) and, while a quad around v is inverted or below `threshold`, a
/// small pattern search in the plane of its quads (shorter when nothing is inverted). With
/// `keep_to_surface`, a move that makes no quad around v less inverted must not take them further
/// from the input surface than they were (or than 1% of their edges). Leaves v where it was.
Eigen::Vector3d best_move(const ProjectionTarget& target, quadmesh::QuadMesh& m,
                          const Incidence& inc, int v, double threshold, bool keep_to_surface) {
  const Eigen::Vector3d old = m.V.row(v);
  Eigen::Vector3d best = old;
  Local best_local = around(m, inc, v);
  const int inverted_before = best_local.inverted;
  const double edge_allowed = shortest_edge_allowed(m, inc, v);
  const double gap_allowed =
      keep_to_surface ? std::max(surface_gap(target, m, inc, v), 0.01 * mean_edge_length(m, inc, v))
                      : 0.0;
  auto consider = [&](const Eigen::Vector3d& p) {
    m.V.row(v) = p.transpose();
    const Local l = around(m, inc, v);
    if (!l.better_than(best_local) || shortest_edge_length(m, inc, v) < edge_allowed) return;
    if (keep_to_surface && l.inverted >= inverted_before &&
        surface_gap(target, m, inc, v) > gap_allowed)
      return;
    best_local = l, best = p;
  };
  for (const Eigen::Vector3d& goal :
       {parallelogram_target(m, inc, v), neighbour_average(m, inc, v)})
    for (double step = 1.0; step > 0.1; step *= 0.5)
      consider(project(target, m, v, old + step * (goal - old)));
  if (best_local.inverted > 0 || best_local.worst < threshold) {
    const Eigen::Vector3d n = average_normal(m, inc, v);
    const Eigen::Vector3d t1 = any_perpendicular(n), t2 = n.cross(t1);
    // Normal and edge length are taken where the goals' last step left v, not where it started
    // (the search's scale has always been measured there; the unit tests depend on it).
    const double h = mean_edge_length(m, inc, v);
    for (double r : best_local.inverted > 0 ? kInvertedRadii : kLowQualityRadii)
      for (int k = 0; k < 8; ++k) {
        const double a = k * 0.785398163397448;
        consider(project(target, m, v, old + r * h * (std::cos(a) * t1 + std::sin(a) * t2)));
      }
  }
  m.V.row(v) = old.transpose();
  return best;
}

/// Up to `max_sweeps` sweeps of best_move over the free vertices of quads below `threshold`, in
/// vertex order, each vertex moved at once. Returns the moves made; counts sweeps in `sweeps`.
int sweep(const ProjectionTarget& target, quadmesh::QuadMesh& m, const Incidence& inc,
          const std::vector<char>& fixed, double threshold, int max_sweeps, bool keep_to_surface,
          int& sweeps) {
  int moves = 0;
  for (int i = 0; i < max_sweeps; ++i, ++sweeps) {
    std::vector<int> candidates;
    for (Eigen::Index q = 0; q < m.Q.rows(); ++q)
      if (scaled_jacobian(m, static_cast<int>(q)) < threshold)
        for (int k = 0; k < 4; ++k)
          if (!fixed[m.Q(q, k)]) candidates.push_back(m.Q(q, k));
    std::sort(candidates.begin(), candidates.end());
    candidates.erase(std::unique(candidates.begin(), candidates.end()), candidates.end());
    int moved = 0;
    for (int v : candidates) {
      const Eigen::Vector3d old = m.V.row(v);
      const Eigen::Vector3d p = best_move(target, m, inc, v, threshold, keep_to_surface);
      m.V.row(v) = p.transpose();
      moved += p != old;
    }
    moves += moved;
    if (moved == 0) break;
  }
  return moves;
}

/// A smooth stand-in for the worst of `s` (which must not be empty): the soft minimum
/// min - log(sum exp(-t (s_i - min))) / t, which also rewards raising the quads next to the worst.
double soft_minimum(const std::vector<double>& s, double t = kSoftMinimumSharpness) {
  const double lo = *std::min_element(s.begin(), s.end());
  double sum = 0.0;
  for (double x : s) sum += std::exp(-t * (x - lo));
  return lo - std::log(sum) / t;
}

/// The patch around a quad that optimise_patch moves: the vertices (not fixed ones) of the quads
/// sharing a vertex with it, and every quad around those.
struct Patch {
  std::vector<int> vertices;
  std::vector<int> quads;
};

Patch patch_around(const quadmesh::QuadMesh& m, const Incidence& inc,
                   const std::vector<char>& fixed, int q0) {
  Patch p;
  for (int k = 0; k < 4; ++k)
    for (const auto& [q, j] : inc.quads[m.Q(q0, k)])
      for (int i = 0; i < 4; ++i)
        if (!fixed[m.Q(q, i)]) p.vertices.push_back(m.Q(q, i));
  std::sort(p.vertices.begin(), p.vertices.end());
  p.vertices.erase(std::unique(p.vertices.begin(), p.vertices.end()), p.vertices.end());
  for (int v : p.vertices)
    for (const auto& [q, j] : inc.quads[v]) p.quads.push_back(q);
  std::sort(p.quads.begin(), p.quads.end());
  p.quads.erase(std::unique(p.quads.begin(), p.quads.end()), p.quads.end());
  return p;
}

/// The scaled Jacobians of the patch's quads.
std::vector<double> patch_quality(const quadmesh::QuadMesh& m, const Patch& p) {
  std::vector<double> s;
  s.reserve(p.quads.size());
  for (int q : p.quads) s.push_back(scaled_jacobian(m, q));
  return s;
}

/// Moves the vertices of the patch around quad q0 together: a pattern search, vertex by vertex
/// in the plane of its quads (projected back onto the input), on the soft minimum of the
/// patch's scaled Jacobians, with steps from half the patch's mean edge length down to 1/64 of
/// it. One-vertex moves judge each vertex by its own worst quad and stall where two vertices must
/// move at once (a cell squeezed into a triangle at a corner); the soft minimum lets a move that
/// raises the worst quad's neighbours pave the way. The result is kept only if the patch's worst
/// quad is better and no more of its quads are inverted; returns whether it was.
bool optimise_patch(const ProjectionTarget& target, quadmesh::QuadMesh& m, const Incidence& inc,
                    const std::vector<char>& fixed, int q0, std::int64_t& budget) {
  const Patch p = patch_around(m, inc, fixed, q0);
  if (p.vertices.empty()) return false;
  std::vector<Eigen::Vector3d> start;
  std::vector<double> edge_allowed;
  for (int v : p.vertices) {
    start.emplace_back(m.V.row(v));
    edge_allowed.push_back(shortest_edge_allowed(m, inc, v));
  }
  const std::vector<double> before = patch_quality(m, p);
  double h = 0.0;
  for (int v : p.vertices) h += mean_edge_length(m, inc, v);
  h /= static_cast<double>(p.vertices.size());
  double value = soft_minimum(before);
  int evaluations = 0;
  const auto patch_size = static_cast<std::int64_t>(p.quads.size());
  for (double r = 0.5; r >= 1.0 / 64.0 && evaluations < kPatchEvaluations && budget > 0;) {
    bool improved = false;
    for (std::size_t i = 0; i < p.vertices.size(); ++i) {
      const int v = p.vertices[i];
      const Eigen::Vector3d old = m.V.row(v), n = average_normal(m, inc, v);
      const Eigen::Vector3d t1 = any_perpendicular(n), t2 = n.cross(t1);
      Eigen::Vector3d best = old;
      for (int k = 0; k < 8; ++k, ++evaluations) {
        const double a = k * 0.785398163397448;
        m.V.row(v) =
            project(target, m, v, old + r * h * (std::cos(a) * t1 + std::sin(a) * t2)).transpose();
        if (shortest_edge_length(m, inc, v) < edge_allowed[i]) continue;
        budget -= patch_size;
        const double x = soft_minimum(patch_quality(m, p));
        if (x > value + 1e-12) value = x, best = m.V.row(v).transpose();
      }
      m.V.row(v) = best.transpose();
      improved |= best != old;
    }
    if (!improved) r *= 0.5;
  }
  const std::vector<double> after = patch_quality(m, p);
  const auto inverted = [](const std::vector<double>& s) {
    return std::count_if(s.begin(), s.end(), [](double x) { return x <= 0; });
  };
  const double worst_before = *std::min_element(before.begin(), before.end());
  const double worst_after = *std::min_element(after.begin(), after.end());
  if (inverted(after) <= inverted(before) && worst_after > worst_before + 1e-9) return true;
  for (std::size_t i = 0; i < p.vertices.size(); ++i) m.V.row(p.vertices[i]) = start[i].transpose();
  return false;
}

/// optimise_patch around every quad below `threshold`, worst first (a quad that an earlier patch
/// lifted is skipped), until kPatchQuadEvaluations are spent; returns the patches kept.
int patches_below(const ProjectionTarget& target, quadmesh::QuadMesh& m, const Incidence& inc,
                  const std::vector<char>& fixed, double threshold) {
  std::vector<std::pair<double, int>> poor;
  for (Eigen::Index q = 0; q < m.Q.rows(); ++q) {
    const double s = scaled_jacobian(m, static_cast<int>(q));
    if (s < threshold) poor.emplace_back(s, static_cast<int>(q));
  }
  std::sort(poor.begin(), poor.end());
  int kept = 0;
  std::int64_t budget = kPatchQuadEvaluations;
  for (const auto& [s, q] : poor) {
    if (budget <= 0) break;
    if (scaled_jacobian(m, q) < threshold) kept += optimise_patch(target, m, inc, fixed, q, budget);
  }
  return kept;
}

}  // namespace

MeshQuality mesh_quality(const quadmesh::QuadMesh& m) {
  MeshQuality q;
  if (m.Q.rows() == 0) return q;
  std::vector<double> s(m.Q.rows());
  for (Eigen::Index i = 0; i < m.Q.rows(); ++i) s[i] = scaled_jacobian(m, static_cast<int>(i));
  std::sort(s.begin(), s.end());
  q.n_inverted =
      static_cast<int>(std::count_if(s.begin(), s.end(), [](double x) { return x <= 0; }));
  q.worst = s.front();
  q.p01 = s[static_cast<std::size_t>(0.01 * static_cast<double>(s.size() - 1))];
  return q;
}

int optimise_patches(const ProjectionTarget& target, quadmesh::QuadMesh& m, double threshold) {
  std::vector<char> fixed(m.V.rows(), 0);
  for (int c : m.corners) fixed[c] = 1;
  return patches_below(target, m, incidence(m), fixed, threshold);
}

UntangleResult untangle(const ProjectionTarget& target, quadmesh::QuadMesh& m, double threshold,
                        int max_sweeps) {
  const Incidence inc = incidence(m);
  std::vector<char> fixed(m.V.rows(), 0);
  for (int c : m.corners) fixed[c] = 1;
  UntangleResult r;
  const MeshQuality before = mesh_quality(m);
  r.min_before = before.worst, r.n_inverted_before = before.n_inverted;
  const double lift = threshold + kSecondPassMargin;
  // Kept to the surface first: the quads below the threshold, restrained, then freely (what the
  // restraint left), then those below `lift`, restrained.
  quadmesh::QuadMesh kept = m;
  int kept_sweeps = 0;
  int kept_moves = sweep(target, kept, inc, fixed, threshold, max_sweeps, true, kept_sweeps);
  kept_moves += sweep(target, kept, inc, fixed, threshold, max_sweeps, false, kept_sweeps);
  kept_moves += sweep(target, kept, inc, fixed, lift, max_sweeps, true, kept_sweeps);
  // Freely first: the quads below the threshold, then those below `lift`, restrained.
  r.n_moves = sweep(target, m, inc, fixed, threshold, max_sweeps, false, r.iterations);
  r.n_moves += sweep(target, m, inc, fixed, lift, max_sweeps, true, r.iterations);
  const MeshQuality q_kept = mesh_quality(kept), q_free = mesh_quality(m);
  // The first keeps the quads closer to the input; it wins unless it leaves more inverted, or
  // its worst quad is clearly worse.
  if (q_kept.n_inverted < q_free.n_inverted ||
      (q_kept.n_inverted == q_free.n_inverted && q_kept.worst >= q_free.worst - kWorstTolerance)) {
    m.V = kept.V;
    r.n_moves = kept_moves;
    r.iterations = kept_sweeps;
  }
  r.n_patches = patches_below(target, m, inc, fixed, threshold);
  // Last, the quads below kSmoothThreshold, restrained, in a few sweeps.
  r.n_moves += sweep(target, m, inc, fixed, kSmoothThreshold, std::min(max_sweeps, kSmoothSweeps),
                     true, r.iterations);
  const MeshQuality after = mesh_quality(m);
  r.min_after = after.worst, r.n_inverted_after = after.n_inverted;
  return r;
}

UntangleResult untangle_with_curves_held(const ProjectionTarget& target, quadmesh::QuadMesh& m,
                                         double threshold, int max_sweeps) {
  // The curve vertices join the corners, which untangle never moves.
  quadmesh::QuadMesh held = m;
  std::vector<int> fixed(m.corners.data(), m.corners.data() + m.corners.size());
  for (Eigen::Index v = 0; v < m.V.rows(); ++v)
    if (m.vertex_curve(v) >= 0) fixed.push_back(static_cast<int>(v));
  std::sort(fixed.begin(), fixed.end());
  fixed.erase(std::unique(fixed.begin(), fixed.end()), fixed.end());
  held.corners =
      Eigen::Map<const Eigen::VectorXi>(fixed.data(), static_cast<Eigen::Index>(fixed.size()));
  const UntangleResult r = untangle(target, held, threshold, max_sweeps);
  m.V = held.V;
  return r;
}

}  // namespace specquad::subdivide
