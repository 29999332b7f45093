// Manifoldness and orientation of a triangle list (see clean_mesh_parts.hpp).

#include <algorithm>
#include <array>
#include <numeric>
#include <tuple>
#include <utility>

#include "clean_mesh_parts.hpp"
#include "specquad/core/disjoint_sets.hpp"

namespace specquad::mesh::detail {

namespace {

/// A directed edge of a face: (min, max) of its ends, the face, and its slot (edge from corner
/// `slot` to corner `slot+1`).
struct HalfEdge {
  int lo, hi, face, slot;
  bool operator<(const HalfEdge& o) const {
    return std::tie(lo, hi, face, slot) < std::tie(o.lo, o.hi, o.face, o.slot);
  }
};

std::vector<HalfEdge> sorted_half_edges(const std::vector<Triangle>& tris) {
  std::vector<HalfEdge> h;
  h.reserve(3 * tris.size());
  for (int f = 0; f < static_cast<int>(tris.size()); ++f)
    for (int k = 0; k < 3; ++k) {
      const int a = tris[f][k], b = tris[f][(k + 1) % 3];
      h.push_back({std::min(a, b), std::max(a, b), f, k});
    }
  std::sort(h.begin(), h.end());
  return h;
}

/// Calls visit(first, count) for each run of half-edges on the same undirected edge.
template <class Visit>
void for_each_edge(const std::vector<HalfEdge>& h, Visit visit) {
  for (std::size_t i = 0; i < h.size();) {
    std::size_t j = i + 1;
    while (j < h.size() && h[j].lo == h[i].lo && h[j].hi == h[i].hi) ++j;
    visit(i, j - i);
    i = j;
  }
}

int tail(const std::vector<Triangle>& tris, const HalfEdge& e) {
  return tris[e.face][e.slot];
}

int corner_of(const std::vector<Triangle>& tris, int face, int vertex) {
  for (int k = 0; k < 3; ++k)
    if (tris[face][k] == vertex) return 3 * face + k;
  return 3 * face;
}

}  // namespace

ManifoldDefects find_manifold_defects(const std::vector<Triangle>& tris, int n_vertices) {
  ManifoldDefects d;
  const std::vector<HalfEdge> h = sorted_half_edges(tris);
  // Corners (3f+k) around a vertex are joined across each manifold interior edge.
  DisjointSets fans_of(static_cast<int>(3 * tris.size()));
  for_each_edge(h, [&](std::size_t i, std::size_t n) {
    if (n > 2) {
      NonManifoldEdge e{h[i].lo, h[i].hi, {}};
      for (std::size_t j = i; j < i + n; ++j) e.faces.push_back(h[j].face);
      d.edges.push_back(std::move(e));
    } else if (n == 2) {
      const int f = h[i].face, g = h[i + 1].face;
      for (int v : {h[i].lo, h[i].hi}) fans_of.unite(corner_of(tris, f, v), corner_of(tris, g, v));
    }
  });
  std::vector<std::pair<int, int>> fans;  // (vertex, fan root)
  fans.reserve(3 * tris.size());
  for (int c = 0; c < static_cast<int>(3 * tris.size()); ++c)
    fans.emplace_back(tris[c / 3][c % 3], fans_of.find(c));
  std::sort(fans.begin(), fans.end());
  fans.erase(std::unique(fans.begin(), fans.end()), fans.end());
  for (std::size_t i = 0; i < fans.size();) {
    std::size_t j = i + 1;
    while (j < fans.size() && fans[j].first == fans[i].first) ++j;
    if (j - i > 1 && fans[i].first < n_vertices)
      d.vertices.push_back({fans[i].first, static_cast<int>(j - i)});
    i = j;
  }
  return d;
}

std::optional<OrientationConflict> find_orientation_conflict(const std::vector<Triangle>& tris) {
  const std::vector<HalfEdge> h = sorted_half_edges(tris);
  std::optional<OrientationConflict> conflict;
  for_each_edge(h, [&](std::size_t i, std::size_t n) {
    if (conflict || n != 2) return;
    const int from = tail(tris, h[i]);
    if (from == tail(tris, h[i + 1])) {
      const int to = from == h[i].lo ? h[i].hi : h[i].lo;
      conflict = OrientationConflict{from, to, h[i].face, h[i + 1].face};
    }
  });
  return conflict;
}

Orientation orient_consistently(const std::vector<Triangle>& tris) {
  const int n = static_cast<int>(tris.size());
  // Neighbours across manifold edges, with whether the pair traverses the edge the same way.
  std::vector<std::array<int, 3>> links;  // face, neighbour, same direction
  const std::vector<HalfEdge> h = sorted_half_edges(tris);
  for_each_edge(h, [&](std::size_t i, std::size_t count) {
    if (count != 2) return;
    const int same = tail(tris, h[i]) == tail(tris, h[i + 1]) ? 1 : 0;
    links.push_back({h[i].face, h[i + 1].face, same});
    links.push_back({h[i + 1].face, h[i].face, same});
  });
  std::sort(links.begin(), links.end());
  std::vector<int> offsets(n + 1, 0);
  for (const auto& l : links) ++offsets[l[0] + 1];
  std::partial_sum(offsets.begin(), offsets.end(), offsets.begin());

  Orientation o;
  o.flip.assign(n, 0);
  std::vector<char> seen(n, 0);
  for (int seed = 0; seed < n; ++seed) {
    if (seen[seed]) continue;
    std::vector<int> component{seed};
    seen[seed] = 1;
    for (std::size_t q = 0; q < component.size(); ++q) {
      const int f = component[q];
      for (int k = offsets[f]; k < offsets[f + 1]; ++k) {
        const int g = links[k][1];
        const char wanted = static_cast<char>(o.flip[f] ^ links[k][2]);
        if (!seen[g]) {
          seen[g] = 1;
          o.flip[g] = wanted;
          component.push_back(g);
        } else if (o.flip[g] != wanted && o.orientable) {
          o.orientable = false;
          o.stuck_face = g;
        }
      }
    }
    const auto flips =
        std::count_if(component.begin(), component.end(), [&](int f) { return o.flip[f] != 0; });
    if (2 * flips > static_cast<std::ptrdiff_t>(component.size()))
      for (int f : component) o.flip[f] = static_cast<char>(!o.flip[f]);
  }
  o.flipped = std::count(o.flip.begin(), o.flip.end(), 1);
  return o;
}

}  // namespace specquad::mesh::detail
