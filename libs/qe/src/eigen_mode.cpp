// The eigen mode: on a surface with neither boundary nor feature curves there is nothing to
// align to, and the QE is the Laplace eigenfunction (Dong et al. 2006) of
//   W f = mu M f,   W the cot stiffness (negative semi-definite), M = diag(mass),
// whose eigenvalue mu is nearest lambda. With A = -W and B = M (positive semi-definite and
// positive definite), Spectra's shift-invert mode with sigma = -lambda finds the eigenvalues
// -mu of A x = -mu B x nearest sigma from a CHOLMOD LDL^T of A - sigma B (indefinite, so
// simplicial and unpivoted; a zero pivot is retried with a slightly moved shift).

#include <Spectra/SymGEigsShiftSolver.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <vector>

#include "qe_detail.hpp"
#include "specquad/core/errors.hpp"

namespace specquad::qe::detail {
namespace {

/// Eigenpairs computed around sigma; the one nearest is used.
constexpr Eigen::Index kWantedEigenpairs = 4;
constexpr Eigen::Index kLanczosVectors = 24;
constexpr double kEigenTolerance = 1e-12;
constexpr int kMaxRestarts = 1000;
/// Eigenvalues within this fraction of the nearest one form its cluster: a repeated eigenvalue
/// split by the mesh (a sphere's 2l + 1, a surface of revolution's cos/sin pairs).
constexpr double kClusterTolerance = 0.005;
/// Relative move of the shift after a zero pivot.
constexpr double kShiftNudge = 1e-7;

/// Seconds between two progress lines of a long eigen search.
constexpr double kEigenProgressSeconds = 10.0;

/// y = (A - sigma B)^-1 x, A = -W, B = diag(mass): Spectra's OpType for shift-invert.
class ShiftInvertOp {
 public:
  using Scalar = double;

  ShiftInvertOp(const SparseMatrix& W, const Eigen::VectorXd& mass, const FactorisationHook& hook)
      : minus_w_(to_csc(-W)),
        mass_(mass),
        factor_(CholmodFactor::Method::SimplicialLDLT),
        hook_(hook) {}

  Eigen::Index rows() const { return minus_w_.rows(); }
  Eigen::Index cols() const { return minus_w_.rows(); }

  /// Factorises A - sigma B, or A - sigma' B with sigma' = sigma moved by kShiftNudge if that
  /// has a zero pivot; returns the shift factorised (Spectra must be given exactly that one).
  double prepare(double sigma) {
    const auto start = std::chrono::steady_clock::now();
    try {
      factorize(sigma);
    } catch (const SolverError&) {
      factorize(sigma * (1.0 + kShiftNudge) + kShiftNudge);
    }
    factor_seconds_ += seconds_since(start);
    return factorised_shift_;
  }

  /// Spectra's hook: refactorises only if `sigma` is not the shift already factorised.
  void set_shift(double sigma) {
    if (sigma != factorised_shift_) prepare(sigma);
  }

  void perform_op(const double* x_in, double* y_out) const {
    const Eigen::Map<const Eigen::VectorXd> x(x_in, rows());
    Eigen::Map<Eigen::VectorXd>(y_out, rows()) = factor_.solve(x);
    ++n_solves_;
    if (!progress_) return;
    const double elapsed = seconds_since(progress_start_);
    if (elapsed > 2.0 && elapsed - last_report_ >= kEigenProgressSeconds) {
      last_report_ = elapsed;
      progress_(n_solves_, elapsed);
    }
  }

  /// From now on, perform_op reports (solves so far, seconds since `start`) every
  /// kEigenProgressSeconds once 2 s have passed; an empty `progress` stops it. Reporting reads the
  /// clock only: the arithmetic, and so the result, do not depend on it.
  void report_progress(const EigenProgress& progress, std::chrono::steady_clock::time_point start) {
    progress_ = progress;
    progress_start_ = start;
    last_report_ = 0.0;
  }

  double factor_seconds() const { return factor_seconds_; }
  const CholmodFactor& factor() const { return factor_; }

 private:
  void factorize(double sigma) {
    CscMatrix shifted = minus_w_;
    for (Eigen::Index j = 0; j < shifted.cols(); ++j) shifted.coeffRef(j, j) -= sigma * mass_[j];
    shifted.makeCompressed();
    const std::string label = "A - sigma M = -W + lambda M";
    if (!analysed_) {  // what factorize would do first
      factor_.analyze(shifted);
      analysed_ = true;
    }
    announce(hook_, factor_, label, FactorisationPlan::Kernel::CholmodSimplicial);
    factor_.factorize(shifted, label);
    factorised_shift_ = sigma;
  }

