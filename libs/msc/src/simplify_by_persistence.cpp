// Persistence simplification of the discrete gradient: a min-saddle (saddle-max) pair joined by
// exactly one gradient path is cancelled by reversing that path (Forman), cheapest first.
#include <algorithm>
#include <tuple>

#include "cell_values.hpp"
#include "specquad/msc/morse_smale_complex.hpp"

namespace specquad::msc {
namespace {

struct Candidate {
  double persistence;
  int saddle;       // edge
  bool descending;  // with a minimum (true) or a maximum
  int start;        // the edge's vertex or coface where the path starts
  int extremum;     // vertex or face
  bool operator<(const Candidate& o) const {
    return std::tie(persistence, saddle, descending, start) <
           std::tie(o.persistence, o.saddle, o.descending, o.start);
  }
};

void minimum_candidates(const MeshComplex& c, const Eigen::VectorXd& f, const DiscreteGradient& g,
                        int s, std::vector<Candidate>& out) {
  const int a = c.topo.E(s, 0), b = c.topo.E(s, 1);
  const int ma = descend(c, g, a).back(), mb = descend(c, g, b).back();
  if (ma == mb) return;  // two paths to one minimum: not cancellable
  const double value = detail::edge_value(c, f, s);
  for (auto [start, m] : {std::pair{a, ma}, std::pair{b, mb}}) {
    if (c.corner[m] || c.curve_vertex[m] != c.curve_edge[s]) continue;  // stay within strata
    out.push_back({value - f(m), s, true, start, m});
  }
}

void maximum_candidates(const MeshComplex& c, const Eigen::VectorXd& f, const DiscreteGradient& g,
                        int s, std::vector<Candidate>& out) {
  if (c.curve_edge[s] || c.topo.is_boundary(s)) return;  // curve edges never pair with faces
  const int t1 = c.topo.EF(s, 0), t2 = c.topo.EF(s, 1);
  const int M1 = ascend(c, g, t1).back(), M2 = ascend(c, g, t2).back();
  if (M1 == M2) return;
  const double value = detail::edge_value(c, f, s);
  for (auto [start, M] : {std::pair{t1, M1}, std::pair{t2, M2}})
    out.push_back({detail::face_value(c, f, M) - value, s, false, start, M});
}

void reverse_descending(const MeshComplex& c, DiscreteGradient& g, int s, int start) {
  const std::vector<int> path = descend(c, g, start);
  std::vector<int> edges;
  for (std::size_t i = 0; i + 1 < path.size(); ++i) edges.push_back(g.vertex_edge[path[i]]);
  g.vertex_edge[path[0]] = s;
  g.edge_vertex[s] = path[0];
  for (std::size_t i = 0; i < edges.size(); ++i) {
    g.vertex_edge[path[i + 1]] = edges[i];
    g.edge_vertex[edges[i]] = path[i + 1];
  }
}

void reverse_ascending(const MeshComplex& c, DiscreteGradient& g, int s, int start) {
  const std::vector<int> path = ascend(c, g, start);
  std::vector<int> edges;
  for (std::size_t i = 0; i + 1 < path.size(); ++i) edges.push_back(g.face_edge[path[i]]);
  g.face_edge[path[0]] = s;
  g.edge_face[s] = path[0];
  for (std::size_t i = 0; i < edges.size(); ++i) {
    g.face_edge[path[i + 1]] = edges[i];
    g.edge_face[edges[i]] = path[i + 1];
  }
}

/// Re-checks a candidate against the current gradient: its path still ends at its extremum and
/// the saddle's other path ends elsewhere (else reversing would close a cycle).
bool still_cancellable(const MeshComplex& c, const DiscreteGradient& g, const Candidate& k) {
  if (k.descending) {
    const int a = c.topo.E(k.saddle, 0), b = c.topo.E(k.saddle, 1);
    const int other = k.start == a ? b : a;
    return descend(c, g, k.start).back() == k.extremum && descend(c, g, other).back() != k.extremum;
  }
  const int t1 = c.topo.EF(k.saddle, 0), t2 = c.topo.EF(k.saddle, 1);
  const int other = k.start == t1 ? t2 : t1;
  return ascend(c, g, k.start).back() == k.extremum && ascend(c, g, other).back() != k.extremum;
}

}  // namespace

bool cancel_pair(const MeshComplex& c, DiscreteGradient& g, int saddle, int start, bool descending,
                 bool across_strata) {
  const int extremum = descending ? descend(c, g, start).back() : ascend(c, g, start).back();
  const bool strata_differ = c.curve_vertex[extremum] != c.curve_edge[saddle];
  const bool allowed_across = across_strata && !c.curve_edge[saddle] && c.curve_vertex[extremum];
  if (descending && (c.corner[extremum] || (strata_differ && !allowed_across))) return false;
  if (!descending && c.curve_edge[saddle]) return false;
  const Candidate k{0.0, saddle, descending, start, extremum};
  if (!g.edge_critical(saddle) || !still_cancellable(c, g, k)) return false;
  if (descending)
    reverse_descending(c, g, saddle, start);
  else
    reverse_ascending(c, g, saddle, start);
  return true;
}

namespace {

/// Persistences of the candidates divided by the local amplitude at their saddles.
void make_relative(const MeshComplex& c, const Eigen::VectorXd& amplitude,
                   std::vector<Candidate>& cand) {
  for (Candidate& k : cand)
    k.persistence /= std::max(amplitude(c.topo.E(k.saddle, 0)), amplitude(c.topo.E(k.saddle, 1)));
}

}  // namespace

int simplify_by_persistence(const MeshComplex& c, const Eigen::VectorXd& f, double threshold,
                            DiscreteGradient& g, const Eigen::VectorXd* amplitude) {
  int cancelled = 0;
  if (!(threshold > 0)) return 0;
  for (int round = 0; round < 1000; ++round) {
    std::vector<Candidate> cand;
    for (int s = 0; s < c.n_edges(); ++s) {
      if (!g.edge_critical(s)) continue;
      minimum_candidates(c, f, g, s, cand);
      maximum_candidates(c, f, g, s, cand);
    }
    if (amplitude) make_relative(c, *amplitude, cand);
    std::sort(cand.begin(), cand.end());
    // Within a round, a cancellation reroutes every path into its extremum: skip any candidate
    // that shares a saddle or an extremum with one already cancelled; the next round sees them.
    std::vector<char> saddle_used(c.n_edges(), 0), min_used(c.n_vertices(), 0),
        max_used(c.n_faces(), 0);
    int this_round = 0;
    for (const Candidate& k : cand) {
      if (k.persistence >= threshold) break;
      char& ext = k.descending ? min_used[k.extremum] : max_used[k.extremum];
      if (saddle_used[k.saddle] || ext) continue;
      if (!g.edge_critical(k.saddle) || !still_cancellable(c, g, k)) continue;
      if (k.descending)
        reverse_descending(c, g, k.saddle, k.start);
      else
        reverse_ascending(c, g, k.saddle, k.start);
      saddle_used[k.saddle] = ext = 1;
      ++this_round;
    }
    cancelled += this_round;
    if (this_round == 0) break;
  }
  return cancelled;
}

}  // namespace specquad::msc
