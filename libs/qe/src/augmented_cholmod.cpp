// The default solver: the KKT system of eq. 13 solved exactly through one supernodal Cholesky
// factorisation of the augmented Hessian and deflated, preconditioned CG on the multipliers.
//
// For the KKT system [H B^T; B 0][f; nu] = [g; c], adding rho B^T (B f - c) = 0 to the first row
// gives
//   K f + B^T nu = g + rho B^T c,   K = H + rho B^T B   (positive definite if the QP is well
//   posed),
// so f = K^-1 (g + rho B^T c - B^T nu), and B f = c becomes the #B x #B system
//   S nu = B K^-1 (g + rho B^T c) - c,   S = B K^-1 B^T,
// whose residual is exactly B f - c. K = G^T G with G = [A; sqrt(rho) B], A = L - lambda I, is
// factorised from G (CholmodFactor::factorize_normal), so H is never formed.
//
// The problem is Jacobi-scaled first (qe_detail.hpp): H has a unit diagonal, B unit-norm rows.
// With Gram = B B^T and G_H = B H^-1 B^T, S^-1 = rho I + G_H^-1. Rows that are nearly linearly
// dependent (two curves' overlapping stencils at a corner) give Gram, and hence S, eigenvalues
// down to ~1e-12, which plain CG cannot resolve. So:
//  * the eigenvectors Y of Gram with eigenvalues below kDeflationThreshold (at most
//    kMaxDeflation) are deflated: S Y is computed once (one blocked solve) and CG runs on the
//    S-orthogonal complement (Saad, Yeung, Erhel, Guyomarc'h 2000), and
//  * the preconditioner approximates G_H^-1 ~ Gram^-1 (H^-1 ~ diag(H)^-1 = I on the rough stencil
//    rows): P = rho I + (Gram + kGramShift I)^-1, one small sparse solve per iteration.
//
// rho = kPenalties[0]: a larger rho clusters P S closer to 1 but makes K worse conditioned; the
// rounding that costs is removed by iterative refinement of the whole KKT system (each round one
// more CG solve with the same factors, on the residuals computed with the exact A and B), so the
// answer agrees with the KKT/UMFPACK one to rounding. Measured on the examples (prep-features
// --target-quads 1000, 47k-67k vertices, 1900-4600 constraints), CG iterations in all rounds:
//   rho (scaled)      1e3   1e4   1e5   1e6        deflation threshold 1e-4 / 1e-4 / 1e-5 / 1e-5
//   star              24    11    7     5
//   square            17    9     7     5
//   fandisk, block    5-8   3-4   2-3   2
//   beetle            38    22    18    12         (needle triangles; KKT rcond 4e-10)
// with agreement to kkt-umfpack of 1e-11 (beetle: 4e-8 .. 3e-7 for every rho; its KKT system is
// that ill-conditioned). Without deflation, star does not converge at all (B B^T has eigenvalues
// down to 2e-12: rows kept by build-operators' dependence tolerance 1e-6).

#include <chrono>
#include <cmath>
#include <limits>

#include <Eigen/Eigenvalues>

#include "constraint_space.hpp"
#include "qe_detail.hpp"
#include "specquad/core/errors.hpp"

