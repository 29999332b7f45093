// Vibration enhancement (paper sec. 3.4, eq. 19) by damped Gauss-Newton.
//
// Energy scaling. The paper's weights omega = 0.1 and xi = 100 assume its own normalisation,
// which it does not state; the QE's amplitude depends on lambda and on the mesh (docs/DESIGN.md,
// "Energy scaling"), so the raw terms of eq. 19 have mesh-dependent sizes and fixed weights would
// act differently on every mesh (a public re-implementation found that 0.1 and 100 did nothing).
// Here every term is made dimensionless and O(1) at the start:
//   e_L = ||(L - lambda I) f||^2 / ||(L - lambda I) f0||^2        (1 at the start)
//   e_a = (1/#V) sum_i E_a,i,  E_a,i = 2 r_i^2,  r_i = (q_u - q_v) / (q_u + q_v + eps)
//                                                 (0 = isotropic vibration everywhere, <= 2)
//   e_p = (1/#B) sum_k ((B f - C)_k / s_k)^2                       (0 at the start)
//   E = e_L + omega e_a + xi e_p.
// E_a,i of eq. 18 is exactly 2 r_i^2 (q / A-bar^2 - 1 = +-r), so the amplitude term is the mean of
// eq. 18 over the vertices: independent of the vertex count, and of the amplitude of f (r is
// homogeneous of degree 0). e_L is relative to the QE's own residual, so omega = 0.1 means "trade
// 10% more Laplacian residual for a unit mean amplitude imbalance" on every mesh and every lambda.
// The penalty is the mean squared constraint violation, each row divided by the size that row's
// derivative has on the QE: s_k = 1 for d2f/dn2 rows (C = 1 fixes it) and s_k = 1/sqrt(-lambda)
// for slope rows (a wave of curvature 1 and wave number k = sqrt(-lambda) has slope ~ 1/k). So
// xi = 100 means a 10% relative violation of every constraint costs as much as the whole start
// residual: the curves stay aligned but can give way where the field needs to vibrate. The
// number of rows and the row scales of B (which grow like 1/h, 1/h^2) do not enter.
// eps = 1e-4 * mean(q_u + q_v) of f0 keeps r defined where f is locally flat.
//
// Frames. The principal frames are recomputed from every iterate (refresh_frames), so E is a
// function of f alone and the monotone-decrease test compares like with like. Within one
// Gauss-Newton step the frames are held fixed: the Hessian part of q_u - q_v is stationary in the
// angle at the principal frame (h_u'v' = 0), and the angle's derivative is singular at isotropic
// Hessians, so the fixed-frame Jacobian is the exact Jacobian of a smooth model.
//
// Steps. J = [sqrt(w_L)(L - lambda I); sqrt(omega w_a) dr/df; sqrt(xi w_p) S^-1 B] keeps its
// pattern, so G = [J; sqrt(mu) I] is analysed once (METIS) and G^T G = J^T J + mu I factorised
// numerically from G by CHOLMOD. A trial that raises E is rejected and mu grows 10x; an accepted
// one shrinks mu 3x. If no trial of an iteration decreases E, the iteration stops.
//
// Inexact steps. Between iterations only the amplitude rows and mu change, so the last factor is
// a good preconditioner for the next G^T G: the step is solved by conjugate gradients on it to a
// relative residual of step_tolerance (0.1 by default, a standard truncated Gauss-Newton forcing
// term), and the matrix is refactorised only when CG has not converged in kMaxCgIterations, or
// when the previous step's CG needed more than kStaleAfterCgIterations. One
// CG iteration costs two triangular solves (about 1/30 of a numeric factorisation here), and
// fandisk's ten iterations need one factorisation and about 40 CG iterations; the energies reached
// agree with exact steps to 4 digits (docs/DESIGN.md, "Vibration steps"). step_tolerance = 0 is
// exact Gauss-Newton: a factorisation at every trial, as the paper.

#include "specquad/vibration/enhance_vibration.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <exception>
#include <string>
#include <thread>

#include "specquad/core/errors.hpp"
#include "specquad/qe/cholmod_factor.hpp"

