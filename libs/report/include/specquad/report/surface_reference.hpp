#pragma once
// The input surface a quad mesh is judged against: the prep state's triangle mesh, curves,
// corners and density, mapped back to the input's own coordinates (those of the quad mesh).

#include <vector>

#include <Eigen/Core>

#include "specquad/quadmesh/quad_mesh.hpp"
#include "specquad/store/state.hpp"

namespace specquad::report {

/// The input surface in the quad mesh's coordinates.
struct SurfaceReference {
  Eigen::MatrixXd V;                            ///< #V x 3, input coordinates
  Eigen::MatrixXi F;                            ///< #F x 3 triangles
  Eigen::VectorXd r;                            ///< #V density (prep scales it to min 1)
  Eigen::MatrixXi curve_edges;                  ///< #CE x 2 boundary and feature edges
  Eigen::VectorXi curve_edge_curve;             ///< #CE curve id per curve edge
  std::vector<quadmesh::CurveKind> curve_kind;  ///< per curve id
  Eigen::VectorXi corners;                      ///< corner vertex ids
};

/// Checks sizes and index ranges; throws InvalidInput naming the first bad array.
void validate(const SurfaceReference& s);

/// Reads a prep-features state (V F r curve_edges curve_edge_curve curve_kind corners transform)
/// and maps V from normalised to input coordinates with the inverse of `transform` (4x4,
/// input -> normalised). Throws InvalidInput if an array is missing or malformed or the
/// transform is singular.
SurfaceReference read_surface_reference(const store::StateReader& prep);

/// Length of the diagonal of the axis-aligned bounding box of the rows of V (0 if empty).
double bounding_box_diagonal(const Eigen::MatrixXd& V);

/// Mean length of the edges of the triangles F (each triangle's three edges, shared edges
/// counted twice); 0 if F is empty.
double mean_edge_length(const Eigen::MatrixXd& V, const Eigen::MatrixXi& F);

}  // namespace specquad::report
