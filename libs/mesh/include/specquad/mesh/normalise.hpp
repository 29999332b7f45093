#pragma once
// The normalising similarity of PIPELINE.md: the bounding box is centred at the origin and scaled
// uniformly so its largest half-extent is 1 (the mesh fits [-1,1]^3; planar domains [-1,1]^2).

#include <Eigen/Core>

namespace specquad::mesh {

/// x_normalised = scale * (x_input - center).
struct NormalisingTransform {
  Eigen::Vector3d center = Eigen::Vector3d::Zero();
  double scale = 1.0;
  /// 4x4 homogeneous matrix mapping input coordinates to normalised ones.
  Eigen::Matrix4d to_normalised() const;
  /// 4x4 homogeneous matrix mapping normalised coordinates back to the input's.
  Eigen::Matrix4d to_input() const;
};

/// The transform that fits V (#V x 3, input coordinates) into [-1,1]^3.
/// Throws InvalidInput if V is empty or all points coincide.
NormalisingTransform fit_unit_box(const Eigen::MatrixXd& V);

/// Applies the transform to every row of V (#V x 3).
Eigen::MatrixXd normalise(const NormalisingTransform& t, const Eigen::MatrixXd& V);
/// Maps normalised rows back to input coordinates.
Eigen::MatrixXd denormalise(const NormalisingTransform& t, const Eigen::MatrixXd& V);

}  // namespace specquad::mesh
