#include "specquad/qe/cholmod_factor.hpp"

#include <cholmod.h>

#include <algorithm>
#include <fstream>
#include <set>
#include <sstream>
#include <thread>
#include <type_traits>

#include "specquad/core/capped_openmp_teams.hpp"
#include "specquad/core/errors.hpp"
#include "supernodal_solve.hpp"

namespace specquad::qe {

static_assert(std::is_same_v<SuiteSparse_long, std::int64_t> ||
                  sizeof(SuiteSparse_long) == sizeof(std::int64_t),
              "CHOLMOD's long interface must match std::int64_t");

struct CholmodFactor::State {
  cholmod_common common{};
  cholmod_factor* factor = nullptr;
  // Workspace of cholmod_l_solve2, reused between solves.
  cholmod_dense* x = nullptr;
  cholmod_dense* y = nullptr;
  cholmod_dense* e = nullptr;
  bool factorized = false;
  Method method;
  // The two-thread split of a supernodal factor's tree (supernodal_solve.hpp); made by the first
  // solve after an analysis, kept by refactorisations (they keep the structure).
  std::unique_ptr<detail::SupernodalSchedule> schedule;

  State(Method m, Ordering ordering) : method(m) {
    cholmod_l_start(&common);
    common.print = 0;  // errors are reported by exceptions, not printed
    if (ordering != Ordering::Auto) {
      common.nmethods = 1;
      common.method[0].ordering = ordering == Ordering::Amd ? CHOLMOD_AMD : CHOLMOD_METIS;
      common.postorder = 1;
    }
    if (m == Method::SupernodalLLT) {
      common.supernodal = CHOLMOD_SUPERNODAL;
      common.final_ll = 1;
    } else {
      common.supernodal = CHOLMOD_SIMPLICIAL;
      common.final_ll = 0;
    }
  }
  ~State() {
    free_factor();
    cholmod_l_finish(&common);
  }
  void free_factor() {
    if (factor) cholmod_l_free_factor(&factor, &common);
    if (x) cholmod_l_free_dense(&x, &common);
    if (y) cholmod_l_free_dense(&y, &common);
    if (e) cholmod_l_free_dense(&e, &common);
    schedule.reset();
    factorized = false;
  }
};

namespace {

/// Factor size from which solve() runs its two halves on two threads.
constexpr std::size_t kParallelSolveEntries = 2'000'000;

using RowMajorMatrix = Eigen::SparseMatrix<double, Eigen::RowMajor, std::int64_t>;

/// A read-only CHOLMOD view of compressed column arrays (nrow x ncol, 64-bit indices, sorted).
cholmod_sparse view_columns(Eigen::Index nrow, Eigen::Index ncol, Eigen::Index nnz,
                            const std::int64_t* p, const std::int64_t* i, const double* x,
                            int stype) {
  cholmod_sparse s{};
  s.nrow = static_cast<std::size_t>(nrow);
  s.ncol = static_cast<std::size_t>(ncol);
  s.nzmax = static_cast<std::size_t>(nnz);
  s.p = const_cast<std::int64_t*>(p);
  s.i = const_cast<std::int64_t*>(i);
  s.nz = nullptr;
  s.x = const_cast<double*>(x);
  s.z = nullptr;
  s.stype = stype;
  s.itype = CHOLMOD_LONG;
  s.xtype = CHOLMOD_REAL;
  s.dtype = CHOLMOD_DOUBLE;
  s.sorted = 1;
  s.packed = 1;
  return s;
}

/// A read-only CHOLMOD view of A's upper triangle (stype = 1); A must be compressed.
cholmod_sparse view_upper(const CscMatrix& A) {
  return view_columns(A.rows(), A.cols(), A.nonZeros(), A.outerIndexPtr(), A.innerIndexPtr(),
                      A.valuePtr(), 1);
}

/// A CHOLMOD view of a column-major block with leading dimension `stride`.
cholmod_dense view_dense(const double* data, Eigen::Index rows, Eigen::Index cols,
                         Eigen::Index stride) {
  cholmod_dense d{};
  d.nrow = static_cast<std::size_t>(rows);
  d.ncol = static_cast<std::size_t>(cols);
  d.d = static_cast<std::size_t>(std::max(stride, rows));
  d.nzmax = d.d * d.ncol;
  d.x = const_cast<double*>(data);
  d.z = nullptr;
  d.xtype = CHOLMOD_REAL;
  d.dtype = CHOLMOD_DOUBLE;
  return d;
}

std::string status_text(int status) {
  switch (status) {
    case CHOLMOD_OUT_OF_MEMORY:
      return "out of memory";
    case CHOLMOD_TOO_LARGE:
      return "problem too large";
    case CHOLMOD_INVALID:
      return "invalid input";
    case CHOLMOD_NOT_POSDEF:
      return "not positive definite";
    case CHOLMOD_DSMALL:
      return "tiny pivot";
    default:
      return "status " + std::to_string(status);
  }
}

/// A read-only CHOLMOD view of G^T (n x #rows, unsymmetric) from G's CSR arrays; CHOLMOD then
/// factors G^T (G^T)^T = G^T G.
cholmod_sparse view_transpose(const RowMajorMatrix& G) {
  return view_columns(G.cols(), G.rows(), G.nonZeros(), G.outerIndexPtr(), G.innerIndexPtr(),
                      G.valuePtr(), 0);
}

/// A compressed copy if `A` is not compressed, else `A` itself (through `storage`).
template <class Matrix>
const Matrix& compressed(const Matrix& A, Matrix& storage) {
  if (A.isCompressed()) return A;
  storage = A;
  storage.makeCompressed();
  return storage;
}

}  // namespace

CholmodFactor::CholmodFactor(Method method, Ordering ordering)
    : state_(std::make_unique<State>(method, ordering)) {}
CholmodFactor::~CholmodFactor() = default;
CholmodFactor::CholmodFactor(CholmodFactor&&) noexcept = default;
CholmodFactor& CholmodFactor::operator=(CholmodFactor&&) noexcept = default;

namespace {

void analyze_view(cholmod_sparse& a, CholmodFactor::State& state) {
  state.free_factor();
  const CappedOpenMpTeams capped;
  state.factor = cholmod_l_analyze(&a, &state.common);
  if (!state.factor || state.common.status < CHOLMOD_OK)
    throw SolverError("CHOLMOD symbolic analysis of a " + std::to_string(a.nrow) + " x " +
                      std::to_string(a.nrow) +
                      " matrix failed: " + status_text(state.common.status));
}

void factorize_view(cholmod_sparse& a, CholmodFactor::State& state, const std::string& label) {
  state.factorized = false;
  const CappedOpenMpTeams capped;
  const int ok = cholmod_l_factorize(&a, state.factor, &state.common);
  const int status = state.common.status;
  if (!ok || status < CHOLMOD_OK)
    throw SolverError("CHOLMOD factorisation of " + label + " failed: " + status_text(status));
  if (status == CHOLMOD_NOT_POSDEF) {
    const auto minor = static_cast<std::int64_t>(state.factor->minor);
    const bool llt = state.method == CholmodFactor::Method::SupernodalLLT;
    throw SolverError("CHOLMOD " + std::string(llt ? "LL^T" : "LDL^T") + " of " + label +
                      (llt ? " failed: not positive definite" : " failed: zero pivot") +
                      " at column " + std::to_string(minor) + " of " +
                      std::to_string(state.factor->n));
  }
  state.factorized = true;
}

}  // namespace

void CholmodFactor::analyze(const CscMatrix& A) {
  if (A.rows() != A.cols())
    throw InvalidInput("CholmodFactor::analyze: matrix is " + std::to_string(A.rows()) + " x " +
                       std::to_string(A.cols()) + ", expected square");
  CscMatrix storage;
  cholmod_sparse a = view_upper(compressed(A, storage));
  analyze_view(a, *state_);
}

void CholmodFactor::factorize(const CscMatrix& A, const std::string& label) {
  if (!state_->factor) analyze(A);
  if (A.rows() != A.cols() || A.rows() != rows())
    throw InvalidInput("CholmodFactor::factorize: " + label + " is " + std::to_string(A.rows()) +
                       " x " + std::to_string(A.cols()) + ", the analysis " +
                       std::to_string(rows()) + " x " + std::to_string(rows()));
  CscMatrix storage;
  cholmod_sparse a = view_upper(compressed(A, storage));
  factorize_view(a, *state_, label);
}

void CholmodFactor::analyze_normal(const RowMajorMatrix& G) {
  RowMajorMatrix storage;
  cholmod_sparse a = view_transpose(compressed(G, storage));
  analyze_view(a, *state_);
}

void CholmodFactor::factorize_normal(const RowMajorMatrix& G, const std::string& label) {
  if (!state_->factor) analyze_normal(G);
  if (G.cols() != rows())
    throw InvalidInput("CholmodFactor::factorize_normal: " + label + " has " +
                       std::to_string(G.cols()) + " columns, the analysis " +
                       std::to_string(rows()));
  RowMajorMatrix storage;
  cholmod_sparse a = view_transpose(compressed(G, storage));
  factorize_view(a, *state_, label);
}

namespace {

/// X = A^-1 B through cholmod_l_solve2 with the factor's reusable workspace.
void solve_into(cholmod_factor* factor, cholmod_common& common, cholmod_dense& rhs,
                cholmod_dense** x, cholmod_dense** y, cholmod_dense** e) {
  const int ok = cholmod_l_solve2(CHOLMOD_A, factor, &rhs, nullptr, x, nullptr, y, e, &common);
  if (!ok || common.status < CHOLMOD_OK)
    throw SolverError("CHOLMOD solve failed: " + status_text(common.status));
}

}  // namespace

Eigen::MatrixXd CholmodFactor::solve_columns(const Eigen::Ref<const Eigen::MatrixXd>& b) const {
  if (!state_->factorized)
    throw SolverError("CholmodFactor::solve called without a successful factorisation");
  if (b.rows() != rows())
    throw InvalidInput("CholmodFactor::solve: right-hand side has " + std::to_string(b.rows()) +
                       " rows, the matrix " + std::to_string(rows()));
  cholmod_dense rhs = view_dense(b.data(), b.rows(), b.cols(), b.outerStride());
  solve_into(state_->factor, state_->common, rhs, &state_->x, &state_->y, &state_->e);
  const cholmod_dense* x = state_->x;
  return Eigen::Map<const Eigen::MatrixXd, 0, Eigen::OuterStride<>>(
      static_cast<const double*>(x->x), b.rows(), b.cols(),
      Eigen::OuterStride<>(static_cast<Eigen::Index>(x->d)));
}

Eigen::VectorXd CholmodFactor::solve(const Eigen::Ref<const Eigen::VectorXd>& b) const {
  const cholmod_factor* L = state_->factor;
  if (!state_->factorized || !L->is_super || !L->is_ll || L->xtype != CHOLMOD_REAL ||
      b.rows() != rows())
    return solve_columns(b);  // which also reports the errors
  if (!state_->schedule)
    state_->schedule =
        std::make_unique<detail::SupernodalSchedule>(detail::split_supernodal_tree(*L));
  const auto* perm = static_cast<const std::int64_t*>(L->Perm);
  const Eigen::Index n = b.rows();
  Eigen::VectorXd y(n);
  for (Eigen::Index k = 0; k < n; ++k) y(k) = b(perm[k]);
  // Below a few million entries a second thread costs more than it saves; same result either way.
  const bool parallel =
      L->xsize >= kParallelSolveEntries && std::thread::hardware_concurrency() > 1;
  detail::supernodal_solve(*L, *state_->schedule, y.data(), parallel);
  Eigen::VectorXd x(n);
  for (Eigen::Index k = 0; k < n; ++k) x(perm[k]) = y(k);
  return x;
}

bool CholmodFactor::factorized() const {
  return state_->factorized;
}

std::int64_t CholmodFactor::rows() const {
  return state_->factor ? static_cast<std::int64_t>(state_->factor->n) : 0;
}

std::int64_t CholmodFactor::factor_nnz() const {
  const cholmod_factor* L = state_->factor;
  if (!L || !state_->factorized) return 0;
  if (L->is_super) return static_cast<std::int64_t>(L->xsize);
  const auto* nz = static_cast<const std::int64_t*>(L->nz);
  std::int64_t total = 0;
  for (std::size_t j = 0; j < L->n; ++j) total += nz[j];
  return total;
}

double CholmodFactor::rcond() const {
  if (!state_->factorized) return 0.0;
  return cholmod_l_rcond(state_->factor, &state_->common);
}

double CholmodFactor::factor_flops() const {
  return state_->factor ? state_->common.fl : 0.0;
}

std::string CholmodFactor::ordering() const {
  if (!state_->factor) return "none";
  switch (state_->factor->ordering) {
    case CHOLMOD_NATURAL:
      return "natural";
    case CHOLMOD_GIVEN:
      return "given";
    case CHOLMOD_AMD:
      return "amd";
    case CHOLMOD_METIS:
      return "metis";
    case CHOLMOD_NESDIS:
      return "nesdis";
    case CHOLMOD_COLAMD:
      return "colamd";
    default:
      return "other";
  }
}

std::string loaded_blas_libraries() {
  std::ifstream maps("/proc/self/maps");
  std::set<std::string> libraries;
  std::string line;
  while (std::getline(maps, line)) {
    const auto slash = line.find('/');
    if (slash == std::string::npos) continue;
    const std::string path = line.substr(slash);
    const std::string base = path.substr(path.rfind('/') + 1);
    if (base.find("blas") != std::string::npos || base.find("mkl_") != std::string::npos ||
        base.find("blis") != std::string::npos || base.find("atlas") != std::string::npos)
      libraries.insert(path);
  }
  if (libraries.empty()) return "unknown";
  std::ostringstream out;
  for (const auto& lib : libraries) out << (out.tellp() > 0 ? "; " : "") << lib;
  return out.str();
}

}  // namespace specquad::qe
