#pragma once
// A reusable CHOLMOD factorisation of a sparse symmetric matrix.
//
// The symbolic analysis (fill-reducing ordering, elimination tree, supernodes) is done once by
// analyze() and reused by every factorize() of a matrix with the same nonzero pattern, so a
// Gauss-Newton loop that refactors J^T J + ... each iteration pays only the numeric part.
//
//   CholmodFactor chol(CholmodFactor::Method::SupernodalLLT);
//   chol.analyze(K);              // once per pattern
//   chol.factorize(K, "K");       // numeric; throws SolverError if K is not positive definite
//   Eigen::VectorXd x = chol.solve(b);
//
// A matrix of the form K = G^T G (normal equations, e.g. J^T J + mu I written as G = [J; sqrt(mu)
// I]) can be factorised from G directly with analyze_normal / factorize_normal: CHOLMOD forms the
// product column by column inside the factorisation, which is faster than forming it first.
//
// SupernodalLLT is the fast one (dense BLAS-3 kernels on supernodes) for positive definite
// matrices; SimplicialLDLT factors symmetric indefinite matrices without pivoting (A - sigma B in
// shift-invert eigen solves), and fails only on an exactly zero pivot.

#include <cstdint>
#include <memory>
#include <string>

#include <Eigen/Core>
#include <Eigen/SparseCore>

namespace specquad::qe {

/// Column-major sparse matrix with 64-bit indices: CHOLMOD's "long" interface reads it in place.
using CscMatrix = Eigen::SparseMatrix<double, Eigen::ColMajor, std::int64_t>;

/// One CHOLMOD factorisation P A P^T = L L^T (or L D L^T) of an n x n symmetric matrix A.
/// Only the upper triangle of the matrix passed in is read (the full matrix may be passed).
/// Not copyable; movable (a moved-from factor may only be destroyed or assigned to). solve()
/// reuses workspace inside the object: do not call it from two threads at once.
class CholmodFactor {
 public:
  enum class Method {
    SupernodalLLT,   ///< positive definite A; supernodal, BLAS-3
    SimplicialLDLT,  ///< symmetric A, possibly indefinite; no pivoting
  };

  /// Fill-reducing ordering. Metis gives ~25% less fill than Amd on surface meshes but its
  /// analysis costs about twice a numeric factorisation: use it when the analysis is reused many
  /// times. Auto is CHOLMOD's default (AMD, then METIS if AMD's fill is poor).
  enum class Ordering { Auto, Amd, Metis };

  explicit CholmodFactor(Method method = Method::SupernodalLLT, Ordering ordering = Ordering::Amd);
  ~CholmodFactor();
  CholmodFactor(CholmodFactor&&) noexcept;
  CholmodFactor& operator=(CholmodFactor&&) noexcept;
  CholmodFactor(const CholmodFactor&) = delete;
  CholmodFactor& operator=(const CholmodFactor&) = delete;

  /// Symbolic analysis of the pattern of A (n x n, compressed). Replaces any earlier analysis.
  /// Throws InvalidInput if A is not square, SolverError if CHOLMOD fails (out of memory).
  void analyze(const CscMatrix& A);

  /// Numeric factorisation of A, whose pattern must be the analysed one or a subset of it
  /// (analyze() is called first if nothing was analysed yet; entries outside the analysed
  /// pattern give a wrong factor, so call analyze() again when the pattern changes). `label` names
  /// A in error messages ("K = H + rho B^T B"). Throws SolverError if A is not positive definite
  /// (LLT) or has a zero pivot (LDLT), naming the column of the failing pivot.
  void factorize(const CscMatrix& A, const std::string& label);

  /// Symbolic analysis of G^T G for a row-major G (#rows x n, compressed); only its pattern is
  /// read. Replaces any earlier analysis.
  void analyze_normal(const Eigen::SparseMatrix<double, Eigen::RowMajor, std::int64_t>& G);

  /// Numeric factorisation of G^T G (the analysed pattern; analyze_normal() is called first if
  /// nothing was analysed). Throws SolverError as factorize().
  void factorize_normal(const Eigen::SparseMatrix<double, Eigen::RowMajor, std::int64_t>& G,
                        const std::string& label);

  /// x = A^-1 b for the last factorised A; b has n entries.
  Eigen::VectorXd solve(const Eigen::Ref<const Eigen::VectorXd>& b) const;
  /// X = A^-1 B for n x k right-hand sides (one blocked solve, faster than k single ones).
  Eigen::MatrixXd solve_columns(const Eigen::Ref<const Eigen::MatrixXd>& b) const;

  /// True once factorize() succeeded.
  bool factorized() const;
  /// n.
  std::int64_t rows() const;
  /// Nonzeros of the factor L (for a supernodal factor: of its supernodes, including the
  /// explicit zeros inside them).
  std::int64_t factor_nnz() const;
  /// CHOLMOD's cheap reciprocal condition estimate (min/max diagonal of L, squared); 0 if singular.
  double rcond() const;
  /// Floating-point operations of the numeric factorisation (from the symbolic analysis).
  double factor_flops() const;
  /// The ordering chosen by the analysis: "amd", "metis", "nesdis", "natural", ...
  std::string ordering() const;

  struct State;  ///< CHOLMOD's common, factor and workspace (opaque)

 private:
  std::unique_ptr<State> state_;
};

/// The BLAS/LAPACK shared libraries mapped into this process (from /proc/self/maps), as
/// "; "-separated resolved paths, e.g. "/usr/lib/x86_64-linux-gnu/openblas-pthread/libblas.so.3";
/// "unknown" if none is found (static BLAS, or no /proc).
std::string loaded_blas_libraries();

}  // namespace specquad::qe
