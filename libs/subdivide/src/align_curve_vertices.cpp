#include "specquad/subdivide/align_curve_vertices.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <tuple>
#include <utility>
#include <vector>

#include "curve_polyline.hpp"
#include "curve_slide.hpp"
#include "specquad/spatial/closest_point.hpp"

namespace specquad::subdivide {
namespace {

using detail::Polyline;

/// mesh-report's tolerance: a point of a curve is aligned within this fraction of its edge's
/// length from the edge.
constexpr double kTolerance = 0.01;
/// Samples per piece of polyline when measuring aligned length (mesh-report takes 4 per input
/// curve edge; the pieces here are often parts of one).
constexpr int kSamplesPerPiece = 8;
/// A vertex may move at most this fraction of its curve edges either side.
constexpr double kWindow = 0.4;
/// A new chord may stray from its curve by at most kTolerance of its length, or by the largest
/// gap of the old chords next to it if that is more: gaps may move along the curve but not grow.
/// Without it aligning cuts across bends (beetle's Hausdorff distance 0.30% -> 0.79%); allowing
/// 3% of the chord (the chord balance's trigger) aligns more on fandisk (0.80 against 0.77) but
/// spaces a smooth arc unevenly for it (disk's Hausdorff distance 0.12% -> 0.24%).
/// Charge per unit of arc length moved, in units of aligned length: breaks ties towards staying.
constexpr double kMoveCharge = 0.01;
/// Candidates per vertex (the nearest polyline vertices to it).
constexpr std::size_t kMaxCandidates = 32;
/// How far a curve vertex's interior neighbours follow it when it cannot move alone.
constexpr double kFollow = 0.5;

/// Arc length from `from` forward to `to` on a closed curve of length L, in [0, L).
double forward(double from, double to, double L) {
  return to - from - L * std::floor((to - from) / L);
}

/// Length of the curve between arc lengths lo < hi of pl (within [0, L]) lying within `tol` of
/// the segment a-b.
double aligned_piecewise(const Polyline& pl, double lo, double hi, const Eigen::Vector3d& a,
                         const Eigen::Vector3d& b, double tol) {
  double total = 0.0;
  auto i = static_cast<std::size_t>(std::upper_bound(pl.s.begin(), pl.s.end(), lo) - pl.s.begin());
  i = std::min(i == 0 ? 0 : i - 1, pl.p.size() - 2);
  for (; i + 1 < pl.p.size() && pl.s[i] < hi; ++i) {
    const double t0 = std::max(lo, pl.s[i]), t1 = std::min(hi, pl.s[i + 1]);
    const double span = pl.s[i + 1] - pl.s[i];
    if (t1 <= t0 || span <= 0) continue;
    const double piece = (t1 - t0) / kSamplesPerPiece;
    for (int k = 0; k < kSamplesPerPiece; ++k) {
      const double u = (t0 + (k + 0.5) * piece - pl.s[i]) / span;
      const Eigen::Vector3d q = pl.p[i] + u * (pl.p[i + 1] - pl.p[i]);
      if (spatial::squared_distance_to_segment(q, a, b) <= tol * tol) total += piece;
    }
  }
  return total;
}

/// Length of the curve between arc lengths a < b (b may pass the end of a closed curve) within
/// kTolerance of the chord's length from the chord joining its ends.
double aligned_length(const Polyline& pl, double a, double b) {
  const Eigen::Vector3d pa = detail::point_at(pl, a), pb = detail::point_at(pl, b);
  const double tol = kTolerance * (pb - pa).norm();
  const double L = pl.length();
  if (!pl.closed) return aligned_piecewise(pl, a, b, pa, pb, tol);
  const double lap = L * std::floor(a / L);
  a -= lap, b -= lap;
  if (b <= L) return aligned_piecewise(pl, a, b, pa, pb, tol);
  return aligned_piecewise(pl, a, L, pa, pb, tol) + aligned_piecewise(pl, 0.0, b - L, pa, pb, tol);
}

/// A run of vertices along one curve: the first and last fixed, the others free to slide, with
/// their arc lengths t increasing (unwrapped on a closed curve).
struct Chain {
  int curve = -1;
  std::vector<int> v;
  std::vector<double> t;
};

/// Whether v may slide along curve c: not a corner, with exactly two curve neighbours on c.
bool slides(const quadmesh::QuadMesh& m, const std::vector<std::array<int, 2>>& nb,
            const std::vector<char>& corner, int v, int c) {
  return !corner[v] && nb[v][0] >= 0 && m.vertex_curve(v) == c;
}

/// The arc lengths of chain.v on its curve, increasing; false if the vertices are not in order
/// along it.
bool parameterise(const Polyline& pl, const quadmesh::QuadMesh& m, Chain& chain) {
  const std::size_t n = chain.v.size();
  std::vector<double> raw(n);
  for (std::size_t i = 0; i < n; ++i) raw[i] = detail::parameter_of(pl, m.V.row(chain.v[i]));
  const double L = pl.length();
  const bool loop = chain.v.front() == chain.v.back();
  if (!pl.closed) {
    if (raw.back() < raw.front()) {
      std::reverse(chain.v.begin(), chain.v.end());
      std::reverse(raw.begin(), raw.end());
    }
    chain.t = raw;
  } else {
    if (forward(raw[0], raw[1], L) > forward(raw[1], raw[0], L)) {
      std::reverse(chain.v.begin(), chain.v.end());
      std::reverse(raw.begin(), raw.end());
    }
    chain.t.assign(1, raw[0]);
    for (std::size_t i = 1; i < n; ++i)
      chain.t.push_back(loop && i + 1 == n ? raw[0] + L
                                           : chain.t.back() + forward(raw[i - 1], raw[i], L));
    if (chain.t.back() - chain.t.front() > L * (1 + 1e-9)) return false;
  }
  for (std::size_t i = 1; i < n; ++i)
    if (!(chain.t[i] > chain.t[i - 1])) return false;
  return true;
}

/// The chains of sliding vertices of `m`, each between two fixed vertices of its curve (on a
/// closed curve without any, its lowest-numbered vertex is both ends).
std::vector<Chain> curve_chains(const quadmesh::QuadMesh& m, const std::vector<Polyline>& curves,
                                const std::vector<std::array<int, 2>>& nb,
                                const std::vector<char>& corner) {
  std::vector<Chain> chains;
  std::vector<char> visited(m.V.rows(), 0);
  const auto n_vertices = static_cast<std::size_t>(m.V.rows());
  auto step = [&](int prev, int cur) { return nb[cur][0] == prev ? nb[cur][1] : nb[cur][0]; };
  for (int v = 0; v < m.V.rows(); ++v) {
    const int c = m.vertex_curve(v);
    if (visited[v] || c < 0 || c >= static_cast<int>(curves.size()) || !curves[c].usable ||
        !slides(m, nb, corner, v, c))
      continue;
    // Walk back to a fixed vertex (or round a loop), then forward to the other end.
    int prev = v, cur = nb[v][0];
    for (std::size_t k = 0; cur != v && slides(m, nb, corner, cur, c) && k < n_vertices; ++k)
      std::tie(prev, cur) = std::pair{cur, step(prev, cur)};
    Chain chain{c, {}, {}};
    if (cur == v) {  // a loop: start at its lowest-numbered vertex
      int lowest = v;
      for (int w = nb[v][0], p = v; w != v; std::tie(p, w) = std::pair{w, step(p, w)})
        lowest = std::min(lowest, w);
      prev = lowest, cur = nb[lowest][0];
      chain.v = {lowest};
    } else {
      chain.v = {cur};
      std::swap(prev, cur);  // now prev = the fixed end, cur = the first sliding vertex
    }
    for (std::size_t k = 0; k < n_vertices; ++k) {
      chain.v.push_back(cur);
      if (cur == chain.v.front() || !slides(m, nb, corner, cur, c)) break;
      visited[cur] = 1;
      std::tie(prev, cur) = std::pair{cur, step(prev, cur)};
    }
    visited[v] = 1;
    if (chain.v.size() >= 3 && parameterise(curves[c], m, chain)) chains.push_back(chain);
  }
  return chains;
}

/// Arc lengths of pl's vertices strictly between lo and hi (unwrapped on a closed curve).
std::vector<double> vertices_between(const Polyline& pl, double lo, double hi) {
  std::vector<double> out;
  const double L = pl.length();
  const int first_lap = pl.closed ? static_cast<int>(std::floor(lo / L)) : 0;
  const int last_lap = pl.closed ? static_cast<int>(std::floor(hi / L)) : 0;
  for (int lap = first_lap; lap <= last_lap; ++lap) {
    const double offset = lap * L;
    auto it = std::upper_bound(pl.s.begin(), pl.s.end(), lo - offset);
    for (; it != pl.s.end() && *it + offset < hi; ++it)
      if (*it + offset > lo) out.push_back(*it + offset);
  }
  return out;
}

/// The new arc lengths of a chain's vertices (dynamic programming over candidates; see the
/// header). `pinned[v]`: v keeps its place.
std::vector<double> best_positions(const Polyline& pl, const Chain& chain,
                                   const std::vector<char>& pinned) {
  const std::size_t n = chain.v.size();
  std::vector<std::vector<double>> cand(n);
  for (std::size_t i = 0; i < n; ++i) {
    cand[i] = {chain.t[i]};
    if (i == 0 || i + 1 == n || pinned[chain.v[i]]) continue;
    const double lo = chain.t[i] - kWindow * (chain.t[i] - chain.t[i - 1]);
    const double hi = chain.t[i] + kWindow * (chain.t[i + 1] - chain.t[i]);
    std::vector<double> near = vertices_between(pl, lo, hi);
    std::sort(near.begin(), near.end(), [&](double a, double b) {
      return std::abs(a - chain.t[i]) < std::abs(b - chain.t[i]);
    });
    if (near.size() > kMaxCandidates) near.resize(kMaxCandidates);
    cand[i].insert(cand[i].end(), near.begin(), near.end());
  }
  std::vector<double> old_gaps(n, 0.0);  // [i]: of the chord from vertex i - 1 to i
  for (std::size_t i = 1; i < n; ++i)
    old_gaps[i] = detail::chord_gap(pl, chain.t[i - 1], chain.t[i]);
  std::vector<std::vector<double>> value(n);
  std::vector<std::vector<std::size_t>> from(n);
  value[0] = {0.0};
  from[0] = {0};
  for (std::size_t i = 1; i < n; ++i) {
    value[i].assign(cand[i].size(), -std::numeric_limits<double>::infinity());
    from[i].assign(cand[i].size(), 0);
    // The largest gap of the old chords next to this one: a gap may move along the curve, not
    // grow.
    double old_gap = 0.0;
    for (std::size_t e = std::max<std::size_t>(i, 2) - 1; e <= std::min(i + 1, n - 1); ++e)
      old_gap = std::max(old_gap, old_gaps[e]);
    for (std::size_t k = 0; k < cand[i].size(); ++k) {
      const double charge = kMoveCharge * std::abs(cand[i][k] - chain.t[i]);
      for (std::size_t j = 0; j < cand[i - 1].size(); ++j) {
        const double a = cand[i - 1][j], b = cand[i][k];
        const bool stays = j == 0 && k == 0;  // the old chord is always allowed
        if (!stays) {
          const double chord = (detail::point_at(pl, b) - detail::point_at(pl, a)).norm();
          if (detail::chord_gap(pl, a, b) > std::max(old_gap, kTolerance * chord)) continue;
        }
        const double x = value[i - 1][j] + aligned_length(pl, a, b) - charge;
        if (x > value[i][k]) value[i][k] = x, from[i][k] = j;
      }
    }
  }
  std::vector<double> t(n);
  std::size_t k = 0;
  for (std::size_t i = n; i-- > 0;) {
    t[i] = cand[i][k];
    k = from[i][k];
  }
  return t;
}

}  // namespace

double curve_alignment(const ProjectionTarget& target, const quadmesh::QuadMesh& m) {
  const std::vector<Polyline> curves = detail::curve_polylines(target);
  double aligned = 0.0, total = 0.0;
  for (Eigen::Index e = 0; e < m.curve_edges.rows(); ++e) {
    const int c = m.curve_edge_curve(e);
    if (c < 0 || c >= static_cast<int>(curves.size()) || !curves[c].usable) continue;
    const Polyline& pl = curves[c];
    double ta = detail::parameter_of(pl, m.V.row(m.curve_edges(e, 0)));
    double tb = detail::parameter_of(pl, m.V.row(m.curve_edges(e, 1)));
    if (ta > tb) std::swap(ta, tb);
    // On a closed curve the edge stands for the shorter of the two arcs.
    if (pl.closed && tb - ta > 0.5 * pl.length())
      std::tie(ta, tb) = std::pair{tb, ta + pl.length()};
    aligned += aligned_length(pl, ta, tb);
    total += tb - ta;
  }
  return total > 0 ? std::min(1.0, aligned / total) : 1.0;  // (rounding of the pieces)
}

CurveAlignment align_curve_vertices(const ProjectionTarget& target, quadmesh::QuadMesh& m,
                                    double min_quality, int max_rounds) {
  CurveAlignment r;
  r.aligned_before = r.aligned_after = curve_alignment(target, m);
  const std::vector<Polyline> curves = detail::curve_polylines(target);
  const std::vector<std::array<int, 2>> nb = detail::curve_neighbours(m);
  const detail::VertexNeighbourhoods around = detail::vertex_neighbourhoods(m);
  std::vector<char> pinned(m.V.rows(), 0);
  for (int round = 0; round < max_rounds; ++round) {
    int moved = 0;
    for (const Chain& chain : curve_chains(m, curves, nb, around.corner)) {
      const Polyline& pl = curves[chain.curve];
      const std::vector<double> t = best_positions(pl, chain, pinned);
      for (std::size_t i = 1; i + 1 < chain.v.size(); ++i) {
        if (t[i] == chain.t[i]) continue;
        detail::CurveSlide slide(target, m, around, chain.v[i], min_quality);
        const Eigen::Vector3d x = detail::point_at(pl, t[i]);
        if (slide.place(x, 0.0) || slide.place(x, kFollow)) {
          slide.keep();
          ++moved;
        } else {
          pinned[chain.v[i]] = 1;
        }
        slide.restore_kept();
      }
    }
    r.n_moves += moved;
    if (moved == 0) break;
  }
  r.aligned_after = curve_alignment(target, m);
  return r;
}

}  // namespace specquad::subdivide
