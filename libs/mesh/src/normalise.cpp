#include "specquad/mesh/normalise.hpp"

#include <cmath>
#include <string>

#include "specquad/core/errors.hpp"

namespace specquad::mesh {

Eigen::Matrix4d NormalisingTransform::to_normalised() const {
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  m.topLeftCorner<3, 3>() *= scale;
  m.topRightCorner<3, 1>() = -scale * center;
  return m;
}

Eigen::Matrix4d NormalisingTransform::to_input() const {
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  m.topLeftCorner<3, 3>() /= scale;
  m.topRightCorner<3, 1>() = center;
  return m;
}

NormalisingTransform fit_unit_box(const Eigen::MatrixXd& V) {
  if (V.rows() == 0 || V.cols() != 3)
    throw InvalidInput("fit_unit_box: expected a non-empty #V x 3 matrix, got " +
                       std::to_string(V.rows()) + " x " + std::to_string(V.cols()));
  if (!V.allFinite()) throw InvalidInput("fit_unit_box: the vertices have non-finite coordinates");
  const Eigen::Vector3d lo = V.colwise().minCoeff().transpose();
  const Eigen::Vector3d hi = V.colwise().maxCoeff().transpose();
  const double half_extent = 0.5 * (hi - lo).maxCoeff();
  if (!(half_extent > 0))
    throw InvalidInput("fit_unit_box: all " + std::to_string(V.rows()) +
                       " vertices coincide; nothing to normalise");
  NormalisingTransform t;
  t.center = 0.5 * (lo + hi);
  t.scale = 1.0 / half_extent;
  if (!std::isfinite(t.scale))
    throw InvalidInput("fit_unit_box: the mesh is too small to normalise (half extent " +
                       std::to_string(half_extent) + ")");
  return t;
}

Eigen::MatrixXd normalise(const NormalisingTransform& t, const Eigen::MatrixXd& V) {
  return ((V.rowwise() - t.center.transpose()) * t.scale).eval();
}

Eigen::MatrixXd denormalise(const NormalisingTransform& t, const Eigen::MatrixXd& V) {
  return ((V / t.scale).rowwise() + t.center.transpose()).eval();
}

}  // namespace specquad::mesh
