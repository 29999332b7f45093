// The reference solver: the paper's KKT system (eq. 13) factorised by UMFPACK.
//
// It is solved for the Jacobi-scaled problem (qe_detail.hpp: H with a unit diagonal, B's rows of
// unit norm), which has the same f as eq. 13 and is far better conditioned.

#include <umfpack.h>

#include <chrono>
#include <cmath>
#include <vector>

#include "qe_detail.hpp"
#include "specquad/core/errors.hpp"

namespace specquad::qe::detail {
namespace {

/// Frees UMFPACK's symbolic and numeric objects on scope exit.
struct UmfpackObjects {
  void* symbolic = nullptr;
  void* numeric = nullptr;
  ~UmfpackObjects() {
    if (numeric) umfpack_dl_free_numeric(&numeric);
    if (symbolic) umfpack_dl_free_symbolic(&symbolic);
  }
};

/// The (n+m) x (n+m) KKT matrix [H B^T; B 0], column-major.
CscMatrix kkt_matrix(const SparseMatrix& H, const SparseMatrix& B) {
  const Eigen::Index n = H.rows(), m = B.rows();
  std::vector<Eigen::Triplet<double, std::int64_t>> entries;
  entries.reserve(static_cast<std::size_t>(H.nonZeros() + 2 * B.nonZeros()));
  for (Eigen::Index r = 0; r < H.outerSize(); ++r)
    for (SparseMatrix::InnerIterator it(H, r); it; ++it)
      entries.emplace_back(it.row(), it.col(), it.value());
  for (Eigen::Index r = 0; r < B.outerSize(); ++r)
    for (SparseMatrix::InnerIterator it(B, r); it; ++it) {
      entries.emplace_back(n + it.row(), it.col(), it.value());
      entries.emplace_back(it.col(), n + it.row(), it.value());
    }
  CscMatrix kkt(n + m, n + m);
  kkt.setFromTriplets(entries.begin(), entries.end());
  kkt.makeCompressed();
  return kkt;
}

/// A direct solve's constraint residual above this (relative to max|C|) is an error.
constexpr double kAcceptedResidual = 1e-6;

std::string umfpack_status_text(int status) {
  switch (status) {
    case UMFPACK_ERROR_out_of_memory:
      return "out of memory";
    case UMFPACK_WARNING_singular_matrix:
      return "singular matrix";
    default:
      return "status " + std::to_string(status);
  }
}

const char* kKktAdvice =
    "the constraints are dependent or inconsistent (e.g. two feature curves meeting without a "
    "corner, a vertex constrained twice) or lambda is an eigenvalue of L_r; drop dependent rows "
    "of B, change --lambda slightly, or try --solver al-cholmod";

}  // namespace

QeResult solve_kkt_umfpack(const ScaledProblem& sp, double target, const FactorisationHook& hook) {
  QeResult result;
  auto start = std::chrono::steady_clock::now();
  SparseMatrix H = SparseMatrix(sp.A.transpose()) * sp.A;
  H.makeCompressed();
  const Eigen::Index n = H.rows(), m = sp.B.rows();
  const CscMatrix kkt = kkt_matrix(H, sp.B);
  result.assemble_seconds = seconds_since(start);

  start = std::chrono::steady_clock::now();
  double control[UMFPACK_CONTROL];
  double info[UMFPACK_INFO];
  umfpack_dl_defaults(control);
  UmfpackObjects objects;
  const auto* p = reinterpret_cast<const SuiteSparse_long*>(kkt.outerIndexPtr());
  const auto* i = reinterpret_cast<const SuiteSparse_long*>(kkt.innerIndexPtr());
  const double* x = kkt.valuePtr();
  const SuiteSparse_long size = n + m;
  int status = umfpack_dl_symbolic(size, size, p, i, x, &objects.symbolic, control, info);
  if (status != UMFPACK_OK)
    throw SolverError("UMFPACK symbolic analysis of the " + std::to_string(size) + " x " +
                      std::to_string(size) + " KKT matrix failed: " + umfpack_status_text(status));
  if (hook)
    hook(FactorisationPlan{"the KKT matrix [H B^T; B 0]", FactorisationPlan::Kernel::UmfpackLu,
                           size, info[UMFPACK_FLOPS_ESTIMATE]});
  status = umfpack_dl_numeric(p, i, x, objects.symbolic, &objects.numeric, control, info);
  result.rcond = info[UMFPACK_RCOND];
  if (status == UMFPACK_WARNING_singular_matrix)
    throw SolverError("UMFPACK: the KKT matrix [H B^T; B 0] is singular (rcond " +
                      short_number(result.rcond) + "): " + kKktAdvice);
  if (status != UMFPACK_OK)
    throw SolverError("UMFPACK factorisation of the KKT matrix failed: " +
                      umfpack_status_text(status));
  SuiteSparse_long lnz = 0, unz = 0, n_row = 0, n_col = 0, nz_udiag = 0;
  umfpack_dl_get_lunz(&lnz, &unz, &n_row, &n_col, &nz_udiag, objects.numeric);
  result.factor_nnz = lnz + unz;
  result.factor_seconds = seconds_since(start);

  start = std::chrono::steady_clock::now();
  Eigen::VectorXd rhs = Eigen::VectorXd::Zero(size);
  rhs.tail(m) = sp.C;
  Eigen::VectorXd solution(size);
  status = umfpack_dl_solve(UMFPACK_A, p, i, x, solution.data(), rhs.data(), objects.numeric,
                            control, info);
  if (status != UMFPACK_OK)
    throw SolverError("UMFPACK solve of the KKT system failed: " + umfpack_status_text(status) +
                      " (rcond " + short_number(result.rcond) + "): " + kKktAdvice);
  result.f = solution.head(n);
  if (!result.f.allFinite())
    throw SolverError("UMFPACK: the KKT solution is not finite (rcond " +
                      short_number(result.rcond) + "): " + kKktAdvice);
  // A direct solve cannot iterate to a tolerance; refuse only a clearly wrong answer.
  const double residual = sp.row_norm.cwiseProduct(sp.B * result.f - sp.C).cwiseAbs().maxCoeff();
  const double scale = sp.row_norm.cwiseProduct(sp.C).cwiseAbs().maxCoeff();
  if (residual > std::max(target, kAcceptedResidual * scale))
    throw SolverError("UMFPACK: the KKT solution misses the constraints by max|Bf - C| = " +
                      short_number(residual) + " (rcond " + short_number(result.rcond) +
                      "): " + kKktAdvice);
  result.iterations = 1;
  result.solve_seconds = seconds_since(start);
  return result;
}

}  // namespace specquad::qe::detail