namespace specquad::qe::detail {
namespace {

/// rho, relative to the scaled H's unit diagonal; the second if K is not numerically positive
/// definite with the first.
constexpr double kPenalties[] = {1e5, 1e2};
constexpr double kGramShift = 1e-6;
constexpr double kDeflationThreshold = 1e-5;
constexpr Eigen::Index kMaxDeflation = 64;
/// The constraint residual is accepted at kRoundingFloor eps sum_j |B_ij f_j| when that exceeds
/// the requested tolerance (needle triangles give stencil rows with huge entries).
constexpr double kRoundingFloor = 32.0;
/// Solves of the KKT system: the first, then refinement rounds. Refinement stops once the
/// correction is below kRefinementStop relative to f or no longer halves.
constexpr int kMaxRounds = 5;
constexpr double kRefinementStop = 1e-10;
/// CG stops (keeping its best iterate) after this many iterations without a new best residual:
/// beyond the rounding floor of one round, the next refinement round does better.
constexpr int kStagnationWindow = 8;

/// G = [A; sqrt(rho) B], so that G^T G = A^T A + rho B^T B = K (row-major, compressed).
SparseMatrix stacked(const SparseMatrix& A, const SparseMatrix& B, double rho) {
  SparseMatrix G(A.rows() + B.rows(), A.cols());
  G.reserve(A.nonZeros() + B.nonZeros());
  G.topRows(A.rows()) = A;
  G.bottomRows(B.rows()) = std::sqrt(rho) * B;
  G.makeCompressed();
  return G;
}

/// `target`: the tolerance times max|C|, or the rounding floor of B f if that is larger.
std::string not_converged(double residual, double target, int iterations) {
  return "al-cholmod did not converge: max|Bf - C| = " + short_number(residual) + " after " +
         std::to_string(iterations) + " CG iterations (target " + short_number(target) +
         "); the constraints may be nearly dependent or inconsistent: try --solver kkt-umfpack, "
         "a larger --max-iterations, or a looser --tolerance";
}

/// The Schur-complement CG on one factorisation of K, with its deflation space.
class SchurSolver {
 public:
  SchurSolver(const CholmodFactor& K, const ScaledProblem& sp, double rho)
      : K_(K),
        sp_(sp),
        Bt_(sp.B.transpose()),
        rho_(rho),
        space_(sp.B, kGramShift, kDeflationThreshold, kMaxDeflation) {
    const Eigen::MatrixXd& Y = space_.deflation_basis();
    if (Y.cols() == 0) return;
    U_ = K_.solve_columns(Eigen::MatrixXd(Bt_ * Y));  // K^-1 B^T Y
    Z_ = sp.B * U_;                                   // S Y
    const Eigen::MatrixXd E = 0.5 * (Y.transpose() * Z_ + Z_.transpose() * Y);
    // Pseudo-inverse: exactly dependent rows make S, hence E, singular.
    Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(E);
    const double cutoff = 1e-14 * eig.eigenvalues().cwiseAbs().maxCoeff();
    const Eigen::VectorXd inverse =
        eig.eigenvalues().unaryExpr([cutoff](double e) { return e > cutoff ? 1.0 / e : 0.0; });
    E_pinv_ = eig.eigenvectors() * inverse.asDiagonal() * eig.eigenvectors().transpose();
  }

  Eigen::Index n_deflated() const { return space_.deflation_basis().cols(); }

  /// Solves [H B^T; B 0][f; nu] = [g; c] until max|row_norm (B f - c)| <= target or CG
  /// stagnates; returns the best iterate. Throws SolverError once `iterations` (the running
  /// total) reaches `max_iterations`.
  void solve(const Eigen::VectorXd& g, const Eigen::VectorXd& c, double target, int max_iterations,
             Eigen::VectorXd& f, Eigen::VectorXd& nu, int& iterations) const {
    const SparseMatrix& B = sp_.B;
    const Eigen::MatrixXd& Y = space_.deflation_basis();
    f = K_.solve(Eigen::VectorXd(g + rho_ * (Bt_ * c)));
    nu = Eigen::VectorXd::Zero(B.rows());
    Eigen::VectorXd r = B * f - c;  // = rhs - S nu
    if (Y.cols() > 0) {             // start S-orthogonal to the deflation space
      const Eigen::VectorXd coarse = E_pinv_ * (Y.transpose() * r);
      nu += Y * coarse;
      f -= U_ * coarse;
      r = B * f - c;
    }
    double residual = unscaled(r);
    Eigen::VectorXd best_f = f, best_nu = nu;
    double best = residual;
    int since_best = 0;
    Eigen::VectorXd z = precondition(r);
    Eigen::VectorXd p = deflate(z);
    double rz = r.dot(z);
    while (residual > target && since_best < kStagnationWindow) {
      if (iterations >= max_iterations) throw SolverError(not_converged(best, target, iterations));
      const Eigen::VectorXd w = K_.solve(Eigen::VectorXd(Bt_ * p));  // K^-1 B^T p
      const Eigen::VectorXd q = B * w;                               // S p
      const double pq = p.dot(q);
      ++iterations;
      if (!(pq > 0.0) || !std::isfinite(pq)) break;  // S is singular along p: keep the best
      const double alpha = rz / pq;
      nu += alpha * p;
      f -= alpha * w;
      r = B * f - c;
      residual = unscaled(r);
      if (residual < best) {
        best = residual, best_f = f, best_nu = nu, since_best = 0;
      } else {
        ++since_best;
      }
      z = precondition(r);
      const double rz_next = r.dot(z);
      p = deflate(z) + (rz_next / rz) * p;
      rz = rz_next;
    }
    f = std::move(best_f);
    nu = std::move(best_nu);
  }

  /// The rounding error of computing the residual B f - C for this f, in the caller's units:
  /// kRoundingFloor eps max_i row_norm_i sum_j |B_ij f_j|. No solver can certify less.
  double rounding_floor(const Eigen::VectorXd& f) const {
    if (sp_.B.rows() == 0) return 0.0;
    const Eigen::VectorXd magnitude = sp_.B.cwiseAbs() * f.cwiseAbs();
    return kRoundingFloor * std::numeric_limits<double>::epsilon() *
           sp_.row_norm.cwiseProduct(magnitude).maxCoeff();
  }

