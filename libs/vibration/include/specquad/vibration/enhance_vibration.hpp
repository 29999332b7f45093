#pragma once
// Vibration enhancement (paper sec. 3.4, eq. 19): starting from the QE f0, minimise
//   E(f) = e_L(f) + omega e_a(f) + xi e_p(f)
// by Levenberg-Marquardt-damped Gauss-Newton. Steps are solved on a CHOLMOD factorisation of
// J^T J + mu I, reused as a preconditioner for conjugate gradients in later iterations until it
// stops being a good one.
// The terms are normalised so that omega and xi mean the same on every mesh; see the comment at
// the top of src/enhance_vibration.cpp.

#include <functional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "specquad/vibration/amplitude.hpp"

namespace specquad::vibration {

/// The operators (from the ops state) and the start function (from the qe state).
struct VibrationProblem {
  SparseMatrix L;                      ///< L_r, #V x #V
  SparseMatrix B;                      ///< #B x #V constraint rows
  Eigen::VectorXd C;                   ///< #B
  Eigen::VectorXd constraint_scale;    ///< #B: the size row k's value has on the QE (see .cpp)
  SparseMatrix Du, Dv, Duu, Duv, Dvv;  ///< derivative stencils, #V x #V each
  double lambda = 0.0;                 ///< < 0
  Eigen::VectorXd f0;                  ///< #V start function (the QE)
};

/// Options; each is a flag and a manifest parameter.
struct VibrationOptions {
  int iterations = 10;         ///< --iters: Gauss-Newton iterations (0: f passes through)
  double omega = 0.1;          ///< --omega: weight of the amplitude term
  double xi = 100.0;           ///< --xi: weight of the constraint penalty
  bool refresh_frames = true;  ///< principal frames recomputed from every iterate
  /// --step-tolerance: a step solved by conjugate gradients on the last factorisation is accepted
  /// at this relative residual ||G^T G d - g|| / ||g||; 0 factorises at every trial (exact steps).
  double step_tolerance = 0.1;
  /// Called after each accepted iteration with its number (1-based) and the energy E (progress
  /// lines in the app); may be empty.
  std::function<void(int, double)> on_iteration;
};

/// The normalised energy and its terms (already weighted: total = e_l + e_a + penalty).
struct EnergyTerms {
  double e_l = 0.0;      ///< ||(L - lambda I) f||^2 / ||(L - lambda I) f0||^2
  double e_a = 0.0;      ///< omega * (1/#V) sum_i E_a,i
  double penalty = 0.0;  ///< xi * (1/#B) sum_k ((B f - C)_k / scale_k)^2
  double total = 0.0;
};

/// Summary statistics of the per-vertex amplitude ratio min(A_u,A_v)/max(A_u,A_v).
struct RatioStats {
  double min = 0.0, p05 = 0.0, mean = 0.0;
};

struct VibrationResult {
  Eigen::VectorXd f;                 ///< #V enhanced function
  std::vector<EnergyTerms> history;  ///< energy at iteration 0 (start) .. last accepted
  int iterations = 0;                ///< Gauss-Newton iterations performed
  int rejected_steps = 0;            ///< trial steps that raised E (damping increased)
  RatioStats ratio_before, ratio_after;
  Eigen::VectorXd ratio;                 ///< #V amplitude ratio of the result
  double constraint_residual_max = 0.0;  ///< max |B f - C| of the result
  double factor_seconds = 0.0;           ///< CHOLMOD numeric factorisations, summed
  double analyze_seconds = 0.0;  ///< the AMD analysis, and any wait for the METIS one (which
                                 ///< runs on a second thread during the first factorisation)
  int factorizations = 0;        ///< numeric CHOLMOD factorisations
  int cg_iterations = 0;         ///< conjugate-gradient iterations on a stale factor
  double cg_seconds = 0.0;       ///< time in those iterations
  double solve_seconds = 0.0;    ///< whole optimisation
  std::int64_t factor_nnz = 0;
  std::string factor_ordering;  ///< of the last factorisation: "amd" (the first) or "metis"
  double final_damping = 0.0;   ///< mu at the end, relative to the mean diagonal of J^T J
};

/// Runs the optimisation. Throws InvalidInput on inconsistent sizes or lambda >= 0, SolverError if
/// CHOLMOD fails.
VibrationResult enhance_vibration(const VibrationProblem& p, const VibrationOptions& o);

/// The normalised energy of f (frames from f itself when refresh_frames, else from p.f0).
EnergyTerms vibration_energy(const VibrationProblem& p, const VibrationOptions& o,
                             const Eigen::VectorXd& f);

/// Ratio statistics (min, 5th percentile, mean) of a #V vector of ratios.
RatioStats ratio_stats(const Eigen::VectorXd& ratio);

}  // namespace specquad::vibration
