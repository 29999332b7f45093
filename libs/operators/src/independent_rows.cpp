// Detection of (nearly) dependent constraint rows with SuiteSparseQR: a Householder QR of B^T
// (columns = unit-normalised rows of B, fill-reducing column order, no rank detection), in which
// |R_kk| is the distance of column k to the span of the columns before it. Columns with
// |R_kk| <= tolerance are dropped; since such a column lies in the span of its predecessors,
// dropping it leaves every later |R_jj| unchanged, so one factorisation decides all rows.
// (SPQR's own rank estimate, Heath's method, missed exact dependencies on regular grids, and a
// Cholesky of the Gram matrix B B^T squares the condition number: both were tried first.)
#include <Eigen/SPQRSupport>
#include <algorithm>
#include <cmath>

#include "specquad/operators/curve_constraints.hpp"

namespace specquad::operators {

std::vector<int> independent_rows(const SparseMatrix& B, double tolerance) {
  if (B.rows() == 0) return {};
  using ColMajor = Eigen::SparseMatrix<double, Eigen::ColMajor, SuiteSparse_long>;
  std::vector<Eigen::Triplet<double, SuiteSparse_long>> t;
  t.reserve(static_cast<std::size_t>(B.nonZeros()));
  for (Eigen::Index r = 0; r < B.outerSize(); ++r) {
    const double norm = B.row(r).norm();
    if (!(norm > 0)) continue;  // an empty row constrains nothing; its |R_kk| is 0
    for (SparseMatrix::InnerIterator it(B, r); it; ++it)
      t.emplace_back(it.col(), r, it.value() / norm);
  }
  ColMajor Bt(B.cols(), B.rows());
  Bt.setFromTriplets(t.begin(), t.end());
  Bt.makeCompressed();
  Eigen::SPQR<ColMajor> qr;
  qr.setPivotThreshold(0.0);  // no rank detection: we read R's diagonal ourselves
  qr.compute(Bt);
  if (qr.info() != Eigen::Success) return {};
  const ColMajor R = qr.matrixR();
  const auto perm = qr.colsPermutation();
  std::vector<int> keep;
  const Eigen::Index n = std::min<Eigen::Index>(R.rows(), R.cols());
  for (Eigen::Index k = 0; k < n; ++k)
    if (std::abs(R.coeff(k, k)) > tolerance) keep.push_back(static_cast<int>(perm.indices()(k)));
  std::sort(keep.begin(), keep.end());
  return keep;
}

}  // namespace specquad::operators
