#pragma once
// Separatrices of a discrete gradient may merge: two arcs into one extremum share their last
// stretch (a "tail"). The cell between them then touches its extremum corner only through
// that zero-width tail, so it is not a disk through its four nodes. unzip_merged_arcs gives such
// a cell the strip of small triangles along one side of the tail, which makes every cell a disk
// whose boundary passes through its four nodes again and changes no node or arc end.

#include <vector>

#include <Eigen/Core>

#include "specquad/param/cell_patches.hpp"

namespace specquad::param {

/// Each arc as a path of subdivision points, saddle first (descending arcs: with the edge
/// midpoints between their vertices inserted).
std::vector<std::vector<int>> arc_paths(const mesh::EdgeTopology& topo, int n_vertices,
                                        const std::vector<std::int64_t>& offsets,
                                        const std::vector<int>& point_ids);

struct UnzipResult {
  int n_unzipped = 0;
  /// Merge points made corners instead, where no cell along the tail can spare its last
  /// small triangle at the node (an acute corner with one triangle, say): the pinched cell's
  /// corner moves to the merge point (layout.corner_point), which param-relax then holds fixed.
  std::vector<int> moved_corner_points;
};

/// Relabels layout.sector_cell so that no cell is pinched at an extremum corner by a merged
/// pair of arcs, or moves the corner (see UnzipResult). cell_arcs is #C x 4 (arc k joins
/// corners k and k+1); curve_edge (#E of the mesh) marks boundary and feature edges, which a
/// strip never crosses.
UnzipResult unzip_merged_arcs(const BarycentricSubdivision& bs, const Eigen::MatrixXi& cell_arcs,
                              const std::vector<std::vector<int>>& paths,
                              const std::vector<char>& curve_edge, QuadLayout& layout);

}  // namespace specquad::param
