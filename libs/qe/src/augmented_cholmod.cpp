// The default solver: the KKT system of eq. 13 solved exactly through one supernodal Cholesky
// factorisation of the augmented Hessian and preconditioned CG on the multipliers.
//
// For the KKT system [H B^T; B 0][f; nu] = [g; c], adding rho B^T (B f - c) = 0 to the first row
// gives
//   K f + B^T nu = g + rho B^T c,   K = H + rho B^T B   (positive definite if the QP is well posed),
// so f = K^-1 (g + rho B^T c - B^T nu), and B f = c becomes the #B x #B system
//   S nu = B K^-1 (g + rho B^T c) - c,   S = B K^-1 B^T,
// whose residual is exactly B f - c. With G = B H^-1 B^T, S^-1 = rho I + G^-1. The
// preconditioner approximates G^-1 by h (B B^T)^-1, h = mean diag(H) (H^-1 ~ I/h on the rough
// stencil rows): P = rho I + h (B B^T)^-1, one small sparse solve per iteration. Without
// the second term (P = rho I, the plain augmented Lagrangian) nearly dependent rows of B (at
// corners, where two curves' stencils overlap) give S eigenvalues ~ sigma^2 / h and hundreds of
// iterations.
//
// B's rows are unit norm here (qe_detail.hpp). rho = kPenaltyScale h: a larger rho clusters the
// spectrum of P S closer to 1 but makes K worse conditioned; the rounding that costs is removed by
// iterative refinement of the whole KKT system (each round one more CG solve with the same
// factors), so the answer agrees with the KKT/UMFPACK one to rounding.

#include <chrono>
#include <cmath>
#include <limits>
#include <cstdlib>
#include <iostream>

#include "qe_detail.hpp"
#include "specquad/core/errors.hpp"

namespace specquad::qe::detail {
namespace {

/// rho = kPenaltyScale * mean diag(H).
constexpr double kPenaltyScale = 100.0;
/// Regularisation of B B^T (its diagonal is 1) in the preconditioner, used only if B B^T is
/// numerically singular (exactly dependent rows).
constexpr double kGramShift = 1e-10;
/// Iterative refinement: at least one round, at most kMaxRefinements; another round only while
/// the last correction exceeded kRefinementStop relative to f and was less than half the one
/// before (beyond that the rounding of the residual itself dominates).
constexpr int kMaxRefinements = 3;
constexpr double kRefinementStop = 1e-10;

/// G = [A; sqrt(rho) B], so that G^T G = A^T A + rho B^T B = K (row-major, compressed).
SparseMatrix stacked(const SparseMatrix& A, const SparseMatrix& B, double rho) {
  SparseMatrix G(A.rows() + B.rows(), A.cols());
  G.reserve(A.nonZeros() + B.nonZeros());
  G.topRows(A.rows()) = A;
  G.bottomRows(B.rows()) = std::sqrt(rho) * B;
  G.makeCompressed();
  return G;
}

/// The factors and the preconditioned CG of one augmented KKT system.
class AugmentedKkt {
 public:
  /// A = L - lambda I (#V x #V), so that H = A^T A; h = mean diag(H); rho the penalty.
  AugmentedKkt(const SparseMatrix& A, const ScaledConstraints& sc, double h, double rho)
      : A_(A), sc_(sc), Bt_(sc.B.transpose()), h_(h), rho_(rho), G_(stacked(A, sc.B, rho)),
        gram_matrix_(to_csc(sc.B * Bt_)) {}

  /// Numeric factorisations of K = G^T G and of B B^T.
  void factorize() {
    try {
      chol_.factorize_normal(G_, "K = H + rho B^T B");
    } catch (const SolverError& e) {
      throw SolverError(std::string(e.what()) +
                        ": lambda is (nearly) an eigenvalue of L_r with an eigenfunction the "
                        "constraints do not fix; change --lambda slightly");
    }
    try {
      gram_.factorize(gram_matrix_, "B B^T");
    } catch (const SolverError&) {  // exactly dependent rows: regularise the preconditioner
      for (Eigen::Index i = 0; i < gram_matrix_.rows(); ++i)
        gram_matrix_.coeffRef(i, i) += kGramShift;
      gram_.factorize(gram_matrix_, "B B^T + eps I");
    }
  }

  const CholmodFactor& factor() const { return chol_; }

