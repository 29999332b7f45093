// Wavefront OBJ output of the quad mesh.

#include <sstream>

#include "export_check.hpp"
#include "number_text.hpp"
#include "specquad/quadmesh/quad_export.hpp"

namespace specquad::quadmesh {

std::string quad_obj(const QuadMesh& mesh) {
  detail::validate_for_export(mesh);
  std::ostringstream out;
  out << "# specquad quad mesh: " << mesh.V.rows() << " vertices, " << mesh.Q.rows() << " quads\n";
  for (Eigen::Index v = 0; v < mesh.V.rows(); ++v)
    out << "v " << detail::g17(mesh.V(v, 0)) << ' ' << detail::g17(mesh.V(v, 1)) << ' '
        << detail::g17(mesh.V(v, 2)) << '\n';
  for (Eigen::Index q = 0; q < mesh.Q.rows(); ++q)
    out << "f " << mesh.Q(q, 0) + 1 << ' ' << mesh.Q(q, 1) + 1 << ' ' << mesh.Q(q, 2) + 1 << ' '
        << mesh.Q(q, 3) + 1 << '\n';
  return out.str();
}

}  // namespace specquad::quadmesh