namespace specquad::vibration {
namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

void check_problem(const VibrationProblem& p) {
  const Eigen::Index n = p.f0.size();
  if (!(p.lambda < 0))
    throw InvalidInput("enhance-vibration needs lambda < 0, got " + std::to_string(p.lambda));
  if (p.L.rows() != n || p.L.cols() != n)
    throw InvalidInput("L is " + std::to_string(p.L.rows()) + " x " + std::to_string(p.L.cols()) +
                       ", f has " + std::to_string(n) + " entries");
  if (p.B.cols() != n || p.C.size() != p.B.rows())
    throw InvalidInput("B is " + std::to_string(p.B.rows()) + " x " + std::to_string(p.B.cols()) +
                       " and C has " + std::to_string(p.C.size()) + " entries; f has " +
                       std::to_string(n));
  if (p.constraint_scale.size() != p.B.rows())
    throw InvalidInput("constraint_scale has " + std::to_string(p.constraint_scale.size()) +
                       " entries, B " + std::to_string(p.B.rows()) + " rows");
  if (n == 0) throw InvalidInput("enhance-vibration: f is empty");
}

/// Everything fixed for one run: weights, stencils, the constant blocks.
struct Setup {
  StencilBlocks stencils;
  SparseMatrix A;      ///< L - lambda I
  SparseMatrix P;      ///< S^-1 B
  Eigen::VectorXd Pc;  ///< S^-1 C
  double w_l = 1.0, w_a = 0.0, w_p = 0.0, epsilon = 0.0;
  Eigen::Matrix2Xd frames0;
};

Setup make_setup(const VibrationProblem& p, const VibrationOptions& o) {
  Setup s;
  const Eigen::Index n = p.f0.size();
  s.stencils = merge_stencils(p.Du, p.Dv, p.Duu, p.Duv, p.Dvv);
  SparseMatrix I(n, n);
  I.setIdentity();
  s.A = p.L - p.lambda * I;
  const Eigen::VectorXd inv_scale = p.constraint_scale.cwiseInverse();
  s.P = inv_scale.asDiagonal() * p.B;
  s.Pc = inv_scale.cwiseProduct(p.C);
  const double e_l0 = (s.A * p.f0).squaredNorm();
  s.w_l = e_l0 > 0 ? 1.0 / e_l0 : 1.0;
  s.w_a = o.omega * 2.0 / static_cast<double>(n);
  s.w_p = p.B.rows() > 0 ? o.xi / static_cast<double>(p.B.rows()) : 0.0;
  const Eigen::Matrix<double, 5, Eigen::Dynamic> x = stencil_values(s.stencils, p.f0);
  s.frames0 = principal_frames(x);
  const Eigen::Matrix2Xd q = squared_amplitudes(x, s.frames0, p.lambda);
  s.epsilon = 1e-4 * q.colwise().sum().mean();
  if (!(s.epsilon > 0)) s.epsilon = 1e-300;
  return s;
}

Eigen::Matrix2Xd frames_of(const Setup& s, const VibrationOptions& o, const Eigen::VectorXd& f) {
  return o.refresh_frames ? principal_frames(stencil_values(s.stencils, f)) : s.frames0;
}

EnergyTerms energy_in_frames(const Setup& s, const VibrationProblem& p, const Eigen::VectorXd& f,
                             const Eigen::Matrix2Xd& frames) {
  EnergyTerms e;
  e.e_l = s.w_l * (s.A * f).squaredNorm();
  e.e_a = s.w_a * amplitude_residual(s.stencils, f, frames, p.lambda, s.epsilon).squaredNorm();
  e.penalty = s.w_p * (s.P * f - s.Pc).squaredNorm();
  e.total = e.e_l + e.e_a + e.penalty;
  return e;
}

/// G = [sqrt(w_L) A; sqrt(w_a) J_r; sqrt(w_p) P; sqrt(mu) I] with J_r's and mu's values left to
/// fill in; the offsets of those two blocks in G's value array.
struct NormalRows {
  Eigen::SparseMatrix<double, Eigen::RowMajor, std::int64_t> G;
  std::int64_t jacobian_offset = 0, damping_offset = 0;
};

void append_rows(NormalRows& nr, const SparseMatrix& M, double weight, std::int64_t& row) {
  for (Eigen::Index i = 0; i < M.rows(); ++i, ++row) {
    nr.G.startVec(row);
    for (SparseMatrix::InnerIterator it(M, i); it; ++it)
      nr.G.insertBack(row, it.col()) = weight * it.value();
  }
}

NormalRows make_normal_rows(const Setup& s) {
  const Eigen::Index n = s.A.rows();
  const std::int64_t n_rows = 3 * n + s.P.rows();
  NormalRows nr;
  nr.G.resize(n_rows, n);
  nr.G.reserve(s.A.nonZeros() + static_cast<Eigen::Index>(s.stencils.columns.size()) +
               s.P.nonZeros() + n);
  std::int64_t row = 0;
  append_rows(nr, s.A, std::sqrt(s.w_l), row);
  for (Eigen::Index i = 0; i < n; ++i, ++row) {
    nr.G.startVec(row);
    for (std::int64_t k = s.stencils.offsets[i]; k < s.stencils.offsets[i + 1]; ++k)
      nr.G.insertBack(row, s.stencils.columns[k]) = 0.0;
  }
  append_rows(nr, s.P, std::sqrt(s.w_p), row);
  for (Eigen::Index i = 0; i < n; ++i, ++row) {
    nr.G.startVec(row);
    nr.G.insertBack(row, i) = 0.0;
  }
  nr.G.finalize();
  // Row-major: block b's values start at the outer index of its first row.
  nr.jacobian_offset = nr.G.outerIndexPtr()[n];
  nr.damping_offset = nr.G.outerIndexPtr()[2 * n + s.P.rows()];
  return nr;
}

/// The stacked residual [sqrt(w_L) A f; sqrt(w_a) r; sqrt(w_p)(P f - Pc); 0].
Eigen::VectorXd stacked_residual(const Setup& s, const VibrationProblem& p,
                                 const Eigen::VectorXd& f, const Eigen::Matrix2Xd& frames) {
  const Eigen::Index n = f.size(), m = s.P.rows();
  Eigen::VectorXd R = Eigen::VectorXd::Zero(3 * n + m);
  R.segment(0, n) = std::sqrt(s.w_l) * (s.A * f);
  R.segment(n, n) =
      std::sqrt(s.w_a) * amplitude_residual(s.stencils, f, frames, p.lambda, s.epsilon);
  R.segment(2 * n, m) = std::sqrt(s.w_p) * (s.P * f - s.Pc);
  return R;
}

void set_damping(NormalRows& nr, Eigen::Index n, double mu) {
  double* v = nr.G.valuePtr() + nr.damping_offset;
  std::fill(v, v + n, std::sqrt(mu));
}

/// The factorisations of G^T G = J^T J + mu I. A METIS ordering gives about 20% less fill than
/// AMD (beetle: 28.3M against 35.4M entries), which every later factorisation and CG iteration
/// profits from, but its analysis costs about one and a half numeric factorisations. So the first
/// factorisation uses AMD, quick to compute, while a second thread analyses with METIS; every
/// later factorisation uses the METIS analysis (waiting for it if it is not done). Which analysis
/// factorises which step depends only on the count of factorisations, never on the threads'
/// timing: the result is the same bytes on one core or two.
class NormalFactor {
 public:
  using RowMajor = Eigen::SparseMatrix<double, Eigen::RowMajor, std::int64_t>;

