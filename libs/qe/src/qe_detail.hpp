#pragma once
// Internals shared by the QE solvers (not installed; libs/qe/src only).

#include <chrono>

#include "specquad/qe/cholmod_factor.hpp"
#include "specquad/qe/quasi_eigenfunction.hpp"

namespace specquad::qe::detail {

/// B with every row scaled to unit Euclidean norm, C scaled alike: D B f = D C, D = diag(1/|b_i|).
/// Row scaling changes neither the feasible set nor the minimiser.
struct ScaledConstraints {
  SparseMatrix B;            ///< #B x #V, unit-norm rows
  Eigen::VectorXd C;         ///< #B
  Eigen::VectorXd row_norm;  ///< #B: |b_i| of the input rows
};

/// Scales `B` (#B x #V) and `C` (#B). Throws InvalidInput naming the first empty row.
ScaledConstraints scale_constraints(const SparseMatrix& B, const Eigen::VectorXd& C);

/// A = L - lambda I (#V x #V, row-major), so that H = A^T A (eq. 14).
SparseMatrix shifted_operator(const SparseMatrix& L, double lambda);

/// mean diag(H) = ||A||_F^2 / #V for H = A^T A: the typical curvature of the energy along one
/// unknown; the solvers scale the constraint block to it.
double mean_hessian_diagonal(const SparseMatrix& A);

/// max_i |(B f - C)_i| with the caller's (unscaled) B and C; 0 if B has no rows.
double constraint_residual_max(const SparseMatrix& B, const Eigen::VectorXd& C,
                               const Eigen::VectorXd& f);

/// ||(L - lambda I) f||^2.
double qe_energy(const SparseMatrix& L, double lambda, const Eigen::VectorXd& f);

/// A symmetric row-major matrix as CHOLMOD's column-major input (same entries).
CscMatrix to_csc(const SparseMatrix& symmetric);

/// The constrained solvers, for A = shifted_operator(L, lambda). The result has f, iterations,
/// timings, factor_nnz and rcond filled (energy and residual are filled by the caller).
QeResult solve_kkt_umfpack(const SparseMatrix& A, const ScaledConstraints& sc,
                           const QeOptions& options);
QeResult solve_augmented_cholmod(const SparseMatrix& A, const ScaledConstraints& sc,
                                 const QeProblem& problem, const QeOptions& options);

/// The eigen mode: the eigenpair of W f = mu M f with mu nearest lambda (f, eigenvalue, timings).
QeResult solve_eigen_mode(const QeProblem& problem);

/// Seconds since `start`.
inline double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

/// A short number for messages ("3.2e-09").
std::string short_number(double x);

}  // namespace specquad::qe::detail
