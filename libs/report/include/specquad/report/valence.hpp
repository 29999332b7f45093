#pragma once
// Vertex valences and singularities of a quad(-dominant) mesh (docs/QUALITY.md, "Valence").

#include <vector>

#include <Eigen/Core>

#include "specquad/quadmesh/quad_mesh.hpp"
#include "specquad/report/polygon_mesh.hpp"

namespace specquad::report {

/// Valence figures. Valence = number of mesh edges at a vertex. A vertex is a boundary vertex if
/// one of its edges borders one face, interior otherwise; vertices on no face are isolated and not
/// counted. Regular: interior 4 (vertices on feature curves included), boundary 3. Corners are
/// excluded from the singularity counts (their valence follows the corner's angle).
struct ValenceFigures {
  std::vector<int> histogram_interior;  ///< [k] = interior vertices of valence k (corners included)
  std::vector<int> histogram_boundary;  ///< [k] = boundary vertices of valence k (corners included)
  int n_interior_vertices = 0;
  int n_boundary_vertices = 0;
  int n_isolated_vertices = 0;
  int n_corner_vertices = 0;         ///< corners that lie on a face
  int n_singularities = 0;           ///< interior + boundary singularities
  int n_interior_singularities = 0;  ///< non-corner interior vertices of valence != 4
  int n_boundary_singularities = 0;  ///< non-corner boundary vertices of valence != 3
  int n_feature_singularities = 0;   ///< of the interior ones, those on a feature curve
  int n_nonmanifold_edges = 0;       ///< edges bordering more than two faces
};

/// Valences of the mesh with `n_vertices` vertices and the given edges. `corners` are vertex ids
/// excluded from the singularity counts; `vertex_curve` (#V, curve id or -1; may be empty) and
/// `curve_kind` mark feature-curve vertices.
ValenceFigures valence_figures(int n_vertices, const EdgeList& edges,
                               const Eigen::VectorXi& corners, const Eigen::VectorXi& vertex_curve,
                               const std::vector<quadmesh::CurveKind>& curve_kind);

}  // namespace specquad::report