  /// Starts the METIS analysis of G's pattern on a second thread and analyses it with AMD.
  explicit NormalFactor(const RowMajor& G)
      : pattern_(G),
        amd_(qe::CholmodFactor::Method::SupernodalLLT, qe::CholmodFactor::Ordering::Amd),
        metis_(qe::CholmodFactor::Method::SupernodalLLT, qe::CholmodFactor::Ordering::Metis) {
    metis_thread_ = std::jthread([this] {
      try {
        metis_.analyze_normal(pattern_);
      } catch (...) {
        metis_error_ = std::current_exception();
      }
    });
    const auto t0 = Clock::now();
    amd_.analyze_normal(G);
    analyze_seconds_ = seconds_since(t0);
  }
  NormalFactor(const NormalFactor&) = delete;
  NormalFactor& operator=(const NormalFactor&) = delete;

  /// Numeric factorisation of G^T G (G with the analysed pattern): the first with the AMD
  /// analysis, later ones with METIS's. Throws SolverError as CholmodFactor::factorize_normal.
  void factorize(const RowMajor& G, const std::string& label) {
    if (factorizations_ == 1) {
      const auto t0 = Clock::now();
      metis_thread_.join();
      analyze_seconds_ += seconds_since(t0);  // the wait, if METIS is not done yet
      if (metis_error_) std::rethrow_exception(metis_error_);
      amd_ = qe::CholmodFactor();  // frees the first factor
      pattern_ = RowMajor();
    }
    const auto t0 = Clock::now();
    (factorizations_ == 0 ? amd_ : metis_).factorize_normal(G, label);
    factor_seconds_ += seconds_since(t0);
    ++factorizations_;
  }