  /// The KKT residual's first block for g = 0: -(H f + B^T nu), H = A^T A.
  Eigen::VectorXd stationarity_defect(const Eigen::VectorXd& f, const Eigen::VectorXd& nu) const {
    return -(sp_.A.transpose() * (sp_.A * f) + Bt_ * nu);
  }

  /// max_i |b_i| |r_i|: a scaled residual in the caller's (unscaled) constraint units.
  double unscaled(const Eigen::VectorXd& r) const {
    return r.size() ? sp_.row_norm.cwiseProduct(r).cwiseAbs().maxCoeff() : 0.0;
  }

 private:
  Eigen::VectorXd precondition(const Eigen::VectorXd& r) const {
    return rho_ * r + space_.gram_solve(r);
  }
  /// z - Y E^+ (S Y)^T z: removes z's S-component along the deflation space.
  Eigen::VectorXd deflate(const Eigen::VectorXd& z) const {
    if (Z_.cols() == 0) return z;
    return z - space_.deflation_basis() * (E_pinv_ * (Z_.transpose() * z));
  }

  const CholmodFactor& K_;
  const ScaledProblem& sp_;
  SparseMatrix Bt_;
  double rho_;
  ConstraintSpace space_;
  Eigen::MatrixXd U_, Z_, E_pinv_;
};

/// Factorises K = G^T G with the first penalty of kPenalties for which it is numerically
/// positive definite (a huge rho can swamp a small but positive curvature of H along the
/// constraints' null space); returns that rho, and G. The first attempt also does the symbolic
/// analysis (every G has the same pattern). Throws SolverError if none works: then H
/// itself is singular on the null space of B.
double factorize_augmented(CholmodFactor& chol, const ScaledProblem& sp, SparseMatrix& G,
                           const FactorisationHook& hook) {
  std::string failure;
  for (double rho : kPenalties) {
    G = stacked(sp.A, sp.B, rho);
    const std::string label = "K = H + rho B^T B (rho " + short_number(rho) + ")";
    if (rho == kPenalties[0]) chol.analyze_normal(G);  // what factorize_normal would do first
    announce(hook, chol, label, FactorisationPlan::Kernel::CholmodSupernodal);
    try {
      chol.factorize_normal(G, label);
      return rho;
    } catch (const SolverError& e) {
      failure = e.what();
    }
  }
  throw SolverError(failure +
                    ": lambda is (nearly) an eigenvalue of L_r with an eigenfunction the "
                    "constraints do not fix; change --lambda slightly");
}

}  // namespace

QeResult solve_augmented_cholmod(const ScaledProblem& sp, double target, int max_iterations,
                                 const FactorisationHook& hook) {
  QeResult result;
  auto start = std::chrono::steady_clock::now();
  CholmodFactor chol(CholmodFactor::Method::SupernodalLLT, CholmodFactor::Ordering::Amd);
  SparseMatrix G;
  const double rho = factorize_augmented(chol, sp, G, hook);
  result.penalty = rho;
  result.factor_seconds = seconds_since(start);
  result.factor_nnz = chol.factor_nnz();
  result.rcond = chol.rcond();
  result.ordering = chol.ordering();

  start = std::chrono::steady_clock::now();
  const SchurSolver schur(chol, sp, rho);
  const Eigen::Index n = sp.A.rows();
  Eigen::VectorXd f = Eigen::VectorXd::Zero(n), nu = Eigen::VectorXd::Zero(sp.B.rows());
  Eigen::VectorXd df, dnu;
  int iterations = 0;
  double residual = std::numeric_limits<double>::infinity();
  double last_correction = std::numeric_limits<double>::infinity();
  double accepted = target;
  for (int round = 0; round < kMaxRounds; ++round) {
    const Eigen::VectorXd g =
        round == 0 ? Eigen::VectorXd::Zero(n) : schur.stationarity_defect(f, nu);
    // The residual cannot be computed more accurately than its rounding error.
    const double goal = std::max(target, round == 0 ? 0.0 : schur.rounding_floor(f));
    schur.solve(g, sp.C - sp.B * f, goal, max_iterations, df, dnu, iterations);
    f += df;
    nu += dnu;
    residual = schur.unscaled(sp.B * f - sp.C);
    const double correction = df.norm() / std::max(f.norm(), 1e-300);
    accepted = std::max(target, schur.rounding_floor(f));
    if (round > 0 && residual <= accepted &&
        (correction <= kRefinementStop || correction > 0.5 * last_correction))
      break;
    last_correction = round > 0 ? correction : last_correction;
  }
  if (!(residual <= accepted)) throw SolverError(not_converged(residual, accepted, iterations));
  result.f = std::move(f);
  result.iterations = iterations;
  result.n_deflated = static_cast<int>(schur.n_deflated());
  result.solve_seconds = seconds_since(start);
  return result;
}

}  // namespace specquad::qe::detail
