// solve_quasi_eigenfunction: validation, mode choice, and the quantities every solver reports.

#include "specquad/qe/quasi_eigenfunction.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <vector>

#include "qe_detail.hpp"
#include "specquad/core/errors.hpp"

namespace specquad::qe {
namespace {

/// Rates of the numeric factorisations (FactorisationPlan::estimated_seconds): flops from the
/// symbolic analysis over seconds of the numeric factorisation alone, measured with OpenBLAS
/// 0.3.21 on one thread (the stages' default) on a 2-core Xeon VM, the examples' ops states
/// (prep-features with each model.mk's parameters):
///   CHOLMOD supernodal, al-cholmod's K:  square 16k vertices 0.71 GFlop in 0.11 s (6.6 GFlop/s),
///     fandisk 49k 8.6 GFlop in 0.53-0.55 s (16), block 63k 14.7 GFlop 0.78 s (19), bunny 82k
///     9.9 GFlop 0.67 s (15), beetle 139k 16.8 GFlop 1.21-1.33 s (13-14): 14 GFlop/s taken,
///     the large meshes' lower end (small supernodes on small meshes run slower but take < 0.2 s).
///   CHOLMOD simplicial LDL^T, the eigen mode (icospheres 41k and 164k vertices): 0.63 GFlop in
///     0.37 s and 5.8 GFlop in 3.4 s, 1.7 GFlop/s both.
///   UMFPACK LU of the KKT matrix: its symbolic flop count is an upper bound, 34x (square) to 84x
///     (beetle) the flops the numeric factorisation does (which runs at 7-17 GFlop/s), so the
///     rate is per estimated flop: 0.24e12 (square, 0.16 s), 0.76e12 (fandisk, 0.97 s), 1.0-1.2e12
///     (block 1.48 s, bunny 1.27 s, beetle 1.93 s): 1e12 taken.
constexpr double kSupernodalFlopsPerSecond = 14e9;
constexpr double kSimplicialFlopsPerSecond = 1.7e9;
constexpr double kUmfpackFlopsPerSecond = 1e12;

std::string shape(const SparseMatrix& m) {
  return std::to_string(m.rows()) + " x " + std::to_string(m.cols());
}

/// Throws InvalidInput naming `what` and the first non-finite entry.
void check_finite(const SparseMatrix& m, const std::string& what) {
  for (Eigen::Index r = 0; r < m.outerSize(); ++r)
    for (SparseMatrix::InnerIterator it(m, r); it; ++it)
      if (!std::isfinite(it.value()))
        throw InvalidInput("solve-qe: " + what + "(" + std::to_string(it.row()) + ", " +
                           std::to_string(it.col()) + ") is " + std::to_string(it.value()));
}

void check_finite(const Eigen::VectorXd& v, const std::string& what) {
  for (Eigen::Index i = 0; i < v.size(); ++i)
    if (!std::isfinite(v[i]))
      throw InvalidInput("solve-qe: " + what + "[" + std::to_string(i) + "] is " +
                         std::to_string(v[i]));
}

void validate_options(const QeOptions& o) {
  if (!(o.tolerance > 0.0) || !std::isfinite(o.tolerance))
    throw InvalidInput("solve-qe: --tolerance must be a positive number, got " +
                       std::to_string(o.tolerance));
  if (o.max_iterations < 1)
    throw InvalidInput("solve-qe: --max-iterations must be at least 1, got " +
                       std::to_string(o.max_iterations));
}

void validate_common(const QeProblem& p) {
  if (!std::isfinite(p.lambda) || !(p.lambda < 0.0))
    throw InvalidInput("solve-qe: lambda must be negative and finite, got " +
                       std::to_string(p.lambda));
  if (p.L.rows() != p.L.cols() || p.L.rows() < 1)
    throw InvalidInput("solve-qe: L is " + shape(p.L) + ", expected #V x #V with #V >= 1");
  check_finite(p.L, "L");
}

void validate_constrained(const QeProblem& p) {
  const Eigen::Index n = p.L.rows();
  if (p.B.cols() != n)
    throw InvalidInput("solve-qe: B is " + shape(p.B) + ", expected #B x " + std::to_string(n) +
                       " (#V columns, as L)");
  if (p.C.size() != p.B.rows())
    throw InvalidInput("solve-qe: C has " + std::to_string(p.C.size()) + " entries, B has " +
                       std::to_string(p.B.rows()) + " rows");
  if (p.B.rows() == 0)
    throw InvalidInput(
        "solve-qe: mode constrained needs constraints but B has 0 rows; "
        "use --mode eigen (or auto) for a surface without boundary or features");
  check_finite(p.B, "B");
  check_finite(p.C, "C");
}

void validate_eigen(const QeProblem& p) {
  const Eigen::Index n = p.L.rows();
  if (p.W.rows() != n || p.W.cols() != n)
    throw InvalidInput("solve-qe: W is " + shape(p.W) + ", expected " + std::to_string(n) + " x " +
                       std::to_string(n) + " (as L)");
  if (p.mass.size() != n)
    throw InvalidInput("solve-qe: mass has " + std::to_string(p.mass.size()) +
                       " entries, expected " + std::to_string(n) + " (#V)");
  if (n < 3)
    throw InvalidInput("solve-qe: the eigen mode needs at least 3 vertices, got " +
                       std::to_string(n));
  check_finite(p.W, "W");
  check_finite(p.mass, "mass");
  for (Eigen::Index i = 0; i < n; ++i)
    if (!(p.mass[i] > 0.0))
      throw InvalidInput("solve-qe: mass[" + std::to_string(i) + "] = " +
                         std::to_string(p.mass[i]) + " is not positive (vertex in no face?)");
}

Mode resolve_mode(const QeProblem& p, Mode requested) {
  if (requested != Mode::Auto) return requested;
  return p.B.rows() == 0 ? Mode::Eigen : Mode::Constrained;
}

}  // namespace

std::string solver_name(Solver s) {
  return s == Solver::KktUmfpack ? "kkt-umfpack" : "al-cholmod";
}

Solver parse_solver(const std::string& name) {
  if (name == "kkt-umfpack") return Solver::KktUmfpack;
  if (name == "al-cholmod") return Solver::AugmentedCholmod;
  throw InvalidInput("unknown solver '" + name + "': expected al-cholmod or kkt-umfpack");
}

std::string mode_name(Mode m) {
  switch (m) {
    case Mode::Auto:
      return "auto";
    case Mode::Constrained:
      return "constrained";
    case Mode::Eigen:
      return "eigen";
  }
  return "auto";
}

Mode parse_mode(const std::string& name) {
  if (name == "auto") return Mode::Auto;
  if (name == "constrained") return Mode::Constrained;
  if (name == "eigen") return Mode::Eigen;
  throw InvalidInput("unknown mode '" + name + "': expected auto, constrained or eigen");
}

SparseMatrix qe_hessian(const SparseMatrix& L, double lambda) {
  SparseMatrix identity(L.rows(), L.cols());
  identity.setIdentity();
  const SparseMatrix A = L - lambda * identity;
  SparseMatrix H = SparseMatrix(A.transpose()) * A;
  H.makeCompressed();
  return H;
}

namespace {

/// A connected surface (or one connected piece): the eigen mode or the constrained solve.
QeResult solve_connected(const QeProblem& problem, const QeOptions& options, Mode mode) {
  QeResult result;
  if (mode == Mode::Eigen) {
    validate_eigen(problem);
    result =
        detail::solve_eigen_mode(problem, options.before_factorisation, options.on_eigen_progress);
  } else {
    validate_constrained(problem);
    const auto start = std::chrono::steady_clock::now();
    const detail::ScaledProblem sp =
        detail::equilibrate(problem.L, problem.lambda, problem.B, problem.C);
    const double prepare_seconds = detail::seconds_since(start);
    const double target = options.tolerance * problem.C.cwiseAbs().maxCoeff();
    result = options.solver == Solver::KktUmfpack
                 ? detail::solve_kkt_umfpack(sp, target, options.before_factorisation)
                 : detail::solve_augmented_cholmod(sp, target, options.max_iterations,
                                                   options.before_factorisation);
    result.f = sp.column_scale.cwiseProduct(result.f);
    result.assemble_seconds += prepare_seconds;
    result.constraint_residual_max =
        detail::constraint_residual_max(problem.B, problem.C, result.f);
  }
  result.mode = mode;
  return result;
}

/// The mode of one piece: eigen if asked for, or (auto) if the piece has no constraint row;
/// `index` is 0-based, `n_pieces` the count (messages number pieces from 1, as prep-features).
Mode piece_mode(const detail::PieceProblem& piece, Mode requested, std::size_t index,
                std::size_t n_pieces) {
  if (requested == Mode::Eigen) return Mode::Eigen;
  if (piece.problem.B.rows() > 0) return Mode::Constrained;
  if (requested == Mode::Constrained)
    throw InvalidInput(
        "solve-qe: mode constrained needs constraints on every connected piece, "
        "but piece " +
        std::to_string(index + 1) + " of " + std::to_string(n_pieces) + " (" +
        std::to_string(piece.vertices.size()) + " vertices, from vertex " +
        std::to_string(piece.vertices.front()) +
        ") has none; use --mode auto, which gives it its Laplace eigenfunction");
  return Mode::Eigen;
}

/// Adds piece result `r` (on `vertices`) into `total`: f scattered, timings, sizes and
/// iterations summed, the first piece's ordering, the first eigen piece's eigenvalue and the
/// first constrained piece's penalty, the smallest rcond.
void add_piece(const QeResult& r, const std::vector<int>& vertices, bool first, QeResult& total) {
  for (std::size_t i = 0; i < vertices.size(); ++i)
    total.f[vertices[i]] = r.f[static_cast<Eigen::Index>(i)];
  total.factor_seconds += r.factor_seconds;
  total.solve_seconds += r.solve_seconds;
  total.assemble_seconds += r.assemble_seconds;
  total.factor_nnz += r.factor_nnz;
  total.iterations += r.iterations;
  total.n_deflated += r.n_deflated;
  total.constraint_residual_max =
      std::max(total.constraint_residual_max, r.constraint_residual_max);
  total.rcond = first ? r.rcond : std::min(total.rcond, r.rcond);
  if (first) total.ordering = r.ordering;
  if (r.mode == Mode::Eigen && total.n_eigen_components++ == 0) {
    total.eigenvalue = r.eigenvalue;
    total.n_cluster = r.n_cluster;
  }
  if (r.mode == Mode::Constrained && total.mode != Mode::Constrained) {
    total.mode = Mode::Constrained;
    total.penalty = r.penalty;
  }
}

/// A surface of several connected pieces. Their problems do not couple (L, W and every
/// constraint row stay within a piece), so each is solved alone, in its own mode: a piece
/// without constraints would otherwise get f = 0 from the constrained solve, and the eigen mode
/// on the whole surface would give an eigenfunction living on one piece (a repeated eigenvalue).
/// An eigen piece's f (unit M-norm) is then scaled to the largest |f| of the constrained pieces,
/// or of the first piece if none is constrained, so that every piece vibrates alike.
QeResult solve_pieces(const QeProblem& problem, const QeOptions& options,
                      const std::vector<std::vector<int>>& pieces) {
  QeResult total;
  total.f = Eigen::VectorXd::Zero(problem.L.rows());
  total.mode = Mode::Eigen;
  total.n_components = static_cast<int>(pieces.size());
  std::vector<Mode> modes;
  for (std::size_t k = 0; k < pieces.size(); ++k) {
    const detail::PieceProblem piece = detail::restrict_to_piece(problem, pieces[k]);
    modes.push_back(piece_mode(piece, options.mode, k, pieces.size()));
    add_piece(solve_connected(piece.problem, options, modes.back()), pieces[k], k == 0, total);
  }
  const auto largest = [&](const std::vector<int>& vertices) {
    double m = 0.0;
    for (int v : vertices) m = std::max(m, std::abs(total.f[v]));
    return m;
  };
  double reference = 0.0;
  for (std::size_t k = 0; k < pieces.size(); ++k)
    if (modes[k] == Mode::Constrained) reference = std::max(reference, largest(pieces[k]));
  if (reference == 0.0) reference = largest(pieces.front());
  for (std::size_t k = 0; k < pieces.size(); ++k) {
    const double m = largest(pieces[k]);
    if (modes[k] == Mode::Eigen && m > 0.0)
      for (int v : pieces[k]) total.f[v] *= reference / m;
  }
  return total;
}

}  // namespace

QeResult solve_quasi_eigenfunction(const QeProblem& problem, const QeOptions& options) {
  validate_options(options);
  validate_common(problem);
  if (problem.B.rows() > 0 &&
      (problem.B.cols() != problem.L.rows() || problem.C.size() != problem.B.rows()))
    validate_constrained(problem);  // names the size that is wrong
  // Without W no piece could take the eigen mode, so there is nothing to solve apart.
  const std::vector<std::vector<int>> pieces = problem.W.rows() == problem.L.rows()
                                                   ? detail::connected_pieces(problem.L)
                                                   : std::vector<std::vector<int>>(1);
  QeResult result;
  if (pieces.size() == 1) {
    result = solve_connected(problem, options, resolve_mode(problem, options.mode));
    result.n_eigen_components = result.mode == Mode::Eigen ? 1 : 0;
  } else {
    result = solve_pieces(problem, options, pieces);
  }
  result.solver = options.solver;
  result.energy = detail::qe_energy(problem.L, problem.lambda, result.f);
  result.blas = loaded_blas_libraries();
  return result;
}

std::string FactorisationPlan::kernel_name() const {
  switch (kernel) {
    case Kernel::CholmodSupernodal:
      return "CHOLMOD supernodal Cholesky";
    case Kernel::CholmodSimplicial:
      return "CHOLMOD simplicial LDL^T";
    case Kernel::UmfpackLu:
      return "UMFPACK LU";
  }
  return "?";
}

double FactorisationPlan::estimated_seconds() const {
  double rate = kSupernodalFlopsPerSecond;
  if (kernel == Kernel::CholmodSimplicial) rate = kSimplicialFlopsPerSecond;
  if (kernel == Kernel::UmfpackLu) rate = kUmfpackFlopsPerSecond;
  return flops / rate;
}

std::string FactorisationPlan::summary() const {
  const auto rounded = [](double x) {  // "1.2", "17", "1977"
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, x < 10 ? "%.2g" : "%.0f", x);
    return std::string(buffer);
  };
  const std::string n = std::to_string(rows);
  return matrix + ", " + n + " x " + n + ", by " + kernel_name() + ": " +
         (kernel == Kernel::UmfpackLu ? "at most " : "") + rounded(flops / 1e9) + " GFlop, about " +
         rounded(estimated_seconds()) + " s";
}

