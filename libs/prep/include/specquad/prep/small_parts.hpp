#pragma once
// Connected parts of the input too small for the element size: a closed part needs at least six
// quads (a cube's), an open one at least one; a part that would get fewer cannot be meshed, and
// the later stages fail on it with messages about stencils or cells (docs/DESIGN.md, "Small
// parts").

#include <vector>

#include <Eigen/Core>

namespace specquad::prep {

/// One connected part of a triangle mesh (faces joined through shared vertices).
struct MeshPart {
  int index = 0;  ///< 0-based, parts numbered by their smallest face
  int n_faces = 0;
  int n_vertices = 0;
  bool closed = false;        ///< no boundary edge
  double area_fraction = 0;   ///< of the whole surface's area
  double quads = 0;           ///< quads the part would get: -lambda (integral of r over it) / pi^2
  std::vector<int> vertices;  ///< sorted
};

/// Every connected part of (V, F) with the quads it would get at `lambda` and density r (#V).
std::vector<MeshPart> mesh_parts(const Eigen::MatrixXd& V, const Eigen::MatrixXi& F,
                                 const Eigen::VectorXd& r, double lambda);

/// The fewest quads a part can be meshed with: 6 if it is closed, else 1.
double fewest_quads(const MeshPart& part);

}  // namespace specquad::prep