  /// The last factorisation.
  const qe::CholmodFactor& factor() const { return factorizations_ <= 1 ? amd_ : metis_; }
  bool factorized() const { return factorizations_ > 0 && factor().factorized(); }
  /// Time the caller spent in the AMD analysis and waiting for METIS's.
  double analyze_seconds() const { return analyze_seconds_; }
  /// Time in numeric factorisations.
  double factor_seconds() const { return factor_seconds_; }
  /// "amd" until the second factorisation, then "metis".
  std::string ordering() const { return factor().ordering(); }

 private:
  RowMajor pattern_;  // the METIS thread's copy of G (it reads only the pattern)
  qe::CholmodFactor amd_, metis_;
  std::exception_ptr metis_error_;
  int factorizations_ = 0;
  double analyze_seconds_ = 0.0, factor_seconds_ = 0.0;
  // Last, so that it is destroyed (joined) first, also when the constructor throws.
  std::jthread metis_thread_;
};

/// Conjugate-gradient iterations on the last factor before a step gives up and refactors.
constexpr int kMaxCgIterations = 20;
/// A step whose CG needed more than this many iterations marks the factor as stale: the next step
/// refactorises at once instead of spending kMaxCgIterations first (beetle: 89 -> 69 CG
/// iterations for the same two factorisations and the same result).
constexpr int kStaleAfterCgIterations = 12;

struct StaleFactorCg {
  Eigen::VectorXd x;
  int iterations = 0;
  bool converged = false;
  double relative_residual = 0.0;
};

/// Solves G^T G x = b by conjugate gradients preconditioned with `factor`, a Cholesky factor of
/// an earlier G'^T G' (same pattern, older values). Stops when ||b - G^T G x|| <= tol ||b||.
StaleFactorCg stale_factor_cg(const Eigen::SparseMatrix<double, Eigen::RowMajor, std::int64_t>& G,
                              const qe::CholmodFactor& factor, const Eigen::VectorXd& b,
                              double tolerance, int max_iterations) {
  StaleFactorCg out;
  const double b_norm = b.norm();
  out.x = factor.solve(b);
  if (b_norm == 0) {
    out.converged = true;
    return out;
  }
  Eigen::VectorXd r = b - G.transpose() * (G * out.x);
  out.relative_residual = r.norm() / b_norm;
  if (out.relative_residual <= tolerance) {
    out.converged = true;
    return out;
  }
  Eigen::VectorXd z = factor.solve(r);
  Eigen::VectorXd p = z;
  double rz = r.dot(z);
  for (int k = 0; k < max_iterations; ++k) {
    const Eigen::VectorXd Gp = G * p;
    const double pKp = Gp.squaredNorm();
    if (!(pKp > 0)) break;
    const double alpha = rz / pKp;
    out.x += alpha * p;
    r -= alpha * (G.transpose() * Gp);
    ++out.iterations;
    out.relative_residual = r.norm() / b_norm;
    if (out.relative_residual <= tolerance) {
      out.converged = true;
      return out;
    }
    z = factor.solve(r);
    const double rz_new = r.dot(z);
    p = z + (rz_new / rz) * p;
    rz = rz_new;
  }
  return out;
}

}  // namespace

RatioStats ratio_stats(const Eigen::VectorXd& ratio) {
  RatioStats r;
  if (ratio.size() == 0) return r;
  std::vector<double> sorted(ratio.data(), ratio.data() + ratio.size());
  std::sort(sorted.begin(), sorted.end());
  r.min = sorted.front();
  r.p05 = sorted[static_cast<std::size_t>(0.05 * static_cast<double>(sorted.size() - 1))];
  r.mean = ratio.mean();
  return r;
}