namespace detail {

void announce(const FactorisationHook& hook, const CholmodFactor& chol, const std::string& matrix,
              FactorisationPlan::Kernel kernel) {
  if (hook) hook(FactorisationPlan{matrix, kernel, chol.rows(), chol.factor_flops()});
}

ScaledProblem equilibrate(const SparseMatrix& L, double lambda, const SparseMatrix& B,
                          const Eigen::VectorXd& C) {
  ScaledProblem sp;
  SparseMatrix identity(L.rows(), L.cols());
  identity.setIdentity();
  const SparseMatrix A = L - lambda * identity;
  // diag(H)_j = |column j of A|^2.
  Eigen::VectorXd column_norm2 = Eigen::VectorXd::Zero(L.cols());
  for (Eigen::Index r = 0; r < A.outerSize(); ++r)
    for (SparseMatrix::InnerIterator it(A, r); it; ++it)
      column_norm2[it.col()] += it.value() * it.value();
  sp.column_scale =
      column_norm2.unaryExpr([](double d) { return d > 0.0 ? 1.0 / std::sqrt(d) : 1.0; });
  sp.A = A * sp.column_scale.asDiagonal();
  sp.A.makeCompressed();
  sp.B = B * sp.column_scale.asDiagonal();
  sp.B.makeCompressed();
  sp.C = C;
  sp.row_norm.resize(B.rows());
  for (Eigen::Index r = 0; r < sp.B.outerSize(); ++r) {
    double sum = 0.0;
    for (SparseMatrix::InnerIterator it(sp.B, r); it; ++it) sum += it.value() * it.value();
    const double norm = std::sqrt(sum);
    if (!(norm > 0.0))
      throw InvalidInput("solve-qe: constraint row " + std::to_string(r) +
                         " of B is empty (all zeros); C[" + std::to_string(r) +
                         "] = " + std::to_string(C[r]) + " can never be met or is redundant");
    sp.row_norm[r] = norm;
    for (SparseMatrix::InnerIterator it(sp.B, r); it; ++it) it.valueRef() /= norm;
    sp.C[r] /= norm;
  }
  return sp;
}

double constraint_residual_max(const SparseMatrix& B, const Eigen::VectorXd& C,
                               const Eigen::VectorXd& f) {
  if (B.rows() == 0) return 0.0;
  return (B * f - C).cwiseAbs().maxCoeff();
}

double qe_energy(const SparseMatrix& L, double lambda, const Eigen::VectorXd& f) {
  return (L * f - lambda * f).squaredNorm();
}

CscMatrix to_csc(const SparseMatrix& symmetric) {
  // The CSR arrays of a symmetric matrix are the CSC arrays of its transpose, i.e. of itself.
  CscMatrix csc = symmetric.transpose();
  csc.makeCompressed();
  return csc;
}

std::string short_number(double x) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.3g", x);
  return buffer;
}

}  // namespace detail
}  // namespace specquad::qe
