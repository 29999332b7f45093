#include "curve_polyline.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

#include "specquad/spatial/closest_point.hpp"

namespace specquad::subdivide::detail {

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

}  // namespace specquad::subdivide::detail
