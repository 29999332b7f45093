#include "specquad/report/surface_reference.hpp"

#include <Eigen/LU>

#include "specquad/core/errors.hpp"

namespace specquad::report {
namespace {

void check_range(const Eigen::MatrixXi& m, Eigen::Index n, const std::string& name) {
  if (m.size() > 0 && (m.minCoeff() < 0 || m.maxCoeff() >= n))
    throw InvalidInput("input surface: " + name + " has an index outside [0, " + std::to_string(n) +
                       ")");
}

Eigen::MatrixXi int_array(const store::StateReader& s, const std::string& name, Eigen::Index cols) {
  const store::NpyArray a = s.read_array(name);
  if (a.size() == 0) return Eigen::MatrixXi(0, cols);
  return store::npy_to_matrix<std::int32_t>(a);
}

/// Applies the inverse of the homogeneous input->normalised map to every row of V.
Eigen::MatrixXd to_input_coordinates(const Eigen::MatrixXd& V, const Eigen::Matrix4d& transform) {
  Eigen::FullPivLU<Eigen::Matrix4d> lu(transform);
  if (!lu.isInvertible()) throw InvalidInput("prep state: transform is singular");
  const Eigen::Matrix4d inv = lu.inverse();
  Eigen::MatrixXd out(V.rows(), 3);
  for (Eigen::Index i = 0; i < V.rows(); ++i) {
    const Eigen::Vector4d h = inv * Eigen::Vector4d(V(i, 0), V(i, 1), V(i, 2), 1.0);
    out.row(i) = h.head<3>().transpose() / h[3];
  }
  return out;
}

}  // namespace

void validate(const SurfaceReference& s) {
  const Eigen::Index nv = s.V.rows();
  if (s.V.cols() != 3) throw InvalidInput("input surface: V must have 3 columns");
  if (s.F.cols() != 3 || s.F.rows() == 0)
    throw InvalidInput("input surface: F must be a non-empty #F x 3 array");
  check_range(s.F, nv, "F");
  if (s.r.size() != nv) throw InvalidInput("input surface: r must have one value per vertex");
  if (!s.r.allFinite() || (nv > 0 && s.r.minCoeff() <= 0))
    throw InvalidInput("input surface: r must be finite and positive");
  if (s.curve_edges.size() > 0 && s.curve_edges.cols() != 2)
    throw InvalidInput("input surface: curve_edges must have 2 columns");
  check_range(s.curve_edges, nv, "curve_edges");
  if (s.curve_edge_curve.size() != s.curve_edges.rows())
    throw InvalidInput("input surface: curve_edge_curve must have one entry per curve edge");
  check_range(s.curve_edge_curve, static_cast<Eigen::Index>(s.curve_kind.size()),
              "curve_edge_curve");
  check_range(s.corners, nv, "corners");
}

SurfaceReference read_surface_reference(const store::StateReader& prep) {
  SurfaceReference s;
  const Eigen::MatrixXd transform = store::npy_to_matrix<double>(prep.read_array("transform"));
  if (transform.rows() != 4 || transform.cols() != 4)
    throw InvalidInput(prep.dir().string() + ": transform must be 4 x 4");
  s.V = to_input_coordinates(store::npy_to_matrix<double>(prep.read_array("V")), transform);
  s.F = int_array(prep, "F", 3);
  s.r = store::npy_to_vector<double>(prep.read_array("r"));
  s.curve_edges = int_array(prep, "curve_edges", 2);
  s.curve_edge_curve = int_array(prep, "curve_edge_curve", 1).reshaped();
  s.corners = int_array(prep, "corners", 1).reshaped();
  const store::NpyArray kind = prep.read_array("curve_kind");
  const auto* k = kind.as<std::uint8_t>();
  for (std::int64_t i = 0; i < kind.size(); ++i)
    s.curve_kind.push_back(static_cast<quadmesh::CurveKind>(k[i]));
  validate(s);
  return s;
}

double bounding_box_diagonal(const Eigen::MatrixXd& V) {
  if (V.rows() == 0) return 0;
  return (V.colwise().maxCoeff() - V.colwise().minCoeff()).norm();
}

double mean_edge_length(const Eigen::MatrixXd& V, const Eigen::MatrixXi& F) {
  if (F.rows() == 0) return 0;
  double sum = 0;
  for (Eigen::Index f = 0; f < F.rows(); ++f)
    for (int k = 0; k < 3; ++k) sum += (V.row(F(f, k)) - V.row(F(f, (k + 1) % 3))).norm();
  return sum / (3.0 * F.rows());
}

}  // namespace specquad::report
