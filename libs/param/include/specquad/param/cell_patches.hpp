#pragma once
// The Morse-Smale cells as patches of the barycentric subdivision: each cell's small triangles,
// its boundary loop (counter-clockwise, starting at its minimum) split into four sides at its
// four nodes, and the cell across each side.

#include <array>
#include <vector>

#include <Eigen/Core>

#include "specquad/param/barycentric_subdivision.hpp"

namespace specquad::param {

/// The quad layout from an msc state.
struct QuadLayout {
  Eigen::MatrixXi cell_nodes;    ///< #C x 4: nodes m, s, M, s' counter-clockwise
  std::vector<int> node_point;   ///< #nodes: the subdivision vertex each node sits on
  std::vector<int> sector_cell;  ///< 6 #F: cell of each small triangle
};

/// The subdivision vertex of a node: a minimum's vertex, a saddle's edge midpoint, a maximum's
/// barycentre (node_type 0/1/2, node_cell the vertex, edge or face).
int node_point(const BarycentricSubdivision& bs, int node_type, int node_cell);

/// Across side k of a cell: the other cell and which of its sides it is (-1, -1 on the surface
/// boundary).
struct SideNeighbour {
  int cell = -1, side = -1;
};

struct CellPatch {
  std::vector<int> triangles;           ///< small triangles, increasing
  std::vector<int> loop;                ///< boundary points, counter-clockwise, loop[0] = corner 0
  std::array<int, 5> corner_index{};    ///< loop index of corner k; corner_index[4] = loop size
  std::vector<int> loop_triangle;       ///< small triangle owning the half-edge loop[i] -> loop[i+1]
  std::vector<int> loop_edge;           ///< that half-edge's index (0..2) in its triangle
  std::array<SideNeighbour, 4> neighbour;
  /// Side (0..3) holding the half-edge loop[i] -> loop[i+1].
  int side_of(int i) const;
};

struct CellPatches {
  std::vector<CellPatch> cells;
  /// 6 #F x 3: side of a cell-boundary half-edge (edge i of small triangle s), -1 inside a cell.
  Eigen::MatrixXi half_edge_side;
};

/// Builds the patches. Throws InvalidInput naming the cell when a cell is not a disk bounded by
/// one loop through its four nodes in order (a layout with non-quad cells), or when a side does
/// not border a single cell.
CellPatches cell_patches(const BarycentricSubdivision& bs, const QuadLayout& layout);

}  // namespace specquad::param
