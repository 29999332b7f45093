#pragma once
// The Morse-Smale cells as patches of the barycentric subdivision: each cell's small triangles,
// its boundary loop (counter-clockwise, starting at its minimum) split into four sides at its
// four nodes, and the cell across each side.

#include <array>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "specquad/param/barycentric_subdivision.hpp"

namespace specquad::param {

/// The quad layout from an msc state.
struct QuadLayout {
  Eigen::MatrixXi cell_nodes;    ///< #C x 4: nodes m, s, M, s' counter-clockwise
  std::vector<int> node_point;   ///< #nodes: the subdivision vertex each node sits on
  std::vector<int> sector_cell;  ///< 6 #F: cell of each small triangle
  /// #C x 4: the subdivision point where each cell's corner k lies: its node's point, or (for a
  /// corner the cell cannot reach, merged_arcs.hpp) the point where its two arcs merge. Empty:
  /// the nodes' points.
  Eigen::MatrixXi corner_point;
  int corner(int c, int k) const {
    return corner_point.size() ? corner_point(c, k) : node_point[cell_nodes(c, k)];
  }
};

/// The subdivision vertex of a node: a minimum's vertex, a saddle's edge midpoint, a maximum's
/// barycentre (node_type 0/1/2, node_cell the vertex, edge or face).
int node_point(const BarycentricSubdivision& bs, int node_type, int node_cell);

/// Across side k of a cell: the other cell and which of its sides it is (-1, -1 on the surface
/// boundary; a side that runs partly along the boundary, where arcs merge onto it, records the
/// cell along the rest).
struct SideNeighbour {
  int cell = -1, side = -1;
};

struct CellPatch {
  /// False if the cell is not a disk through its four nodes in order (the reason in
  /// `problem`); such a cell is left out of the parameterisation.
  bool valid = true;
  std::string problem;
  std::vector<int> triangles;         ///< small triangles, increasing
  std::vector<int> loop;              ///< boundary points, counter-clockwise, loop[0] = corner 0
  std::array<int, 5> corner_index{};  ///< loop index of corner k; corner_index[4] = loop size
  std::vector<int> loop_triangle;     ///< small triangle owning the half-edge loop[i] -> loop[i+1]
  std::vector<int> loop_edge;         ///< that half-edge's index (0..2) in its triangle
  /// The cell across each side when it is one cell all along (else -1): where two arcs merged
  /// and could not be unzipped, a side borders the pinched cell on one stretch and the cell
  /// beyond the merged tail on another; `neighbours` lists them all.
  std::array<SideNeighbour, 4> neighbour;
  std::array<std::vector<SideNeighbour>, 4> neighbours;
  /// Side (0..3) holding the half-edge loop[i] -> loop[i+1].
  int side_of(int i) const;
};

struct CellPatches {
  std::vector<CellPatch> cells;
  /// 6 #F x 3: side of a cell-boundary half-edge (edge i of small triangle s) of a valid cell,
  /// -1 inside a cell and in invalid cells.
  Eigen::MatrixXi half_edge_side;
  std::vector<int> triangle_cell;  ///< 6 #F: the cell of each small triangle (layout's labels)
  int n_invalid() const {
    int n = 0;
    for (const auto& c : cells) n += !c.valid;
    return n;
  }
};

/// Builds the patches. A cell that is not a disk bounded by one loop through its four nodes in
/// order is marked invalid (CellPatch::valid).
/// Throws InvalidInput if sector_cell does not fit the subdivision.
CellPatches cell_patches(const BarycentricSubdivision& bs, const QuadLayout& layout);

}  // namespace specquad::param
