#include "export_check.hpp"

#include "specquad/core/errors.hpp"

namespace specquad::quadmesh::detail {

void validate_for_export(const QuadMesh& mesh) {
  validate(mesh);
  if (mesh.Q.rows() > 0 && mesh.Q.cols() != 4)
    throw InvalidInput("quad mesh: Q must have 4 columns");
  if (mesh.curve_edges.rows() > 0 && mesh.curve_edges.cols() != 2)
    throw InvalidInput("quad mesh: curve_edges must have 2 columns");
}

}  // namespace specquad::quadmesh::detail
