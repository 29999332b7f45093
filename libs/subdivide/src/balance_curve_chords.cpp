#include "specquad/subdivide/balance_curve_chords.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <map>
#include <vector>

#include "curve_polyline.hpp"
#include "curve_slide.hpp"

namespace specquad::subdivide {
namespace {

using detail::chord_gap;
using detail::curve_neighbours;
using detail::curve_polylines;
using detail::parameter_of;
using detail::point_at;
using detail::Polyline;

/// A vertex slides only where one of its chords strays more than kGapTrigger times kGapTolerance
/// of its edges' length from the curve, and only until both are within kGapTolerance (the
/// tolerance of mesh-report's feature alignment): sliding every chord above 1% sheared the curve
/// quads of fandisk's flanks for no gain in distance (mean |angle - 90| 6.6 -> 9.0 degrees).
constexpr double kGapTolerance = 0.01;
constexpr double kGapTrigger = 3.0;
/// How far a curve vertex's interior neighbours follow its slide when it cannot move alone.
constexpr double kFollow = 0.5;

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
  const detail::VertexNeighbourhoods around = detail::vertex_neighbourhoods(m);
  const std::vector<char>& corner = around.corner;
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
      // that its quads are sheared less.
      detail::CurveSlide slide(target, m, around, static_cast<int>(v), min_quality);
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
              if (slide.place(point_at(pl, cand), drag)) {
                t = cand, best = x, improved = true;
                slide.keep();
                break;
              }
            slide.restore_kept();
            if (improved) break;
          }
        }
      if (t != sp.tv) ++moved;
    }
    r.n_moves += moved;
    if (moved == 0) break;
  }
  r.max_gap_after = max_curve_chord_gap(target, m);
  return r;
}

}  // namespace specquad::subdivide
