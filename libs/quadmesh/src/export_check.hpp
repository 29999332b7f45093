#pragma once
// The exporters' check of their input.

#include "specquad/quadmesh/quad_mesh.hpp"

namespace specquad::quadmesh::detail {

/// validate(mesh), and also refuses rows without columns in Q and curve_edges (which validate
/// lets through when the array holds no values). Throws InvalidInput.
void validate_for_export(const QuadMesh& mesh);

}  // namespace specquad::quadmesh::detail
