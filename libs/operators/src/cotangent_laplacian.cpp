#include "specquad/operators/cotangent_laplacian.hpp"
#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <vector>

#include "specquad/core/errors.hpp"

namespace specquad::operators {
namespace {

/// cot of the angle at p in triangle (p, a, b), clamped to +-kMaxCotangent.
double clamped_cot(const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                   int& n_clamped) {
  const Eigen::Vector3d u = a - p, v = b - p;
  const double sin_area = u.cross(v).norm();
  const double cos_dot = u.dot(v);
  if (!(sin_area * kMaxCotangent > std::abs(cos_dot))) {
    ++n_clamped;
    return cos_dot >= 0 ? kMaxCotangent : -kMaxCotangent;
  }
  return cos_dot / sin_area;
}

/// The share of triangle x[0..2] (area `area`, cotangents cot[k] at corner k) lumped at corner k.
double lumped_share(const Eigen::Vector3d x[3], const double cot[3], double area, int k,
                    MassLumping lumping) {
  if (lumping == MassLumping::Barycentric) return area / 3.0;
  const int a = (k + 1) % 3, b = (k + 2) % 3;
  const bool obtuse = cot[0] < 0 || cot[1] < 0 || cot[2] < 0;
  if (obtuse) return cot[k] < 0 ? area / 2.0 : area / 4.0;
  // Voronoi region: (|x_k x_b|^2 cot a + |x_k x_a|^2 cot b) / 8.
  return ((x[b] - x[k]).squaredNorm() * cot[a] + (x[a] - x[k]).squaredNorm() * cot[b]) / 8.0;
}

}  // namespace

CotanLaplacian cotangent_laplacian(const Eigen::MatrixXd& V, const Eigen::MatrixXi& F,
                                   MassLumping lumping) {
  CotanLaplacian out;
  const Eigen::Index n = V.rows();
  out.vertex_area = Eigen::VectorXd::Zero(n);
  std::vector<Eigen::Triplet<double, std::int64_t>> t;
  t.reserve(static_cast<std::size_t>(F.rows()) * 12);
  for (Eigen::Index f = 0; f < F.rows(); ++f) {
    const int idx[3] = {F(f, 0), F(f, 1), F(f, 2)};
    const Eigen::Vector3d x[3] = {V.row(idx[0]), V.row(idx[1]), V.row(idx[2])};
    const double area = 0.5 * (x[1] - x[0]).cross(x[2] - x[0]).norm();
    double cot[3];
    for (int k = 0; k < 3; ++k)
      cot[k] = clamped_cot(x[k], x[(k + 1) % 3], x[(k + 2) % 3], out.n_clamped);
    for (int k = 0; k < 3; ++k) {
      out.vertex_area(idx[k]) += lumped_share(x, cot, area, k, lumping);
      // The angle at corner k is opposite the edge (k+1, k+2).
      const int a = (k + 1) % 3, b = (k + 2) % 3;
      const double w = 0.5 * cot[k];
      t.emplace_back(idx[a], idx[b], w);
      t.emplace_back(idx[b], idx[a], w);
      t.emplace_back(idx[a], idx[a], -w);
      t.emplace_back(idx[b], idx[b], -w);
    }
  }
  out.W.resize(n, n);
  out.W.setFromTriplets(t.begin(), t.end());
  out.W.makeCompressed();
  return out;
}

Eigen::VectorXd density_mass(const CotanLaplacian& cot, const Eigen::VectorXd& r) {
  if (r.size() != cot.vertex_area.size())
    throw InvalidInput("density_mass: r has " + std::to_string(r.size()) + " values for " +
                       std::to_string(cot.vertex_area.size()) + " vertices");
  return cot.vertex_area.cwiseProduct(r);
}

SparseMatrix density_laplacian(const CotanLaplacian& cot, const Eigen::VectorXd& r) {
  const Eigen::VectorXd m = density_mass(cot, r);
  for (Eigen::Index i = 0; i < m.size(); ++i)
    if (!(m(i) > 0.0))
      throw InvalidInput("density_laplacian: vertex " + std::to_string(i) + " has lumped mass " +
                         std::to_string(m(i)) + " (area * r must be > 0)");
  SparseMatrix L = cot.W;
  for (Eigen::Index i = 0; i < L.outerSize(); ++i)
    for (SparseMatrix::InnerIterator it(L, i); it; ++it) it.valueRef() /= m(i);
  return L;
}

}  // namespace specquad::operators
