// VTK XML UnstructuredGrid output of the quad mesh, through the store's VTU writer.

#include "export_check.hpp"
#include "specquad/quadmesh/quad_export.hpp"
#include "specquad/store/vtu.hpp"

namespace specquad::quadmesh {

std::string quad_vtu(const QuadMesh& mesh) {
  detail::validate_for_export(mesh);
  const Eigen::MatrixXi Q = mesh.Q.rows() > 0 ? mesh.Q : Eigen::MatrixXi(0, 4);
  std::vector<std::int32_t> curve(mesh.vertex_curve.data(),
                                  mesh.vertex_curve.data() + mesh.vertex_curve.size());
  std::vector<std::uint8_t> corner(static_cast<std::size_t>(mesh.V.rows()), 0);
  for (Eigen::Index i = 0; i < mesh.corners.size(); ++i)
    corner[static_cast<std::size_t>(mesh.corners(i))] = 1;
  return store::vtu_text(
      mesh.V, Q, {{"curve", store::vector_to_npy(curve)}, {"corner", store::vector_to_npy(corner)}},
      {});
}

}  // namespace specquad::quadmesh
