// Principal curvature, heat averaging and the curvature density (curvature.hpp).

#include "specquad/features/curvature.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include <Eigen/Geometry>
#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>

#include "specquad/core/errors.hpp"
#include "specquad/operators/cotangent_laplacian.hpp"

namespace specquad::features {
namespace {

double angle_between(const Eigen::Vector3d& u, const Eigen::Vector3d& v) {
  return std::atan2(u.cross(v).norm(), u.dot(v));
}

/// The cotangent stiffness and the mixed Voronoi areas of Meyer et al. 2002 (operators'): a
/// triangle gives each corner its Voronoi share when no angle is obtuse, else half its area to the
/// obtuse corner and a quarter to the others. Barycentric thirds would not do: on a grid whose
/// vertices alternate between valence 4 and 8 they are 2/3 and 4/3 of the Voronoi areas, and so
/// is the error of the curvature.
operators::CotanLaplacian voronoi_laplacian(const Eigen::MatrixXd& V, const Eigen::MatrixXi& F) {
  return operators::cotangent_laplacian(V, F, operators::MassLumping::Voronoi);
}

}  // namespace

Eigen::VectorXd max_principal_curvature(const Eigen::MatrixXd& V, const Eigen::MatrixXi& F) {
  const Eigen::Index n = V.rows();
  const operators::CotanLaplacian cot = voronoi_laplacian(V, F);
  const Eigen::MatrixXd laplace = cot.W * V;  // row i: sum_j (cot a + cot b) / 2 (x_j - x_i)
  Eigen::VectorXd angle_sum = Eigen::VectorXd::Zero(n);
  for (Eigen::Index f = 0; f < F.rows(); ++f)
    for (int k = 0; k < 3; ++k) {
      const int c = F(f, k), a = F(f, (k + 1) % 3), b = F(f, (k + 2) % 3);
      angle_sum(c) += angle_between(V.row(a) - V.row(c), V.row(b) - V.row(c));
    }
  Eigen::VectorXd kappa = Eigen::VectorXd::Zero(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    const double area = cot.vertex_area(i);
    if (!(area > 0)) continue;
    const double H = laplace.row(i).norm() / (2.0 * area);  // |Laplace x| = 2 |H|
    const double K = (2.0 * std::numbers::pi - angle_sum(i)) / area;
    kappa(i) = H + std::sqrt(std::max(H * H - K, 0.0));
  }
  return kappa;
}

Eigen::VectorXd weighted_heat_average(const Eigen::MatrixXd& V, const Eigen::MatrixXi& F,
                                      const Eigen::VectorXd& values, const Eigen::VectorXd& weights,
                                      double sigma) {
  const Eigen::Index n = V.rows();
  const operators::CotanLaplacian cot = voronoi_laplacian(V, F);
  const Eigen::VectorXd& area = cot.vertex_area;
  std::vector<Eigen::Triplet<double>> entries;
  entries.reserve(static_cast<std::size_t>(cot.W.nonZeros()) + static_cast<std::size_t>(n));
  const double t = sigma * sigma;
  for (Eigen::Index i = 0; i < n; ++i) {
    double diagonal = area(i) > 0 ? area(i) : 1.0;  // a vertex in no face stays definite
    for (operators::SparseMatrix::InnerIterator it(cot.W, i); it; ++it) {
      if (it.col() == i) continue;
      const double w = t * std::max(it.value(), 0.0);  // clamped: the average stays in range
      entries.emplace_back(i, it.col(), -w);
      diagonal += w;
    }
    entries.emplace_back(i, i, diagonal);
  }
  Eigen::SparseMatrix<double> A(n, n);
  A.setFromTriplets(entries.begin(), entries.end());
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver(A);
  if (solver.info() != Eigen::Success)
    throw SolverError("curvature density: the heat-averaging system (" + std::to_string(n) +
                      " vertices) could not be factored; try a smaller SIGMA");
  Eigen::MatrixXd rhs(n, 2);
  rhs.col(0) = area.cwiseProduct(weights).cwiseProduct(values);
  rhs.col(1) = area.cwiseProduct(weights);
  const Eigen::MatrixXd x = solver.solve(rhs);
  Eigen::VectorXd out = Eigen::VectorXd::Zero(n);
  const double floor = 1e-12 * std::max(rhs.col(1).maxCoeff(), 1e-300);
  for (Eigen::Index i = 0; i < n; ++i)
    if (x(i, 1) > floor) out(i) = x(i, 0) / x(i, 1);
  return out;
}

Eigen::VectorXd curvature_density(const Eigen::MatrixXd& V, const Eigen::MatrixXi& F,
                                  const FeatureGraph& features, double alpha, double sigma) {
  const Eigen::VectorXd kappa = max_principal_curvature(V, F);
  Eigen::VectorXd weight = Eigen::VectorXd::Ones(V.rows());
  for (Eigen::Index i = 0; i < V.rows(); ++i)
    if (i < static_cast<Eigen::Index>(features.vertex_tag.size()) &&
        features.vertex_tag[i] != static_cast<std::uint8_t>(VertexTag::Interior))
      weight(i) = 0.0;
  return Eigen::VectorXd::Ones(V.rows()) +
         alpha * weighted_heat_average(V, F, kappa, weight, sigma);
}

}  // namespace specquad::features
