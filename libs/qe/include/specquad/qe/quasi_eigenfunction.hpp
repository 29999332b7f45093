#pragma once
// The quasi-eigenfunction (paper eqs. 12-14): minimise ||(L_r - lambda I) f||^2 subject to B f = C.
// Two exact solvers: the paper's KKT system with UMFPACK (the reference) and an augmented-Lagrangian
// / Schur-complement CG on one CHOLMOD factorisation of H + rho B^T B (the default, faster).
// Without constraints (closed surfaces with no features) the eigen mode gives the generalised
// Laplace eigenfunction whose eigenvalue is nearest lambda (Dong et al. 2006).

#include <cstdint>
#include <string>

#include <Eigen/Core>
#include <Eigen/SparseCore>

namespace specquad::qe {

/// Row-major sparse matrix as stored in states (store::SparseMatrix has the same layout).
using SparseMatrix = Eigen::SparseMatrix<double, Eigen::RowMajor, std::int64_t>;

enum class Solver { KktUmfpack, AugmentedCholmod };
enum class Mode { Auto, Constrained, Eigen };

/// "kkt-umfpack" / "al-cholmod" and back; parse throws InvalidInput listing the choices.
std::string solver_name(Solver s);
Solver parse_solver(const std::string& name);
std::string mode_name(Mode m);
Mode parse_mode(const std::string& name);

/// Options of solve-qe; each field is a flag of the same name and a manifest parameter.
struct QeOptions {
  Solver solver = Solver::AugmentedCholmod;  ///< --solver
  Mode mode = Mode::Auto;                    ///< --mode: auto = eigen iff B has no rows
  double tolerance = 1e-12;  ///< --tolerance: stop when max|Bf - C| <= tolerance * max|C|
  int max_iterations = 200;  ///< --max-iterations of the augmented-Lagrangian solver
};

/// The problem. L is #V x #V (L_r, not symmetric), B is #B x #V, C has #B entries.
/// For the eigen mode, W (#V x #V, symmetric cot stiffness, negative semi-definite) and mass
/// (#V, positive: r_i A_i / 3) define W f = mu diag(mass) f, so that L = diag(mass)^-1 W.
struct QeProblem {
  SparseMatrix L;
  SparseMatrix B;
  Eigen::VectorXd C;
  SparseMatrix W;
  Eigen::VectorXd mass;
  double lambda = 0.0;  ///< negative
};

/// What the solve produced, with the manifest's metric names.
struct QeResult {
  Eigen::VectorXd f;                  ///< #V
  Mode mode = Mode::Constrained;      ///< the mode actually used
  Solver solver = Solver::AugmentedCholmod;
  double energy = 0.0;                ///< ||(L - lambda I) f||^2
  double constraint_residual_max = 0; ///< max |B f - C| (0 in eigen mode)
  double factor_seconds = 0.0;        ///< numeric (and symbolic) factorisation
  double solve_seconds = 0.0;         ///< everything after the factorisation
  std::int64_t factor_nnz = 0;        ///< nonzeros of the factor (L of LL^T, or L+U)
  int iterations = 0;                 ///< outer iterations (AL solver), 1 for direct
  double eigenvalue = 0.0;            ///< eigen mode: the eigenvalue mu used (W f = mu M f)
  std::string blas;                   ///< BLAS library CHOLMOD runs on (for benchmarks)
  double assemble_seconds = 0.0;      ///< forming H and K (or the KKT matrix), before factorising
  double penalty = 0.0;               ///< al-cholmod: rho of K = H + rho B^T B (B rows unit norm)
  double rcond = 0.0;                 ///< the factorisation's reciprocal condition estimate
  std::string ordering;               ///< CHOLMOD's fill-reducing ordering ("amd", "metis", ...)
};

/// Solves the QE problem. Throws SolverError naming the number that went wrong (a singular KKT,
/// a failed factorisation, no convergence) and what to change; InvalidInput for inconsistent sizes.
QeResult solve_quasi_eigenfunction(const QeProblem& problem, const QeOptions& options);

/// H = (L - lambda I)^T (L - lambda I), #V x #V symmetric positive semi-definite (eq. 14).
SparseMatrix qe_hessian(const SparseMatrix& L, double lambda);

}  // namespace specquad::qe