EnergyTerms vibration_energy(const VibrationProblem& p, const VibrationOptions& o,
                             const Eigen::VectorXd& f) {
  check_problem(p);
  const Setup s = make_setup(p, o);
  return energy_in_frames(s, p, f, frames_of(s, o, f));
}

VibrationResult enhance_vibration(const VibrationProblem& p, const VibrationOptions& o) {
  check_problem(p);
  if (o.iterations < 0)
    throw InvalidInput("--iters must be >= 0, got " + std::to_string(o.iterations));
  if (!(o.omega >= 0) || !(o.xi >= 0)) throw InvalidInput("--omega and --xi must be >= 0");
  const auto t_start = Clock::now();
  const Setup s = make_setup(p, o);
  const Eigen::Index n = p.f0.size();
  VibrationResult res;
  res.f = p.f0;
  res.ratio_before = ratio_stats(amplitude_ratio(s.stencils, p.f0, p.lambda));
  EnergyTerms current = energy_in_frames(s, p, res.f, frames_of(s, o, res.f));
  res.history.push_back(current);

  double mu_rel = 1e-4;
  if (o.iterations > 0) {
    NormalRows nr = make_normal_rows(s);
    NormalFactor chol(nr.G);
    double mu_scale = 0.0;
    int last_cg = 0;  // CG iterations of the last step solved on the factor
    for (int it = 0; it < o.iterations; ++it) {
      const Eigen::Matrix2Xd frames = frames_of(s, o, res.f);
      double* jv = nr.G.valuePtr() + nr.jacobian_offset;
      amplitude_jacobian_values(s.stencils, res.f, frames, p.lambda, s.epsilon, jv);
      const double wa = std::sqrt(s.w_a);
      for (std::size_t k = 0; k < s.stencils.columns.size(); ++k) jv[k] *= wa;
      set_damping(nr, n, 0.0);
      if (mu_scale == 0.0) mu_scale = std::max(nr.G.squaredNorm() / static_cast<double>(n), 1e-300);
      const Eigen::VectorXd gradient = nr.G.transpose() * stacked_residual(s, p, res.f, frames);
      bool accepted = false;
      for (int trial = 0; trial < 12 && !accepted; ++trial) {
        set_damping(nr, n, mu_rel * mu_scale);
        Eigen::VectorXd step;
        bool solved = false;
        if (chol.factorized() && o.step_tolerance > 0 && last_cg <= kStaleAfterCgIterations) {
          auto t0 = Clock::now();
          const StaleFactorCg cg =
              stale_factor_cg(nr.G, chol.factor(), gradient, o.step_tolerance, kMaxCgIterations);
          res.cg_seconds += seconds_since(t0);
          res.cg_iterations += cg.iterations;
          last_cg = cg.iterations;
          if (cg.converged) {
            step = cg.x;
            solved = true;
          }
        }
        if (!solved) {
          chol.factorize(nr.G, "J^T J + mu I (vibration enhancement)");
          ++res.factorizations;
          step = chol.factor().solve(gradient);
          last_cg = 0;
        }
        const Eigen::VectorXd f_try = res.f - step;
        const EnergyTerms e = energy_in_frames(s, p, f_try, frames_of(s, o, f_try));
        if (std::isfinite(e.total) && e.total <= current.total) {
          res.f = f_try;
          current = e;
          accepted = true;
          mu_rel = std::max(mu_rel / 3.0, 1e-12);
        } else {
          ++res.rejected_steps;
          mu_rel *= 10.0;
        }
      }
      if (!accepted) break;
      res.history.push_back(current);
      ++res.iterations;
      if (o.on_iteration) o.on_iteration(res.iterations, current.total);
    }
    res.factor_nnz = chol.factor().factor_nnz();
    res.factor_ordering = chol.ordering();
    res.analyze_seconds = chol.analyze_seconds();
    res.factor_seconds = chol.factor_seconds();
    res.final_damping = mu_rel;
  }
  res.ratio = amplitude_ratio(s.stencils, res.f, p.lambda);
  res.ratio_after = ratio_stats(res.ratio);
  res.constraint_residual_max = p.B.rows() > 0 ? (p.B * res.f - p.C).cwiseAbs().maxCoeff() : 0.0;
  res.solve_seconds = seconds_since(t_start);
  return res;
}

}  // namespace specquad::vibration
