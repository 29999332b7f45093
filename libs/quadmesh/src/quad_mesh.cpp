#include "specquad/quadmesh/quad_mesh.hpp"

#include "specquad/core/errors.hpp"

namespace specquad::quadmesh {
namespace {

void check_indices(const Eigen::MatrixXi& m, Eigen::Index n, const std::string& name) {
  if (m.size() > 0 && (m.minCoeff() < 0 || m.maxCoeff() >= n))
    throw InvalidInput("quad mesh: " + name + " has an index outside [0, " + std::to_string(n) +
                       ")");
}

Eigen::MatrixXi read_int_matrix(const store::StateReader& s, const std::string& name,
                                Eigen::Index cols) {
  const store::NpyArray a = s.read_array(name);
  if (a.size() == 0) return Eigen::MatrixXi(0, cols);
  return store::npy_to_matrix<std::int32_t>(a);
}

}  // namespace

void validate(const QuadMesh& m) {
  const Eigen::Index nv = m.V.rows();
  if (m.V.cols() != 3) throw InvalidInput("quad mesh: V must have 3 columns");
  if (!m.V.allFinite()) throw InvalidInput("quad mesh: V has a NaN or infinite coordinate");
  if (m.Q.cols() != 4 && m.Q.size() > 0) throw InvalidInput("quad mesh: Q must have 4 columns");
  check_indices(m.Q, nv, "Q");
  if (m.curve_edges.size() > 0 && m.curve_edges.cols() != 2)
    throw InvalidInput("quad mesh: curve_edges must have 2 columns");
  check_indices(m.curve_edges, nv, "curve_edges");
  if (m.curve_edge_curve.size() != m.curve_edges.rows())
    throw InvalidInput("quad mesh: curve_edge_curve must have one entry per curve edge");
  check_indices(m.curve_edge_curve, static_cast<Eigen::Index>(m.curve_kind.size()),
                "curve_edge_curve");
  check_indices(m.corners, nv, "corners");
  if (m.vertex_curve.size() != nv)
    throw InvalidInput("quad mesh: vertex_curve must have one entry per vertex");
  if (m.vertex_curve.size() > 0 &&
      (m.vertex_curve.minCoeff() < -1 ||
       m.vertex_curve.maxCoeff() >= static_cast<int>(m.curve_kind.size())))
    throw InvalidInput("quad mesh: vertex_curve has an id that is not -1 or a curve");
}

void write_quad_arrays(const QuadMesh& m, store::StateWriter& state) {
  validate(m);
  std::vector<std::uint8_t> kind;
  for (CurveKind k : m.curve_kind) kind.push_back(static_cast<std::uint8_t>(k));
  state.write_array("V", store::matrix_to_npy<double>(m.V));
  state.write_array("Q", store::matrix_to_npy<std::int32_t>(m.Q));
  state.write_array("curve_edges", store::matrix_to_npy<std::int32_t>(m.curve_edges));
  state.write_array("curve_edge_curve", store::matrix_to_npy<std::int32_t>(m.curve_edge_curve));
  state.write_array("curve_kind", store::vector_to_npy(kind));
  state.write_array("corners", store::matrix_to_npy<std::int32_t>(m.corners));
  state.write_array("vertex_curve", store::matrix_to_npy<std::int32_t>(m.vertex_curve));
}

QuadMesh read_quad_arrays(const store::StateReader& s) {
  QuadMesh m;
  m.V = store::npy_to_matrix<double>(s.read_array("V"));
  m.Q = read_int_matrix(s, "Q", 4);
  m.curve_edges = read_int_matrix(s, "curve_edges", 2);
  m.curve_edge_curve = read_int_matrix(s, "curve_edge_curve", 1).reshaped();
  m.corners = read_int_matrix(s, "corners", 1).reshaped();
  m.vertex_curve = read_int_matrix(s, "vertex_curve", 1).reshaped();
  const store::NpyArray kind = s.read_array("curve_kind");
  const auto* k = kind.as<std::uint8_t>();
  for (std::int64_t i = 0; i < kind.size(); ++i)
    m.curve_kind.push_back(static_cast<CurveKind>(k[i]));
  validate(m);
  return m;
}

}  // namespace specquad::quadmesh