  /// Solves [H B^T; B 0][f; nu] = [g; c] until max|row_norm (B f - c)| <= target; adds the
  /// iterations to `iterations`, throws SolverError once it exceeds `max_iterations`.
  void solve(const Eigen::VectorXd& g, const Eigen::VectorXd& c, double target, int max_iterations,
             Eigen::VectorXd& f, Eigen::VectorXd& nu, int& iterations) const {
    const SparseMatrix& B = sc_.B;
    f = chol_.solve(Eigen::VectorXd(g + rho_ * (Bt_ * c)));
    nu = Eigen::VectorXd::Zero(B.rows());
    Eigen::VectorXd r = B * f - c;  // = rhs - S nu
    double residual = unscaled(r);
    Eigen::VectorXd z = precondition(r);
    Eigen::VectorXd p = z;
    double rz = r.dot(z);
    while (residual > target) {
      if (iterations >= max_iterations)
        throw SolverError(not_converged(residual, target, iterations));
      const Eigen::VectorXd w = chol_.solve(Eigen::VectorXd(Bt_ * p));  // K^-1 B^T p
      const Eigen::VectorXd q = B * w;                                 // S p
      const double pq = p.dot(q);
      if (!(pq > 0.0) || !std::isfinite(pq))
        throw SolverError("al-cholmod: the Schur complement B K^-1 B^T is singular (p^T S p = " +
                          short_number(pq) + " at iteration " + std::to_string(iterations) +
                          "); the constraints are dependent: try --solver kkt-umfpack");
      const double alpha = rz / pq;
      nu += alpha * p;
      f -= alpha * w;
      r = B * f - c;
      residual = unscaled(r);
      z = precondition(r);
      const double rz_next = r.dot(z);
      p = z + (rz_next / rz) * p;
      rz = rz_next;
      ++iterations;
    }
  }

  /// The KKT residual's first block for g = 0: -(H f + B^T nu).
  Eigen::VectorXd stationarity_defect(const Eigen::VectorXd& f, const Eigen::VectorXd& nu) const {
    return -(A_.transpose() * (A_ * f) + Bt_ * nu);
  }

 private:
  /// max_i |b_i| |r_i|: the residual in the caller's (unscaled) constraint units.
  double unscaled(const Eigen::VectorXd& r) const {
    return r.size() ? sc_.row_norm.cwiseProduct(r).cwiseAbs().maxCoeff() : 0.0;
  }
  Eigen::VectorXd precondition(const Eigen::VectorXd& r) const {
    return rho_ * r + h_ * gram_.solve(r);
  }
  static std::string not_converged(double residual, double target, int iterations) {
    return "al-cholmod did not converge: max|Bf - C| = " + short_number(residual) + " after " +
           std::to_string(iterations) + " CG iterations (target " + short_number(target) +
           "); the constraints may be nearly dependent or inconsistent: try --solver "
           "kkt-umfpack, a larger --max-iterations, or a looser --tolerance";
  }

  const SparseMatrix& A_;
  const ScaledConstraints& sc_;
  SparseMatrix Bt_;
  double h_, rho_;
  SparseMatrix G_;
  CscMatrix gram_matrix_;
  CholmodFactor chol_{CholmodFactor::Method::SupernodalLLT, CholmodFactor::Ordering::Amd};
  CholmodFactor gram_{CholmodFactor::Method::SupernodalLLT, CholmodFactor::Ordering::Amd};
};

}  // namespace

QeResult solve_augmented_cholmod(const SparseMatrix& A, const ScaledConstraints& sc,
                                 const QeProblem& problem, const QeOptions& options) {
  QeResult result;
  auto start = std::chrono::steady_clock::now();
  const double h = mean_hessian_diagonal(A);
  const double rho = kPenaltyScale * h;
  result.penalty = rho;
  AugmentedKkt kkt(A, sc, h, rho);
  result.assemble_seconds = seconds_since(start);

  start = std::chrono::steady_clock::now();
  kkt.factorize();
  result.factor_seconds = seconds_since(start);
  result.factor_nnz = kkt.factor().factor_nnz();
  result.rcond = kkt.factor().rcond();
  result.ordering = kkt.factor().ordering();

  start = std::chrono::steady_clock::now();
  const double target = options.tolerance * problem.C.cwiseAbs().maxCoeff();
  Eigen::VectorXd f, nu, df, dnu;
  int iterations = 0;
  kkt.solve(Eigen::VectorXd::Zero(A.rows()), sc.C, target, options.max_iterations, f, nu,
            iterations);
  double last_correction = std::numeric_limits<double>::infinity();
  for (int round = 0; round < kMaxRefinements; ++round) {
    kkt.solve(kkt.stationarity_defect(f, nu), sc.C - sc.B * f, target, options.max_iterations, df,
              dnu, iterations);
    f += df;
    nu += dnu;
    const double correction = df.norm() / f.norm();
    if (correction <= kRefinementStop || correction > 0.5 * last_correction) break;
    last_correction = correction;
  }
  result.f = std::move(f);
  result.iterations = iterations;
  result.solve_seconds = seconds_since(start);
  return result;
}

}  // namespace specquad::qe::detail
