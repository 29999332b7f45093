#pragma once
// Internals shared by the QE solvers (not installed; libs/qe/src only).

#include <chrono>
#include <functional>
#include <string>
#include <vector>

#include "specquad/qe/cholmod_factor.hpp"
#include "specquad/qe/quasi_eigenfunction.hpp"

namespace specquad::qe::detail {

/// The constrained problem after symmetric diagonal (Jacobi) scaling: with D = diag(H), the
/// unknowns are g = D^1/2 f, so that H' = D^-1/2 H D^-1/2 has a unit diagonal, and the
/// constraint rows of B D^-1/2 are scaled to unit norm. Neither changes the minimiser; both make
/// one penalty weight and one preconditioner fit everywhere (diag H spans seven orders of
/// magnitude on meshes with needle triangles: L_r's rows scale with 1 / (area r)).
struct ScaledProblem {
  SparseMatrix A;                ///< #V x #V: (L - lambda I) D^-1/2, so H' = A^T A
  SparseMatrix B;                ///< #B x #V: unit-norm rows of B D^-1/2
  Eigen::VectorXd C;             ///< #B, scaled like B's rows
  Eigen::VectorXd row_norm;      ///< #B: |row of B D^-1/2|; residual_i = row_norm_i (B g - C)_i
  Eigen::VectorXd column_scale;  ///< #V: D^-1/2, so f = column_scale .* g
};

/// Scales (L - lambda I) and (B, C) as above. Throws InvalidInput naming the first empty row of B.
ScaledProblem equilibrate(const SparseMatrix& L, double lambda, const SparseMatrix& B,
                          const Eigen::VectorXd& C);

/// max_i |(B f - C)_i| with the caller's (unscaled) B and C; 0 if B has no rows.
double constraint_residual_max(const SparseMatrix& B, const Eigen::VectorXd& C,
                               const Eigen::VectorXd& f);

/// ||(L - lambda I) f||^2.
double qe_energy(const SparseMatrix& L, double lambda, const Eigen::VectorXd& f);

/// A symmetric row-major matrix as CHOLMOD's column-major input (same entries).
CscMatrix to_csc(const SparseMatrix& symmetric);

/// QeOptions::before_factorisation (may be empty).
using FactorisationHook = std::function<void(const FactorisationPlan&)>;

/// Calls `hook`, if set, with the plan of the numeric factorisation `chol` has analysed.
void announce(const FactorisationHook& hook, const CholmodFactor& chol, const std::string& matrix,
              FactorisationPlan::Kernel kernel);

/// The constrained solvers on the scaled problem. They return g (f = column_scale .* g) with
/// iterations, timings, factor_nnz and rcond filled; energy and residual are the caller's.
/// `target` bounds max_i row_norm_i |(B g - C)_i| = max|B f - C| in the caller's units.
QeResult solve_kkt_umfpack(const ScaledProblem& sp, double target, const FactorisationHook& hook);
QeResult solve_augmented_cholmod(const ScaledProblem& sp, double target, int max_iterations,
                                 const FactorisationHook& hook);

/// The eigen mode: the eigenpair of W f = mu M f with mu nearest lambda (f, eigenvalue, timings).
/// QeOptions::on_eigen_progress (may be empty).
using EigenProgress = std::function<void(int, double)>;
QeResult solve_eigen_mode(const QeProblem& problem, const FactorisationHook& hook,
                          const EigenProgress& progress = {});

/// The connected pieces of the surface: the vertex sets of the connected components of L's
/// pattern, each sorted, ordered by their smallest vertex.
std::vector<std::vector<int>> connected_pieces(const SparseMatrix& L);

/// A QE problem restricted to one connected piece: its vertices (the caller's numbering, the
/// piece's vertex i is the caller's vertices[i]), the caller's rows of B it keeps (those whose
/// first column lies on the piece), and L, W, mass, B, C renumbered. Throws SolverError if a row
/// of L, W or a kept row of B reaches another piece.
struct PieceProblem {
  std::vector<int> vertices;
  std::vector<int> constraint_rows;
  QeProblem problem;
};
PieceProblem restrict_to_piece(const QeProblem& p, const std::vector<int>& vertices);

/// Seconds since `start`.
inline double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

/// A short number for messages ("3.2e-09").
std::string short_number(double x);

}  // namespace specquad::qe::detail
