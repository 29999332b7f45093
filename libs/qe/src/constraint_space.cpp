#include "constraint_space.hpp"

#include <Spectra/SymEigsSolver.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <numeric>
#include <vector>

namespace specquad::qe::detail {
namespace {

/// Up to this many constraints the eigenvectors come from a dense eigensolver.
constexpr Eigen::Index kDenseLimit = 400;
/// Lanczos on (B B^T + shift I)^-1: a loose tolerance is enough for a deflation basis (any
/// basis keeps the solve exact; a better one only saves iterations).
constexpr double kLanczosTolerance = 1e-6;
constexpr int kLanczosRestarts = 300;
/// Eigenpairs computed first; all max_vectors only if all of these are below the threshold.
constexpr Eigen::Index kFirstLanczosPairs = 8;

/// y = (B B^T + shift I)^-1 x: Spectra's OpType.
class GramInverseOp {
 public:
  using Scalar = double;
  explicit GramInverseOp(const CholmodFactor& factor) : factor_(factor) {}
  Eigen::Index rows() const { return factor_.rows(); }
  Eigen::Index cols() const { return factor_.rows(); }
  void perform_op(const double* x_in, double* y_out) const {
    const Eigen::Map<const Eigen::VectorXd> x(x_in, rows());
    Eigen::Map<Eigen::VectorXd>(y_out, rows()) = factor_.solve(x);
  }

 private:
  const CholmodFactor& factor_;
};

}  // namespace

ConstraintSpace::ConstraintSpace(const SparseMatrix& B, double shift, double threshold,
                                 Eigen::Index max_vectors) {
  SparseMatrix gram = B * SparseMatrix(B.transpose());
  SparseMatrix identity(gram.rows(), gram.cols());
  identity.setIdentity();
  const CscMatrix shifted = to_csc(gram + shift * identity);
  gram_.factorize(shifted, "B B^T + shift I (B's rows unit norm)");
  find_small_eigenvectors(shifted, shift, threshold, max_vectors);
}

void ConstraintSpace::find_small_eigenvectors(const CscMatrix& gram, double shift, double threshold,
                                              Eigen::Index max_vectors) {
  const Eigen::Index m = gram.rows();
  Eigen::VectorXd values;  // of B B^T, any order
  Eigen::MatrixXd vectors;
  if (m <= kDenseLimit) {
    Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> dense{Eigen::MatrixXd(gram)};
    values = dense.eigenvalues().array() - shift;
    vectors = dense.eigenvectors();
  } else {
    // A few first: usually only a handful of directions are nearly dependent.
    const Eigen::Index first = std::min<Eigen::Index>(kFirstLanczosPairs, max_vectors);
    for (Eigen::Index nev = first;; nev = max_vectors) {
      nev = std::min(nev, m - 2);
      GramInverseOp op(gram_);
      Spectra::SymEigsSolver<GramInverseOp> lanczos(op, nev, std::min(m, 2 * nev + 20));
      lanczos.init();
      lanczos.compute(Spectra::SortRule::LargestAlge, kLanczosRestarts, kLanczosTolerance);
      values = lanczos.eigenvalues().cwiseInverse().array() - shift;  // converged pairs only
      vectors = lanczos.eigenvectors();
      const bool all_small = values.size() == nev && (values.array() < threshold).all();
      if (!all_small || nev >= std::min(max_vectors, m - 2)) break;
    }
  }
  std::vector<Eigen::Index> order(static_cast<std::size_t>(values.size()));
  std::iota(order.begin(), order.end(), Eigen::Index(0));
  std::stable_sort(order.begin(), order.end(),
                   [&](Eigen::Index a, Eigen::Index b) { return values[a] < values[b]; });
  Eigen::Index d = 0;
  while (d < static_cast<Eigen::Index>(order.size()) && d < max_vectors &&
         values[order[static_cast<std::size_t>(d)]] < threshold)
    ++d;
  basis_.resize(m, d);
  eigenvalues_.resize(d);
  for (Eigen::Index k = 0; k < d; ++k) {
    basis_.col(k) = vectors.col(order[static_cast<std::size_t>(k)]);
    eigenvalues_[k] = values[order[static_cast<std::size_t>(k)]];
  }
}

}  // namespace specquad::qe::detail
