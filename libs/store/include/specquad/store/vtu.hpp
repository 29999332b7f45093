#pragma once
// VTK XML UnstructuredGrid (.vtu) output of a triangle mesh with per-vertex and per-face arrays,
// readable by ParaView. Used by `qstate vtu` to inspect any state.

#include <filesystem>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "specquad/store/npy.hpp"

namespace specquad::store {

/// A named array attached to points or cells. `values` has shape (n,) or (n, k) with n the
/// number of points (or cells); any dtype.
struct VtuField {
  std::string name;
  NpyArray values;
};

/// The .vtu text of V (#V x 3) and F (#F x 3 triangles, #F x 4 quads, #F x 2 lines or #F x 1
/// points) with the given point and cell fields; deterministic (same input, same bytes). Throws
/// InvalidInput if a field's first dimension does not match or an index of F is out of range.
std::string vtu_text(const Eigen::MatrixXd& V, const Eigen::MatrixXi& F,
                     const std::vector<VtuField>& point_fields,
                     const std::vector<VtuField>& cell_fields);

/// Writes V (#V x 3) and F (#F x 3 triangles, #F x 4 quads, #F x 2 lines or #F x 1 points) to
/// `file` with the given point and cell fields (the bytes of vtu_text). Throws InvalidInput if a
/// field's first dimension does not match, IoError if the file cannot be written.
void write_vtu(const std::filesystem::path& file, const Eigen::MatrixXd& V,
               const Eigen::MatrixXi& F, const std::vector<VtuField>& point_fields,
               const std::vector<VtuField>& cell_fields);

}  // namespace specquad::store
