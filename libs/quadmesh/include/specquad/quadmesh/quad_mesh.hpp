#pragma once
// The final quad mesh with the boundary and feature curves it follows, in the input's own
// coordinates. subdivide writes it (arrays of a subdivide state, below); the exporters and
// mesh-report read it.

#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "specquad/store/state.hpp"

namespace specquad::quadmesh {

/// What kind of curve a curve id is (the prep state's curve_kind: 0 boundary, 1 feature).
enum class CurveKind : std::uint8_t { Boundary = 0, Feature = 1 };

/// A pure quad mesh.
struct QuadMesh {
  Eigen::MatrixXd V;                  ///< #V x 3, input coordinates
  Eigen::MatrixXi Q;                  ///< #Q x 4, counter-clockwise seen from outside
  Eigen::MatrixXi curve_edges;        ///< #CE x 2: mesh edges (vertex pairs) on a curve
  Eigen::VectorXi curve_edge_curve;   ///< #CE: the prep curve id of each curve edge
  std::vector<CurveKind> curve_kind;  ///< per prep curve id
  Eigen::VectorXi corners;            ///< vertex ids of corner vertices (fixed by the method)
  Eigen::VectorXi vertex_curve;       ///< #V: curve id of a curve vertex, -1 elsewhere
                                      ///< (corners: one of their curves)
};

/// Checks the invariants above (sizes, index ranges, curve ids < curve_kind.size()).
/// Throws InvalidInput naming the first array that breaks one.
void validate(const QuadMesh& mesh);

/// Writes the mesh as arrays of a state: V Q curve_edges curve_edge_curve curve_kind corners
/// vertex_curve (int32, uint8 for curve_kind).
void write_quad_arrays(const QuadMesh& mesh, store::StateWriter& state);

/// Reads those arrays back from a subdivide state; validates.
QuadMesh read_quad_arrays(const store::StateReader& state);

}  // namespace specquad::quadmesh
