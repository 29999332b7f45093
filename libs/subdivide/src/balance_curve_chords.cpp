#include "specquad/subdivide/balance_curve_chords.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <map>
#include <vector>

#include "specquad/spatial/closest_point.hpp"
#include "specquad/subdivide/untangle.hpp"

namespace specquad::subdivide {
namespace {

/// A vertex slides only where one of its chords strays more than kGapTrigger times kGapTolerance
/// of its edges' length from the curve, and only until both are within kGapTolerance (the
/// tolerance of mesh-report's feature alignment): sliding every chord above 1% sheared the curve
/// quads of fandisk's flanks for no gain in distance (mean |angle - 90| 6.6 -> 9.0 degrees).
constexpr double kGapTolerance = 0.01;
constexpr double kGapTrigger = 3.0;
/// How far a curve vertex's interior neighbours follow its slide when it cannot move alone.
constexpr double kFollow = 0.5;

/// One input curve as an ordered polyline with cumulative arc length s (s[0] = 0). A closed
/// curve repeats its first point at the end.
struct Polyline {
  std::vector<Eigen::Vector3d> p;
  std::vector<double> s;
  bool closed = false;
  bool usable = false;
  double length() const { return s.empty() ? 0.0 : s.back(); }
};

/// The polylines of every curve id in `target` (index = curve id; unusable where the curve's
/// edges do not form one simple path or loop).
std::vector<Polyline> curve_polylines(const ProjectionTarget& target) {
  std::map<int, std::map<int, std::vector<int>>> adjacency;  // curve -> vertex -> neighbours
  for (Eigen::Index e = 0; e < target.curve_edges.rows(); ++e) {
    const int c = target.curve_edge_curve(e), a = target.curve_edges(e, 0),
              b = target.curve_edges(e, 1);
    adjacency[c][a].push_back(b);
    adjacency[c][b].push_back(a);
  }
  const int n_curves = adjacency.empty() ? 0 : adjacency.rbegin()->first + 1;
  std::vector<Polyline> out(n_curves);
  const Eigen::MatrixXd& SV = target.surface->V();
  for (const auto& [c, adj] : adjacency) {
    int start = -1;
    bool simple = true;
    for (const auto& [v, nb] : adj) {
      simple = simple && nb.size() <= 2;
      if (nb.size() == 1 && start < 0) start = v;
    }
    if (!simple) continue;
    Polyline& pl = out[c];
    pl.closed = start < 0;
    if (pl.closed) start = adj.begin()->first;
    int prev = -1, cur = start;
    std::size_t visited = 0;
    while (true) {
      pl.p.emplace_back(SV.row(cur));
      ++visited;
      const std::vector<int>& nb = adj.at(cur);
      int next = -1;
      for (int x : nb)
        if (x != prev) next = x;
      if (nb.size() == 2 && nb[0] == nb[1]) next = -1;  // a doubled edge: not simple
      if (next < 0 || next == start) {
        if (next == start) pl.p.emplace_back(SV.row(start));
        break;
      }
      prev = cur, cur = next;
      if (visited > adj.size()) break;
    }
    pl.usable = visited == adj.size() && pl.p.size() >= 2;
    pl.s.assign(1, 0.0);
    for (std::size_t i = 1; i < pl.p.size(); ++i)
      pl.s.push_back(pl.s.back() + (pl.p[i] - pl.p[i - 1]).norm());
    pl.usable = pl.usable && pl.length() > 0;
  }
  return out;
}

/// Arc-length parameter of the point of `pl` closest to x.
double parameter_of(const Polyline& pl, const Eigen::Vector3d& x) {
  double best = std::numeric_limits<double>::infinity(), t = 0.0;
  for (std::size_t i = 0; i + 1 < pl.p.size(); ++i) {
    const Eigen::Vector3d d = pl.p[i + 1] - pl.p[i];
    const double len2 = d.squaredNorm();
    const double u = len2 > 0 ? std::clamp((x - pl.p[i]).dot(d) / len2, 0.0, 1.0) : 0.0;
    const double dist = (pl.p[i] + u * d - x).squaredNorm();
    if (dist < best) best = dist, t = pl.s[i] + u * (pl.s[i + 1] - pl.s[i]);
  }
  return t;
}

/// The point of `pl` at arc length t (wrapped on a closed curve, clamped on an open one).
Eigen::Vector3d point_at(const Polyline& pl, double t) {
  const double L = pl.length();
  t = pl.closed ? t - L * std::floor(t / L) : std::clamp(t, 0.0, L);
  const auto it = std::upper_bound(pl.s.begin(), pl.s.end(), t);
  const std::size_t i =
      std::min<std::size_t>(std::max<std::ptrdiff_t>(it - pl.s.begin() - 1, 0), pl.p.size() - 2);
  const double span = pl.s[i + 1] - pl.s[i];
  const double u = span > 0 ? (t - pl.s[i]) / span : 0.0;
  return pl.p[i] + u * (pl.p[i + 1] - pl.p[i]);
}

/// Largest distance from the curve between arc lengths t0 < t1 (t1 may pass the end of a closed
/// curve) to the chord joining its ends: reached at a polyline vertex, since the distance to a
/// segment is convex along each straight piece.
double chord_gap(const Polyline& pl, double t0, double t1) {
  const Eigen::Vector3d a = point_at(pl, t0), b = point_at(pl, t1);
  const double L = pl.length();
  double gap = 0.0;
  const int laps = pl.closed && t1 > L ? 2 : 1;
  for (int lap = 0; lap < laps; ++lap) {
    const double offset = lap * L;
    auto i = static_cast<std::size_t>(std::upper_bound(pl.s.begin(), pl.s.end(), t0 - offset) -
                                      pl.s.begin());
    for (; i < pl.p.size() && pl.s[i] + offset < t1; ++i)
      gap = std::max(gap, std::sqrt(spatial::squared_distance_to_segment(pl.p[i], a, b)));
  }
  return gap;
}

/// Where vertex v sits between its two curve neighbours: arc lengths ta < tv < tb (unwrapped on
/// a closed curve).
struct Span {
  double ta = 0, tv = 0, tb = 0;
};

/// The span of v between curve neighbours a and b on `pl`; false if v is not between them.
bool span_of(const Polyline& pl, const Eigen::Vector3d& a, const Eigen::Vector3d& v,
             const Eigen::Vector3d& b, Span& sp) {
  double ta = parameter_of(pl, a), tv = parameter_of(pl, v), tb = parameter_of(pl, b);
  if (!pl.closed) {
    if (ta > tb) std::swap(ta, tb);
    sp = {ta, tv, tb};
    return ta < tv && tv < tb;
  }
  const double L = pl.length();
  auto forward = [L](double from, double to) {
    return to - from - L * std::floor((to - from) / L);
  };
  if (forward(ta, tv) > forward(ta, tb)) std::swap(ta, tb);
  sp = {ta, ta + forward(ta, tv), ta + forward(ta, tb)};
  return sp.ta < sp.tv && sp.tv < sp.tb && sp.tb - sp.ta < L;
}

/// Per vertex: its two neighbours along curve edges of its own curve (-1 if not exactly two).
std::vector<std::array<int, 2>> curve_neighbours(const quadmesh::QuadMesh& m) {
  std::vector<std::array<int, 2>> nb(m.V.rows(), {-1, -1});
  std::vector<int> count(m.V.rows(), 0);
  for (Eigen::Index e = 0; e < m.curve_edges.rows(); ++e)
    for (int k = 0; k < 2; ++k) {
      const int v = m.curve_edges(e, k), w = m.curve_edges(e, 1 - k);
      if (m.vertex_curve(v) != m.curve_edge_curve(e)) continue;
      if (count[v] < 2) nb[v][count[v]] = w;
      ++count[v];
    }
  for (Eigen::Index v = 0; v < m.V.rows(); ++v)
    if (count[v] != 2) nb[v] = {-1, -1};
  return nb;
}

/// The scaled Jacobians of the quads in `quads`.
std::vector<double> quality_of(const quadmesh::QuadMesh& m, const std::vector<int>& quads) {
  std::vector<double> s;
  s.reserve(quads.size());
  for (int q : quads) s.push_back(scaled_jacobian(m, q));
  return s;
}

/// Whether every quad keeps at least min(its scaled Jacobian before, min_quality) and none
/// becomes inverted.
bool keeps_quality(const std::vector<double>& before, const std::vector<double>& after,
                   double min_quality) {
  for (std::size_t i = 0; i < before.size(); ++i) {
    if (after[i] <= 0 && before[i] > 0) return false;
    if (after[i] < std::min(before[i], min_quality) - 1e-12) return false;
  }
  return true;
}

}  // namespace

double max_curve_chord_gap(const ProjectionTarget& target, const quadmesh::QuadMesh& m) {
  const std::vector<Polyline> curves = curve_polylines(target);
  double gap = 0.0;
  for (Eigen::Index e = 0; e < m.curve_edges.rows(); ++e) {
    const int c = m.curve_edge_curve(e);
    if (c < 0 || c >= static_cast<int>(curves.size()) || !curves[c].usable) continue;
    const Polyline& pl = curves[c];
    const Eigen::Vector3d a = m.V.row(m.curve_edges(e, 0)), b = m.V.row(m.curve_edges(e, 1));
    double ta = parameter_of(pl, a), tb = parameter_of(pl, b);
    if (ta > tb) std::swap(ta, tb);
    // On a closed curve the edge stands for the shorter of the two arcs.
    const bool around = pl.closed && tb - ta > 0.5 * pl.length();
    gap = std::max(gap, around ? chord_gap(pl, tb, ta + pl.length()) : chord_gap(pl, ta, tb));
  }
  return gap;
}

ChordBalance balance_curve_chords(const ProjectionTarget& target, quadmesh::QuadMesh& m,
                                  double min_quality, int max_sweeps) {
  ChordBalance r;
  r.max_gap_before = r.max_gap_after = max_curve_chord_gap(target, m);
  const std::vector<Polyline> curves = curve_polylines(target);
  const std::vector<std::array<int, 2>> nb = curve_neighbours(m);
  std::vector<char> corner(m.V.rows(), 0);
  for (int c : m.corners) corner[c] = 1;
  std::vector<std::vector<int>> quads(m.V.rows());
  for (Eigen::Index q = 0; q < m.Q.rows(); ++q)
    for (int k = 0; k < 4; ++k) quads[m.Q(q, k)].push_back(static_cast<int>(q));
  for (int sweep = 0; sweep < max_sweeps; ++sweep) {
    int moved = 0;
    for (Eigen::Index v = 0; v < m.V.rows(); ++v) {
      const int c = m.vertex_curve(v);
      if (corner[v] || nb[v][0] < 0 || c >= static_cast<int>(curves.size()) || !curves[c].usable)
        continue;
      const Polyline& pl = curves[c];
      Span sp;
      if (!span_of(pl, m.V.row(nb[v][0]), m.V.row(v), m.V.row(nb[v][1]), sp)) continue;
      auto cost = [&](double t) {
        return std::max(chord_gap(pl, sp.ta, t), chord_gap(pl, t, sp.tb));
      };
      const Eigen::Vector3d old = m.V.row(v);
      // v's interior edge neighbours may follow it half-way (projected onto the surface), so
      // that its quads are sheared less; every quad around v or them is judged.
      std::vector<int> followers, judged = quads[v];
      for (int q : quads[v])
        for (int k = 0; k < 4; ++k) {
          const int w = m.Q(q, k);
          const bool edge_neighbour = m.Q(q, (k + 1) % 4) == v || m.Q(q, (k + 3) % 4) == v;
          if (edge_neighbour && m.vertex_curve(w) < 0 && !corner[w]) followers.push_back(w);
        }
      std::sort(followers.begin(), followers.end());
      followers.erase(std::unique(followers.begin(), followers.end()), followers.end());
      for (int w : followers) judged.insert(judged.end(), quads[w].begin(), quads[w].end());
      std::sort(judged.begin(), judged.end());
      judged.erase(std::unique(judged.begin(), judged.end()), judged.end());
      const std::vector<double> before = quality_of(m, judged);
      std::vector<Eigen::Vector3d> follower_old;
      for (int w : followers) follower_old.emplace_back(m.V.row(w));
      std::vector<Eigen::Vector3d> follower_best = follower_old;
      auto restore = [&]() {
        m.V.row(v) = old.transpose();
        for (std::size_t i = 0; i < followers.size(); ++i)
          m.V.row(followers[i]) = follower_old[i].transpose();
      };
      // Places v at arc length `cand`, alone (drag 0) or with its followers; true if the
      // quality holds, leaving the mesh so.
      auto place = [&](double cand, double drag) {
        const Eigen::Vector3d x = point_at(pl, cand);
        m.V.row(v) = x.transpose();
        for (std::size_t i = 0; i < followers.size(); ++i)
          m.V.row(followers[i]) =
              drag == 0.0
                  ? follower_old[i].transpose()
                  : target.surface->closest(follower_old[i] + drag * (x - old)).point.transpose();
        return keeps_quality(before, quality_of(m, judged), min_quality);
      };
      double t = sp.tv, best = cost(t);
      const double width = sp.tb - sp.ta;
      const double enough = kGapTolerance * 0.5 *
                            ((m.V.row(nb[v][0]) - old.transpose()).norm() +
                             (m.V.row(nb[v][1]) - old.transpose()).norm());
      if (best <= enough * kGapTrigger) continue;
      for (double step = 0.25 * width; step >= width / 64.0; step *= 0.5)
        for (bool improved = true; improved && best > enough;) {
          improved = false;
          for (double cand : {t - step, t + step}) {
            if (cand <= sp.ta + 0.05 * width || cand >= sp.tb - 0.05 * width) continue;
            const double x = cost(cand);
            if (x >= best - 0.01 * (best - enough)) continue;  // not worth a move
            for (double drag : {0.0, kFollow})
              if (place(cand, drag)) {
                t = cand, best = x, improved = true;
                for (std::size_t i = 0; i < followers.size(); ++i)
                  follower_best[i] = m.V.row(followers[i]).transpose();
                break;
              }
            restore();
            if (improved) break;
          }
        }
      if (t != sp.tv) {
        m.V.row(v) = point_at(pl, t).transpose();
        for (std::size_t i = 0; i < followers.size(); ++i)
          m.V.row(followers[i]) = follower_best[i].transpose();
        ++moved;
      }
    }
    r.n_moves += moved;
    if (moved == 0) break;
  }
  r.max_gap_after = max_curve_chord_gap(target, m);
  return r;
}

}  // namespace specquad::subdivide
