#include "specquad/operators/cotangent_laplacian.hpp"
#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <utility>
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

/// W's pattern: row v holds v and its neighbours along face edges, sorted. Returns the row
/// offsets (#V + 1) and the column indices.
std::pair<std::vector<std::int64_t>, std::vector<std::int64_t>> one_ring_pattern(
    const Eigen::MatrixXi& F, Eigen::Index n) {
  std::vector<std::int64_t> offsets(static_cast<std::size_t>(n) + 1, 0);
  for (Eigen::Index f = 0; f < F.rows(); ++f)
    for (int k = 0; k < 3; ++k) offsets[F(f, k) + 1] += 3;  // itself and two neighbours
  for (Eigen::Index v = 0; v < n; ++v) offsets[v + 1] += offsets[v];
  std::vector<std::int64_t> columns(static_cast<std::size_t>(offsets[n]));
  std::vector<std::int64_t> fill(offsets.begin(), offsets.end() - 1);
  for (Eigen::Index f = 0; f < F.rows(); ++f)
    for (int k = 0; k < 3; ++k)
      for (int j = 0; j < 3; ++j) columns[fill[F(f, k)]++] = F(f, (k + j) % 3);
  // Sort and deduplicate each row in place, compacting the rows to the front.
  std::int64_t out = 0;
  std::vector<std::int64_t> compact(offsets.size(), 0);
  for (Eigen::Index v = 0; v < n; ++v) {
    const auto first = columns.begin() + offsets[v], last = columns.begin() + offsets[v + 1];
    std::sort(first, last);
    const auto end = std::unique(first, last);
    for (auto it = first; it != end; ++it) columns[out++] = *it;
    compact[v + 1] = out;
  }
  columns.resize(static_cast<std::size_t>(out));
  return {compact, columns};
}

}  // namespace

CotanLaplacian cotangent_laplacian(const Eigen::MatrixXd& V, const Eigen::MatrixXi& F,
                                   MassLumping lumping) {
  CotanLaplacian out;
  const Eigen::Index n = V.rows();
  out.vertex_area = Eigen::VectorXd::Zero(n);
  const auto [offsets, columns] = one_ring_pattern(F, n);
  out.W.resize(n, n);
  out.W.resizeNonZeros(static_cast<Eigen::Index>(columns.size()));
  std::copy(offsets.begin(), offsets.end(), out.W.outerIndexPtr());
  std::copy(columns.begin(), columns.end(), out.W.innerIndexPtr());
  // -0.0 so that the first contribution is stored exactly as given (as Eigen's setFromTriplets
  // does); every entry then sums its contributions in face order, as before.
  std::fill(out.W.valuePtr(), out.W.valuePtr() + columns.size(), -0.0);
  auto at = [&](int i, int j) -> double& {
    const auto first = columns.begin() + offsets[i], last = columns.begin() + offsets[i + 1];
    return out.W.valuePtr()[std::lower_bound(first, last, j) - columns.begin()];
  };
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
      at(idx[a], idx[b]) += w;
      at(idx[b], idx[a]) += w;
      at(idx[a], idx[a]) += -w;
      at(idx[b], idx[b]) += -w;
    }
  }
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
