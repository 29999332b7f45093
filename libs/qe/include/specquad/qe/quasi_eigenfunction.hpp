#pragma once
// The quasi-eigenfunction (paper eqs. 12-14): minimise ||(L_r - lambda I) f||^2 subject to B f = C.
// Two exact solvers: the paper's KKT system with UMFPACK (the reference) and an
// augmented-Lagrangian / Schur-complement CG on one CHOLMOD factorisation of H + rho B^T B (the
// default, faster). Without constraints (closed surfaces with no features) the eigen mode gives the
// generalised Laplace eigenfunction whose eigenvalue is nearest lambda (Dong et al. 2006).
//
// Both constrained solvers work on the Jacobi-scaled problem (unknowns diag(H)^1/2 f, constraint
// rows of unit norm), which has the same minimiser. al-cholmod: rho = 1e5 relative to the scaled
// H's unit diagonal (1e2 if K is then not numerically positive definite); CG on the multipliers
// preconditioned by rho I + (B B^T)^-1, with the nearly dependent constraint directions (the
// eigenvectors of B B^T below 1e-5, at most 64) deflated; iterative refinement of the whole KKT
// system. See src/augmented_cholmod.cpp for the derivation and the measurements behind them.

#include <cstdint>
#include <functional>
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

/// A numeric factorisation about to start, as its symbolic analysis sees it: what
/// QeOptions::before_factorisation is told, so that the caller can say what is coming and how long
/// it may take (solve-qe prints a line when that is more than a second).
struct FactorisationPlan {
  enum class Kernel {
    CholmodSupernodal,  ///< al-cholmod's K: supernodal Cholesky, BLAS-3 on the supernodes
    CholmodSimplicial,  ///< the eigen mode's A - sigma M: simplicial LDL^T, no BLAS
    UmfpackLu,          ///< kkt-umfpack's KKT matrix: multifrontal LU, BLAS-3 on the fronts
  };
  std::string matrix;  ///< what is factorised ("K = H + rho B^T B (rho 1e+05)")
  Kernel kernel = Kernel::CholmodSupernodal;
  std::int64_t rows = 0;  ///< n of the n x n matrix
  double flops = 0.0;     ///< floating-point operations, from the symbolic analysis (UMFPACK:
                          ///< its estimate, an upper bound)

  /// "CHOLMOD supernodal Cholesky", "CHOLMOD simplicial LDL^T", "UMFPACK LU".
  std::string kernel_name() const;
  /// flops at the kernel's rate measured on the examples with one OpenBLAS thread
  /// (quasi_eigenfunction.cpp); a machine twice as fast takes half. Seconds.
  double estimated_seconds() const;
  /// "K = H + rho B^T B (rho 1e+05), 139340 x 139340, by CHOLMOD supernodal Cholesky: 17 GFlop,
  /// about 1.2 s" (UMFPACK: "at most N GFlop").
  std::string summary() const;
};

/// Options of solve-qe; each field is a flag of the same name and a manifest parameter.
struct QeOptions {
  Solver solver = Solver::AugmentedCholmod;  ///< --solver
  Mode mode = Mode::Auto;                    ///< --mode: auto = eigen iff B has no rows
  /// --tolerance: al-cholmod stops when max|Bf - C| <= tolerance * max|C|, or when max|Bf - C| is
  /// at the rounding error of computing B f (32 eps max_i sum_j |B_ij f_j|), if that is larger.
  double tolerance = 1e-12;
  int max_iterations = 200;  ///< --max-iterations: CG iterations of al-cholmod, in all rounds
  /// Called before every numeric factorisation, after its symbolic analysis (progress lines in
  /// the app; not a parameter); may be empty.
  std::function<void(const FactorisationPlan&)> before_factorisation;
  /// Eigen mode: called every 10 s once the Lanczos search has run for 2 s, with the solves with
  /// the factor so far and the seconds elapsed (progress lines; the search has no reliable time
  /// estimate, and the results do not depend on the calls); may be empty.
  std::function<void(int solves, double seconds)> on_eigen_progress;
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
  Eigen::VectorXd f;              ///< #V
  Mode mode = Mode::Constrained;  ///< the mode actually used
  Solver solver = Solver::AugmentedCholmod;
  double energy = 0.0;                 ///< ||(L - lambda I) f||^2
  double constraint_residual_max = 0;  ///< max |B f - C| (0 in eigen mode)
  double factor_seconds = 0.0;         ///< symbolic and numeric factorisation(s)
  double solve_seconds = 0.0;          ///< everything after the factorisation
  std::int64_t factor_nnz = 0;         ///< nonzeros of the factor (L of LL^T, or L+U)
  int iterations = 0;                  ///< CG iterations (al-cholmod), Lanczos restarts (eigen
                                       ///< mode), 1 for kkt-umfpack
  double eigenvalue = 0.0;             ///< eigen mode: the eigenvalue mu used (W f = mu M f)
  int n_cluster = 0;  ///< eigen mode: eigenvalues within 0.5% of it whose vectors f combines
  std::string blas;   ///< BLAS library CHOLMOD runs on (for benchmarks)
  double assemble_seconds = 0.0;  ///< scaling the problem (and, kkt-umfpack, forming H and
                                  ///< the KKT matrix); al-cholmod's K counts as factorising
  double penalty = 0.0;           ///< al-cholmod: rho of K = H + rho B^T B, scaled problem
  double rcond = 0.0;             ///< the factorisation's reciprocal condition estimate
                                  ///< (CHOLMOD's or UMFPACK's; of the scaled matrix)
  std::string ordering;           ///< CHOLMOD's fill-reducing ordering ("amd", "metis", ...)
  int n_deflated = 0;             ///< al-cholmod: nearly dependent constraint directions
                                  ///< handled exactly (deflated) in the CG
  int n_components = 1;           ///< connected pieces of the surface, each solved alone
  int n_eigen_components = 0;     ///< of them, solved in the eigen mode (mode is
                                  ///< constrained if any piece is; eigenvalue is the
                                  ///< first eigen piece's)
};

/// Solves the QE problem. A surface of several connected pieces (L's pattern; only when W is
/// given, as solve-qe always does) is solved piece by piece, each in its own mode under Mode::Auto
/// (eigen iff the piece has no constraint row), an eigen piece's f scaled to the constrained
/// pieces' largest |f| (or the first piece's). Throws SolverError naming the number that went wrong
/// (a singular KKT, a failed factorisation, no convergence) and what to change; InvalidInput for
/// inconsistent sizes, or for Mode::Constrained with a piece that has no constraints.
QeResult solve_quasi_eigenfunction(const QeProblem& problem, const QeOptions& options);

/// H = (L - lambda I)^T (L - lambda I), #V x #V symmetric positive semi-definite (eq. 14).
SparseMatrix qe_hessian(const SparseMatrix& L, double lambda);

}  // namespace specquad::qe
