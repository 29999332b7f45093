#pragma once
// The constraint rows' own geometry, for preconditioning the Schur complement B K^-1 B^T:
// a factorisation of the Gram matrix B B^T and its nearly dependent directions (the eigenvectors
// of B B^T with small eigenvalues, where two curves' stencils overlap at a corner and the rows
// are close to linearly dependent).

#include <Eigen/Core>

#include "qe_detail.hpp"

namespace specquad::qe::detail {

/// B B^T (+ shift I) factorised, and a deflation basis Y: orthonormal eigenvectors of B B^T
/// whose eigenvalues are below `threshold` (at most `max_vectors`, the smallest first).
/// B (#B x #V) must have unit-norm rows.
class ConstraintSpace {
 public:
  ConstraintSpace(const SparseMatrix& B, double shift, double threshold, Eigen::Index max_vectors);

  /// (B B^T + shift I)^-1 r, r with #B entries.
  Eigen::VectorXd gram_solve(const Eigen::VectorXd& r) const { return gram_.solve(r); }
  /// #B x d, orthonormal columns (d may be 0).
  const Eigen::MatrixXd& deflation_basis() const { return basis_; }
  /// The d eigenvalues of B B^T belonging to the basis' columns, ascending.
  const Eigen::VectorXd& deflation_eigenvalues() const { return eigenvalues_; }

 private:
  void find_small_eigenvectors(const CscMatrix& gram, double shift, double threshold,
                               Eigen::Index max_vectors);

  CholmodFactor gram_{CholmodFactor::Method::SupernodalLLT, CholmodFactor::Ordering::Amd};
  Eigen::MatrixXd basis_;
  Eigen::VectorXd eigenvalues_;
};

}  // namespace specquad::qe::detail
