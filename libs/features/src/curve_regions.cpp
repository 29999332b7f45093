#include "specquad/features/curve_regions.hpp"

#include "specquad/core/disjoint_sets.hpp"

namespace specquad::features {

std::vector<int> curve_of_edges(const mesh::EdgeTopology& topo, const FeatureGraph& g) {
  std::vector<int> curve(static_cast<std::size_t>(topo.E.rows()), -1);
  for (Eigen::Index k = 0; k < g.curve_edges.rows(); ++k) {
    const int e = topo.find(g.curve_edges(k, 0), g.curve_edges(k, 1));
    if (e >= 0) curve[e] = g.edge_curve(k);
  }
  return curve;
}

std::vector<int> curve_regions(const mesh::EdgeTopology& topo,
                               const std::vector<int>& curve_of_edge, int n_faces, int& n_regions) {
  DisjointSets sets(n_faces);
  for (Eigen::Index e = 0; e < topo.E.rows(); ++e)
    if (!topo.is_boundary(static_cast<int>(e)) && curve_of_edge[e] < 0)
      sets.unite(topo.EF(e, 0), topo.EF(e, 1));
  std::vector<int> id_of_root(static_cast<std::size_t>(n_faces), -1), region(id_of_root.size());
  n_regions = 0;
  for (int f = 0; f < n_faces; ++f) {
    int& id = id_of_root[sets.find(f)];
    if (id < 0) id = n_regions++;
    region[f] = id;
  }
  return region;
}

}  // namespace specquad::features
