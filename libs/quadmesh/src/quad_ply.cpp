// ASCII PLY output of the quad mesh.

#include <sstream>

#include "export_check.hpp"
#include "number_text.hpp"
#include "specquad/quadmesh/quad_export.hpp"

namespace specquad::quadmesh {

std::string quad_ply(const QuadMesh& mesh) {
  detail::validate_for_export(mesh);
  std::ostringstream out;
  out << "ply\nformat ascii 1.0\ncomment specquad quad mesh\n"
      << "element vertex " << mesh.V.rows() << '\n'
      << "property double x\nproperty double y\nproperty double z\n"
      << "element face " << mesh.Q.rows() << '\n'
      << "property list uchar int vertex_indices\nend_header\n";
  for (Eigen::Index v = 0; v < mesh.V.rows(); ++v)
    out << detail::g17(mesh.V(v, 0)) << ' ' << detail::g17(mesh.V(v, 1)) << ' '
        << detail::g17(mesh.V(v, 2)) << '\n';
  for (Eigen::Index q = 0; q < mesh.Q.rows(); ++q)
    out << "4 " << mesh.Q(q, 0) << ' ' << mesh.Q(q, 1) << ' ' << mesh.Q(q, 2) << ' ' << mesh.Q(q, 3)
        << '\n';
  return out.str();
}

}  // namespace specquad::quadmesh
