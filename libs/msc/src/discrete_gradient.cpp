#include "specquad/msc/discrete_gradient.hpp"

#include <algorithm>
#include <numeric>
#include <tuple>

namespace specquad::msc {
namespace {

/// A cell of a lower star in the order of Robins et al.: edges (v,u) by rank u, faces (v,u,w) by
/// (max rank, min rank) of u and w; an edge precedes the faces it bounds.
struct StarCell {
  int first, second;  // ranks; second = -1 for an edge
  int id;
  bool is_face;
  bool operator>(const StarCell& o) const {
    return std::tie(first, second, is_face, id) > std::tie(o.first, o.second, o.is_face, o.id);
  }
};
/// A min-heap over a reused buffer (lower stars are small; this avoids an allocation per vertex).
class MinQueue {
 public:
  void clear() { heap_.clear(); }
  bool empty() const { return heap_.empty(); }
  const StarCell& top() const { return heap_.front(); }
  void push(const StarCell& c) {
    heap_.push_back(c);
    std::push_heap(heap_.begin(), heap_.end(), std::greater<StarCell>());
  }
  void pop() {
    std::pop_heap(heap_.begin(), heap_.end(), std::greater<StarCell>());
    heap_.pop_back();
  }

 private:
  std::vector<StarCell> heap_;
};

/// Incidence lists in CSR form: the edges and faces around each vertex.
struct Stars {
  std::vector<int> edge_start, edges, face_start, faces;
};

void csr_fill(int n, const std::vector<int>& owner_of, int items_per, std::vector<int>& start,
              std::vector<int>& items) {
  start.assign(static_cast<std::size_t>(n) + 1, 0);
  for (int v : owner_of) ++start[v + 1];
  for (int v = 0; v < n; ++v) start[v + 1] += start[v];
  items.resize(owner_of.size());
  std::vector<int> fill(start.begin(), start.end() - 1);
  for (std::size_t k = 0; k < owner_of.size(); ++k)
    items[fill[owner_of[k]]++] = static_cast<int>(k) / items_per;
}

Stars vertex_stars(const MeshComplex& c) {
  Stars s;
  std::vector<int> owner;
  owner.reserve(static_cast<std::size_t>(c.n_edges()) * 2);
  for (int e = 0; e < c.n_edges(); ++e)
    owner.push_back(c.topo.E(e, 0)), owner.push_back(c.topo.E(e, 1));
  csr_fill(c.n_vertices(), owner, 2, s.edge_start, s.edges);
  owner.clear();
  for (int f = 0; f < c.n_faces(); ++f)
    for (int k = 0; k < 3; ++k) owner.push_back(c.F(f, k));
  csr_fill(c.n_vertices(), owner, 3, s.face_start, s.faces);
  return s;
}

class LowerStar {
 public:
  LowerStar(const MeshComplex& c, const std::vector<int>& rank, DiscreteGradient& g,
            std::vector<char>& done)
      : c_(c), rank_(rank), g_(g), done_(done) {}

  void process(int v, const Stars& stars) {
    v_ = v;
    edges_.clear();
    faces_.clear();
    for (int k = stars.edge_start[v]; k < stars.edge_start[v + 1]; ++k) {
      const int e = stars.edges[k];
      if (rank_[c_.other_vertex(e, v)] < rank_[v]) edges_.push_back(e);
    }
    for (int k = stars.face_start[v]; k < stars.face_start[v + 1]; ++k) {
      const int f = stars.faces[k];
      bool lower = true;
      for (int k = 0; k < 3; ++k) lower &= (c_.F(f, k) == v || rank_[c_.F(f, k)] < rank_[v]);
      if (lower) faces_.push_back(f), face_star_[f] = v;
    }
    pair_vertex();
    pair_rest();
  }

 private:
  StarCell edge_cell(int e) const { return {rank_[c_.other_vertex(e, v_)], -1, e, false}; }
  StarCell face_cell(int f) const {
    int a = -1, b = -1;
    for (int k = 0; k < 3; ++k)
      if (c_.F(f, k) != v_) (a < 0 ? a : b) = rank_[c_.F(f, k)];
    return {std::max(a, b), std::min(a, b), f, true};
  }
  /// The two edges of face f at v.
  std::pair<int, int> edges_at_v(int f) const {
    int a = -1, b = -1;
    for (int k = 0; k < 3; ++k) {
      const int e = c_.topo.FE(f, k);
      if (c_.topo.E(e, 0) == v_ || c_.topo.E(e, 1) == v_) (a < 0 ? a : b) = e;
    }
    return {a, b};
  }
  int unclassified_faces(int f) const {
    const auto [a, b] = edges_at_v(f);
    return !done_[a] + !done_[b];
  }

