#include "specquad/subdivide/untangle.hpp"

#include <algorithm>
#include <cmath>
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
  const double gap_allowed =
      keep_to_surface ? std::max(surface_gap(target, m, inc, v), 0.01 * mean_edge_length(m, inc, v))
                      : 0.0;
  auto consider = [&](const Eigen::Vector3d& p) {
    m.V.row(v) = p.transpose();
    const Local l = around(m, inc, v);
    if (!l.better_than(best_local)) return;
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

/// Scaled Jacobian statistics of the whole mesh: the worst, and how many quads are inverted.
void mesh_quality(const quadmesh::QuadMesh& m, double& worst, int& inverted) {
  worst = 1.0, inverted = 0;
  for (Eigen::Index q = 0; q < m.Q.rows(); ++q) {
    const double s = scaled_jacobian(m, static_cast<int>(q));
    worst = std::min(worst, s);
    inverted += s <= 0;
  }
}

}  // namespace

UntangleResult untangle(const ProjectionTarget& target, quadmesh::QuadMesh& m, double threshold,
                        int max_sweeps) {
  const Incidence inc = incidence(m);
  std::vector<char> fixed(m.V.rows(), 0);
  for (int c : m.corners) fixed[c] = 1;
  UntangleResult r;
  mesh_quality(m, r.min_before, r.n_inverted_before);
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
  double worst_kept = 1.0, worst_free = 1.0;
  int inverted_kept = 0, inverted_free = 0;
  mesh_quality(kept, worst_kept, inverted_kept);
  mesh_quality(m, worst_free, inverted_free);
  // The first keeps the quads closer to the input; it wins unless it leaves more inverted, or
  // its worst quad is clearly worse.
  if (inverted_kept < inverted_free ||
      (inverted_kept == inverted_free && worst_kept >= worst_free - kWorstTolerance)) {
    m.V = kept.V;
    r.n_moves = kept_moves;
    r.iterations = kept_sweeps;
  }
  mesh_quality(m, r.min_after, r.n_inverted_after);
  return r;
}

}  // namespace specquad::subdivide
