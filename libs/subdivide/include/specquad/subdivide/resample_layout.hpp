#pragma once
// The final quad mesh from the relaxed parameterisation: every cell sampled on an N x N grid of
// its square (N = 1: the layout itself, one quad per cell), conforming across cells because each
// arc's samples are computed once and shared by the two cells on either side of it.

#include "specquad/param/relax_parameterisation.hpp"
#include "specquad/quadmesh/quad_mesh.hpp"

namespace specquad::subdivide {

/// Where each vertex of the mesh lies on the input surface.
struct SurfacePoints {
  Eigen::VectorXi face;     ///< #V: face of the prep mesh
  Eigen::MatrixXd bary;     ///< #V x 3: barycentric coordinates in it
  int n_missed = 0;         ///< samples found only approximately (outside every small triangle)
  double worst_miss = 0.0;  ///< most negative barycentric weight among them
  /// Samples of cells left out of the parameterisation, interpolated from their sides (face
  /// -1; not on the surface until projected).
  int n_interpolated = 0;
};

/// param-relax's relaxed nodes: positions (#nodes x 3, normalised) and where they lie on the prep
/// surface (face, barycentric coordinates), from the same point location.
struct LayoutNodes {
  Eigen::MatrixXd position;
  Eigen::VectorXi face;
  Eigen::MatrixXd bary;
};

/// Samples the parameterisation at the grid points between the nodes (none when n = 1 and no
/// cell is pillowed: `param` may then be empty, and subdivide does not read it). The mesh is
/// returned in normalised coordinates with its curve edges, curve
/// ids, kinds and corners; `points` says where each vertex lies. Quad c * n * n + j * n + i is
/// grid square (i, j) of cell c. For every cell in `pillow_cells` (reflex_corners.hpp) the grid
/// quad at its corner 0 is pillowed: it becomes an inner quad, sampled inside it, joined to its
/// four sides by four more quads, which are appended after the grid quads.
quadmesh::QuadMesh resample_layout(const param::LayoutContext& ctx,
                                   const param::CellParameterisation& param,
                                   const LayoutNodes& nodes, int n, SurfacePoints* points = nullptr,
                                   const std::vector<int>& pillow_cells = {});

/// Maps a mesh from normalised to input coordinates with a 4x4 homogeneous matrix.
void to_input_coordinates(const Eigen::Matrix4d& to_input, quadmesh::QuadMesh& mesh);

}  // namespace specquad::subdivide
