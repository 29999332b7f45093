#pragma once
// The regions between the curves: faces joined across edges that are not curve edges.

#include <vector>

#include "specquad/features/feature_graph.hpp"
#include "specquad/mesh/edge_topology.hpp"

namespace specquad::features {

/// The curve id of every edge of `topo` (-1 off the curves of g).
std::vector<int> curve_of_edges(const mesh::EdgeTopology& topo, const FeatureGraph& g);

/// Region id of every face (#F = n_faces): faces joined across interior edges that are not curve
/// edges (`curve_of_edge` per edge of `topo`, -1 off the curves), numbered in the order of their
/// first face; `n_regions` gets their number.
std::vector<int> curve_regions(const mesh::EdgeTopology& topo,
                               const std::vector<int>& curve_of_edge, int n_faces, int& n_regions);

}  // namespace specquad::features
