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

namespace specquad::features {
namespace {

/// Cotangents beyond this magnitude (needle triangles) are clamped.
constexpr double kMaxCotangent = 1e4;

/// Cotangent of the angle between u and v.
double cotangent(const Eigen::Vector3d& u, const Eigen::Vector3d& v) {
  const double sine = u.cross(v).norm();
  const double c = u.dot(v) / std::max(sine, 1e-300);
  return std::clamp(c, -kMaxCotangent, kMaxCotangent);
}

double angle_between(const Eigen::Vector3d& u, const Eigen::Vector3d& v) {
  return std::atan2(u.cross(v).norm(), u.dot(v));
}

/// Calls visit(a, b, c, cot) for every corner c of every face, with (a, b) the edge opposite it.
template <class Visit>
void for_each_corner(const Eigen::MatrixXd& V, const Eigen::MatrixXi& F, Visit visit) {
  for (Eigen::Index f = 0; f < F.rows(); ++f)
    for (int k = 0; k < 3; ++k) {
      const int c = F(f, k), a = F(f, (k + 1) % 3), b = F(f, (k + 2) % 3);
      const Eigen::Vector3d u = V.row(a) - V.row(c), v = V.row(b) - V.row(c);
      visit(a, b, c, u, v);
    }
}

/// Mixed Voronoi vertex areas (Meyer et al. 2002): a triangle gives each corner its Voronoi share
/// when no angle is obtuse, else half its area to the obtuse corner and a quarter to the others.
/// Barycentric thirds would not do: on a grid whose vertices alternate between valence 4 and 8
/// they are 2/3 and 4/3 of the Voronoi areas, and so is the error of the curvature.
Eigen::VectorXd mixed_voronoi_areas(const Eigen::MatrixXd& V, const Eigen::MatrixXi& F) {
  Eigen::VectorXd area = Eigen::VectorXd::Zero(V.rows());
  for (Eigen::Index f = 0; f < F.rows(); ++f) {
    const Eigen::Vector3d p[3] = {V.row(F(f, 0)), V.row(F(f, 1)), V.row(F(f, 2))};
    const double whole = 0.5 * (p[1] - p[0]).cross(p[2] - p[0]).norm();
    int obtuse = -1;
    for (int k = 0; k < 3; ++k)
      if ((p[(k + 1) % 3] - p[k]).dot(p[(k + 2) % 3] - p[k]) < 0) obtuse = k;
    for (int k = 0; k < 3; ++k) {
      if (obtuse >= 0) {
        area(F(f, k)) += obtuse == k ? whole / 2 : whole / 4;
        continue;
      }
      const Eigen::Vector3d &a = p[k], &b = p[(k + 1) % 3], &c = p[(k + 2) % 3];
      // Edge ab is opposite c, edge ac opposite b.
      area(F(f, k)) += ((b - a).squaredNorm() * cotangent(a - c, b - c) +
                        (c - a).squaredNorm() * cotangent(a - b, c - b)) /
                       8.0;
    }
  }
  return area;
}

}  // namespace

Eigen::VectorXd max_principal_curvature(const Eigen::MatrixXd& V, const Eigen::MatrixXi& F) {
  const Eigen::Index n = V.rows();
  Eigen::MatrixXd laplace = Eigen::MatrixXd::Zero(n, 3);  // sum (cot a + cot b)(x_j - x_i)
  Eigen::VectorXd angle_sum = Eigen::VectorXd::Zero(n);
  for_each_corner(V, F,
                  [&](int a, int b, int c, const Eigen::Vector3d& u, const Eigen::Vector3d& v) {
                    const double w = cotangent(u, v);
                    const Eigen::RowVector3d ab = V.row(b) - V.row(a);
                    laplace.row(a) += w * ab;
                    laplace.row(b) -= w * ab;
                    angle_sum(c) += angle_between(u, v);
                  });
  const Eigen::VectorXd area = mixed_voronoi_areas(V, F);
  Eigen::VectorXd kappa = Eigen::VectorXd::Zero(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    if (!(area(i) > 0)) continue;
    const double H = laplace.row(i).norm() / (4.0 * area(i));  // |Laplace x| = 2 |H|
    const double K = (2.0 * std::numbers::pi - angle_sum(i)) / area(i);
    kappa(i) = H + std::sqrt(std::max(H * H - K, 0.0));
  }
  return kappa;
}

Eigen::VectorXd weighted_heat_average(const Eigen::MatrixXd& V, const Eigen::MatrixXi& F,
                                      const Eigen::VectorXd& values, const Eigen::VectorXd& weights,
                                      double sigma) {
  const Eigen::Index n = V.rows();
  const Eigen::VectorXd area = mixed_voronoi_areas(V, F);
  std::vector<Eigen::Triplet<double>> entries;
  entries.reserve(static_cast<std::size_t>(F.rows()) * 12 + static_cast<std::size_t>(n));
  const double t = sigma * sigma;
  for_each_corner(V, F, [&](int a, int b, int, const Eigen::Vector3d& u, const Eigen::Vector3d& v) {
    const double w = 0.5 * t * std::max(cotangent(u, v), 0.0);
    entries.emplace_back(a, b, -w);
    entries.emplace_back(b, a, -w);
    entries.emplace_back(a, a, w);
    entries.emplace_back(b, b, w);
  });
  // A vertex in no face keeps a unit diagonal so that the system stays definite.
  for (Eigen::Index i = 0; i < n; ++i) entries.emplace_back(i, i, area(i) > 0 ? area(i) : 1.0);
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