  CscMatrix minus_w_;
  Eigen::VectorXd mass_;
  CholmodFactor factor_;
  const FactorisationHook& hook_;
  bool analysed_ = false;
  double factor_seconds_ = 0.0;
  EigenProgress progress_;
  std::chrono::steady_clock::time_point progress_start_;
  mutable double last_report_ = 0.0;
  mutable int n_solves_ = 0;
  double factorised_shift_ = std::numeric_limits<double>::quiet_NaN();
};

/// y = diag(mass) x: Spectra's BOpType.
class MassOp {
 public:
  using Scalar = double;
  explicit MassOp(const Eigen::VectorXd& mass) : mass_(mass) {}
  Eigen::Index rows() const { return mass_.size(); }
  Eigen::Index cols() const { return mass_.size(); }
  void perform_op(const double* x_in, double* y_out) const {
    const Eigen::Map<const Eigen::VectorXd> x(x_in, rows());
    Eigen::Map<Eigen::VectorXd>(y_out, rows()) = mass_.cwiseProduct(x);
  }

 private:
  Eigen::VectorXd mass_;
};

/// Unit M-norm; the entry of largest magnitude (the first, on ties) positive.
Eigen::VectorXd normalised(Eigen::VectorXd f, const Eigen::VectorXd& mass) {
  f /= std::sqrt(f.dot(mass.cwiseProduct(f)));
  Eigen::Index largest = 0;
  for (Eigen::Index i = 1; i < f.size(); ++i)
    if (std::abs(f[i]) > std::abs(f[largest])) largest = i;
  if (f[largest] < 0.0) f = -f;
  return f;
}

/// The eigenvector `nearest` or, if other computed eigenvalues lie within kClusterTolerance of
/// its own, a fixed combination of the cluster's eigenvectors (each normalised first, weights
/// 1, 1/2, 1/3, ... by distance from the nearest, then normalised). Within a repeated
/// eigenvalue the one vector Lanczos returns is the mesh's choice, often the most symmetric
/// (on a UV sphere the zonal harmonic, whose crests are rings: a layout of one cell); a
/// combination has isolated critical points. `n_cluster` gets the cluster's size.
Eigen::VectorXd cluster_combination(const Eigen::VectorXd& values, const Eigen::MatrixXd& vectors,
                                    Eigen::Index nearest, const Eigen::VectorXd& mass,
                                    int* n_cluster) {
  std::vector<Eigen::Index> cluster;
  for (Eigen::Index k = 0; k < values.size(); ++k)
    if (std::abs(values[k] - values[nearest]) <= kClusterTolerance * std::abs(values[nearest]))
      cluster.push_back(k);
  std::stable_sort(cluster.begin(), cluster.end(), [&](Eigen::Index a, Eigen::Index b) {
    return std::abs(values[a] - values[nearest]) < std::abs(values[b] - values[nearest]);
  });
  *n_cluster = static_cast<int>(cluster.size());
  if (cluster.size() == 1) return normalised(vectors.col(nearest), mass);
  Eigen::VectorXd f = Eigen::VectorXd::Zero(vectors.rows());
  for (std::size_t i = 0; i < cluster.size(); ++i)
    f += normalised(vectors.col(cluster[i]), mass) / static_cast<double>(i + 1);
  return normalised(f, mass);
}

}  // namespace

QeResult solve_eigen_mode(const QeProblem& problem, const FactorisationHook& hook,
                          const EigenProgress& progress) {
  QeResult result;
  const Eigen::Index n = problem.W.rows();
  ShiftInvertOp op(problem.W, problem.mass, hook);
  const auto start = std::chrono::steady_clock::now();
  const double sigma = op.prepare(-problem.lambda);
  MassOp mass_op(problem.mass);
  const Eigen::Index nev = std::min<Eigen::Index>(kWantedEigenpairs, n - 2);
  const Eigen::Index ncv = std::min<Eigen::Index>(n, std::max(kLanczosVectors, 2 * nev + 1));

  Spectra::SymGEigsShiftSolver<ShiftInvertOp, MassOp, Spectra::GEigsMode::ShiftInvert> eigs(
      op, mass_op, nev, ncv, sigma);  // A - sigma B is factorised already
  eigs.init();
  op.report_progress(progress, start);
  const Eigen::Index n_converged =
      eigs.compute(Spectra::SortRule::LargestMagn, kMaxRestarts, kEigenTolerance);
  op.report_progress({}, start);
  if (n_converged < 1)
    throw SolverError("eigen mode: Spectra's shift-invert Lanczos found no eigenpair near mu = " +
                      short_number(problem.lambda) + " after " +
                      std::to_string(eigs.num_iterations()) +
                      " restarts; change --lambda slightly or check W and mass");
  const Eigen::VectorXd values = eigs.eigenvalues();  // of A = -W: -mu
  const Eigen::MatrixXd vectors = eigs.eigenvectors();
  Eigen::Index nearest = 0;
  for (Eigen::Index k = 1; k < values.size(); ++k)
    if (std::abs(values[k] + problem.lambda) < std::abs(values[nearest] + problem.lambda))
      nearest = k;

  result.eigenvalue = -values[nearest];
  result.f = cluster_combination(values, vectors, nearest, problem.mass, &result.n_cluster);
  result.factor_seconds = op.factor_seconds();
  result.solve_seconds = seconds_since(start) - op.factor_seconds();
  result.factor_nnz = op.factor().factor_nnz();
  result.rcond = op.factor().rcond();
  result.ordering = op.factor().ordering();
  result.iterations = static_cast<int>(eigs.num_iterations());
  return result;
}

}  // namespace specquad::qe::detail
