// The normalising similarity: box centred at the origin, largest half-extent 1.

#include <catch2/catch.hpp>

#include "specquad/core/errors.hpp"
#include "specquad/mesh/normalise.hpp"

using namespace specquad;
using namespace specquad::mesh;

TEST_CASE("fit_unit_box maps the bounding box into [-1,1]^3", "[mesh][normalise]") {
  Eigen::MatrixXd V(4, 3);
  V << 1, 2, 3, 5, 3, 3.5, 2, 10, 4, 1.5, 2.5, 3.25;  // box [1,5] x [2,10] x [3,4]
  const NormalisingTransform t = fit_unit_box(V);
  CHECK(t.center.isApprox(Eigen::Vector3d(3, 6, 3.5)));
  CHECK(t.scale == Approx(0.25));
  const Eigen::MatrixXd N = normalise(t, V);
  CHECK(N.col(1).minCoeff() == Approx(-1.0));
  CHECK(N.col(1).maxCoeff() == Approx(1.0));
  CHECK(N.col(0).minCoeff() == Approx(-0.5));
  CHECK(N.col(0).maxCoeff() == Approx(0.5));
  CHECK(N.col(2).maxCoeff() == Approx(0.125));
  CHECK(denormalise(t, N).isApprox(V, 1e-15));
  // The homogeneous matrices agree with normalise/denormalise and invert each other.
  const Eigen::Vector4d x(2, 10, 4, 1);
  CHECK((t.to_normalised() * x).head<3>().isApprox(N.row(2).transpose()));
  CHECK((t.to_input() * t.to_normalised()).isApprox(Eigen::Matrix4d::Identity()));
}

TEST_CASE("a planar domain normalises to [-1,1]^2 x {0}", "[mesh][normalise]") {
  Eigen::MatrixXd V(3, 3);
  V << 10, 20, 0, 14, 20, 0, 10, 22, 0;
  const NormalisingTransform t = fit_unit_box(V);
  const Eigen::MatrixXd N = normalise(t, V);
  CHECK(N.col(2).cwiseAbs().maxCoeff() == 0.0);
  CHECK(N.col(0).minCoeff() == Approx(-1.0));
  CHECK(N.col(0).maxCoeff() == Approx(1.0));
  CHECK(N.col(1).maxCoeff() == Approx(0.5));
}

TEST_CASE("fit_unit_box rejects empty and degenerate input", "[mesh][normalise]") {
  CHECK_THROWS_AS(fit_unit_box(Eigen::MatrixXd(0, 3)), InvalidInput);
  Eigen::MatrixXd same(2, 3);
  same << 1, 2, 3, 1, 2, 3;
  CHECK_THROWS_AS(fit_unit_box(same), InvalidInput);
  same(0, 0) = std::numeric_limits<double>::quiet_NaN();
  CHECK_THROWS_AS(fit_unit_box(same), InvalidInput);
}