  /// The vertex pairs with its steepest lower edge; on a curve only curve edges qualify and the
  /// remaining lower curve edges are critical (1D maxima: saddles on the curve); corners stay
  /// critical with all their lower curve edges.
  void pair_vertex() {
    const bool on_curve = c_.curve_vertex[v_];
    int best = -1;
    for (int e : edges_)
      if ((!on_curve || c_.curve_edge[e]) &&
          (best < 0 || edge_cell(e).first < edge_cell(best).first))
        best = e;
    if (c_.corner[v_]) best = -1;
    if (best >= 0) {
      g_.vertex_edge[v_] = best;
      g_.edge_vertex[best] = v_;
    }
    for (int e : edges_)
      if (c_.curve_edge[e] || e == best) done_[e] = 1;
  }

  /// Robins et al.'s queues over the remaining (non-curve) edges and the faces.
  void pair_rest() {
    MinQueue& zero = zero_;
    MinQueue& one = one_;
    zero.clear();
    one.clear();
    for (int e : edges_)
      if (!done_[e]) zero.push(edge_cell(e));
    for (int f : faces_)
      if (unclassified_faces(f) == 1) one.push(face_cell(f));
    while (!zero.empty() || !one.empty()) {
      while (!one.empty()) {
        const StarCell t = one.top();
        one.pop();
        if (face_done_[t.id]) continue;
        if (unclassified_faces(t.id) == 0) {
          zero.push(t);
          continue;
        }
        const auto [a, b] = edges_at_v(t.id);
        const int e = done_[a] ? b : a;
        g_.edge_face[e] = t.id;
        g_.face_edge[t.id] = e;
        done_[e] = 1;
        face_done_[t.id] = 1;
        push_cofaces(e, one);
      }
      while (!zero.empty()) {
        const StarCell c = zero.top();
        zero.pop();
        if (c.is_face ? face_done_[c.id] : done_[c.id]) continue;
        // Critical: nothing to pair it with.
        if (c.is_face)
          face_done_[c.id] = 1;
        else {
          done_[c.id] = 1;
          push_cofaces(c.id, one);
        }
        break;
      }
    }
  }

  void push_cofaces(int e, MinQueue& one) {
    for (int k = 0; k < 2; ++k) {
      const int f = c_.topo.EF(e, k);
      if (f < 0 || face_done_[f]) continue;
      if (face_star_[f] != v_) continue;  // not in this lower star
      if (unclassified_faces(f) == 1) one.push(face_cell(f));
    }
  }

 public:
  std::vector<char> face_done_;
  std::vector<int> face_star_;  ///< the vertex whose lower star a face is in (set when visited)

 private:
  const MeshComplex& c_;
  const std::vector<int>& rank_;
  DiscreteGradient& g_;
  std::vector<char>& done_;
  int v_ = -1;
  std::vector<int> edges_, faces_;
  MinQueue zero_, one_;
};

}  // namespace

std::vector<int> vertex_ranks(const Eigen::VectorXd& f) {
  std::vector<int> order(static_cast<std::size_t>(f.size()));
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(),
            [&](int a, int b) { return f(a) != f(b) ? f(a) < f(b) : a < b; });
  std::vector<int> rank(order.size());
  for (std::size_t k = 0; k < order.size(); ++k) rank[order[k]] = static_cast<int>(k);
  return rank;
}

DiscreteGradient discrete_gradient(const MeshComplex& c, const std::vector<int>& rank) {
  DiscreteGradient g;
  g.vertex_edge.assign(c.n_vertices(), -1);
  g.edge_vertex.assign(c.n_edges(), -1);
  g.edge_face.assign(c.n_edges(), -1);
  g.face_edge.assign(c.n_faces(), -1);
  const Stars stars = vertex_stars(c);
  std::vector<char> edge_done(c.n_edges(), 0);
  LowerStar star(c, rank, g, edge_done);
  star.face_done_.assign(c.n_faces(), 0);
  star.face_star_.assign(c.n_faces(), -1);
  for (int v = 0; v < c.n_vertices(); ++v) star.process(v, stars);
  return g;
}

}  // namespace specquad::msc
