#include "specquad/vibration/amplitude.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <string>

#include "specquad/core/errors.hpp"

namespace specquad::vibration {
namespace {

using Values5 = Eigen::Matrix<double, 5, 1>;

/// Coefficients, on the chart values (g_u, g_v, h_uu, h_uv, h_vv), of the rotated derivatives
/// u', v', u'u', v'v', u'v' for the frame (c, s) = (cos theta, sin theta).
struct RotatedRows {
  Values5 u, v, uu, vv, uv;
};

RotatedRows rotated_rows(double c, double s) {
  RotatedRows r;
  r.u << c, s, 0, 0, 0;
  r.v << -s, c, 0, 0, 0;
  r.uu << 0, 0, c * c, 2 * c * s, s * s;
  r.vv << 0, 0, s * s, -2 * c * s, c * c;
  r.uv << 0, 0, -c * s, c * c - s * s, c * s;
  return r;
}

/// q_u, q_v at one vertex and (optionally) their gradients with respect to the five values.
struct LocalAmplitude {
  double qu = 0.0, qv = 0.0;
  Values5 dqu, dqv;
};

LocalAmplitude local_amplitude(const Values5& x, double c, double s, double lambda) {
  const RotatedRows r = rotated_rows(c, s);
  const double gu = r.u.dot(x), gv = r.v.dot(x), huu = r.uu.dot(x), hvv = r.vv.dot(x),
               huv = r.uv.dot(x);
  const double a = 1.0 / -lambda, b = 1.0 / (lambda * lambda);
  LocalAmplitude q;
  q.qu = a * gu * gu + b * (huu * huu + huv * huv);
  q.qv = a * gv * gv + b * (hvv * hvv + huv * huv);
  q.dqu = 2 * a * gu * r.u + 2 * b * (huu * r.uu + huv * r.uv);
  q.dqv = 2 * a * gv * r.v + 2 * b * (hvv * r.vv + huv * r.uv);
  return q;
}

void check_lambda(double lambda) {
  if (!(lambda < 0))
    throw InvalidInput("vibration amplitudes need lambda < 0, got " + std::to_string(lambda));
}

}  // namespace

StencilBlocks merge_stencils(const SparseMatrix& Du, const SparseMatrix& Dv,
                             const SparseMatrix& Duu, const SparseMatrix& Duv,
                             const SparseMatrix& Dvv) {
  const std::array<const SparseMatrix*, 5> D = {&Du, &Dv, &Duu, &Duv, &Dvv};
  const Eigen::Index n = Du.rows();
  const char* names[5] = {"Du", "Dv", "Duu", "Duv", "Dvv"};
  for (int k = 0; k < 5; ++k)
    if (D[k]->rows() != n || D[k]->cols() != n)
      throw InvalidInput(std::string("stencil ") + names[k] + " is " +
                         std::to_string(D[k]->rows()) + " x " + std::to_string(D[k]->cols()) +
                         ", expected " + std::to_string(n) + " x " + std::to_string(n));
  StencilBlocks s;
  s.offsets.assign(n + 1, 0);
  std::vector<std::int32_t> row;
  for (Eigen::Index i = 0; i < n; ++i) {
    row.clear();
    for (const SparseMatrix* m : D)
      for (SparseMatrix::InnerIterator it(*m, i); it; ++it)
        row.push_back(static_cast<std::int32_t>(it.col()));
    std::sort(row.begin(), row.end());
    row.erase(std::unique(row.begin(), row.end()), row.end());
    s.columns.insert(s.columns.end(), row.begin(), row.end());
    s.offsets[i + 1] = static_cast<std::int64_t>(s.columns.size());
  }
  s.coefficients.setZero(5, static_cast<Eigen::Index>(s.columns.size()));
  for (Eigen::Index i = 0; i < n; ++i) {
    const auto begin = s.columns.begin() + s.offsets[i], end = s.columns.begin() + s.offsets[i + 1];
    for (int k = 0; k < 5; ++k)
      for (SparseMatrix::InnerIterator it(*D[k], i); it; ++it) {
        const auto pos = std::lower_bound(begin, end, static_cast<std::int32_t>(it.col()));
        s.coefficients(k, pos - s.columns.begin()) += it.value();
      }
  }
  return s;
}

Eigen::Matrix<double, 5, Eigen::Dynamic> stencil_values(const StencilBlocks& s,
                                                        const Eigen::VectorXd& f) {
  const int n = s.n_vertices();
  if (f.size() != n)
    throw InvalidInput("f has " + std::to_string(f.size()) + " entries, the stencils " +
                       std::to_string(n) + " rows");
  Eigen::Matrix<double, 5, Eigen::Dynamic> x(5, n);
  for (int i = 0; i < n; ++i) {
    Values5 acc = Values5::Zero();
    for (std::int64_t k = s.offsets[i]; k < s.offsets[i + 1]; ++k)
      acc += s.coefficients.col(k) * f(s.columns[k]);
    x.col(i) = acc;
  }
  return x;
}

Eigen::Matrix2Xd principal_frames(const Eigen::Matrix<double, 5, Eigen::Dynamic>& values) {
  Eigen::Matrix2Xd frames(2, values.cols());
  for (Eigen::Index i = 0; i < values.cols(); ++i) {
    // The eigenvector of the larger eigenvalue of [[h_uu, h_uv], [h_uv, h_vv]] is at
    // theta = atan2(2 h_uv, h_uu - h_vv) / 2.
    const double theta = 0.5 * std::atan2(2 * values(3, i), values(2, i) - values(4, i));
    frames(0, i) = std::cos(theta);
    frames(1, i) = std::sin(theta);
  }
  return frames;
}

Eigen::Matrix2Xd squared_amplitudes(const Eigen::Matrix<double, 5, Eigen::Dynamic>& values,
                                    const Eigen::Matrix2Xd& frames, double lambda) {
  check_lambda(lambda);
  Eigen::Matrix2Xd q(2, values.cols());
  for (Eigen::Index i = 0; i < values.cols(); ++i) {
    const LocalAmplitude a = local_amplitude(values.col(i), frames(0, i), frames(1, i), lambda);
    q(0, i) = a.qu;
    q(1, i) = a.qv;
  }
  return q;
}

Eigen::VectorXd amplitude_residual(const StencilBlocks& s, const Eigen::VectorXd& f,
                                   const Eigen::Matrix2Xd& frames, double lambda, double epsilon) {
  const Eigen::Matrix2Xd q = squared_amplitudes(stencil_values(s, f), frames, lambda);
  Eigen::VectorXd r(q.cols());
  for (Eigen::Index i = 0; i < q.cols(); ++i)
    r(i) = (q(0, i) - q(1, i)) / (q(0, i) + q(1, i) + epsilon);
  return r;
}

void amplitude_jacobian_values(const StencilBlocks& s, const Eigen::VectorXd& f,
                               const Eigen::Matrix2Xd& frames, double lambda, double epsilon,
                               double* values) {
  check_lambda(lambda);
  const Eigen::Matrix<double, 5, Eigen::Dynamic> x = stencil_values(s, f);
  for (int i = 0; i < s.n_vertices(); ++i) {
    const LocalAmplitude a = local_amplitude(x.col(i), frames(0, i), frames(1, i), lambda);
    // r = D / S with D = q_u - q_v, S = q_u + q_v + eps:
    // dr = ((S - D) dq_u - (S + D) dq_v) / S^2.
    const double S = a.qu + a.qv + epsilon, D = a.qu - a.qv;
    const Values5 alpha =
        S > 0 ? Values5(((S - D) * a.dqu - (S + D) * a.dqv) / (S * S)) : Values5(Values5::Zero());
    for (std::int64_t k = s.offsets[i]; k < s.offsets[i + 1]; ++k)
      values[k] = alpha.dot(s.coefficients.col(k));
  }
}

SparseMatrix amplitude_jacobian(const StencilBlocks& s, const Eigen::VectorXd& f,
                                const Eigen::Matrix2Xd& frames, double lambda, double epsilon) {
  const int n = s.n_vertices();
  std::vector<double> values(s.columns.size());
  amplitude_jacobian_values(s, f, frames, lambda, epsilon, values.data());
  SparseMatrix out(n, n);
  out.reserve(static_cast<Eigen::Index>(values.size()));
  for (int i = 0; i < n; ++i) {
    out.startVec(i);
    for (std::int64_t k = s.offsets[i]; k < s.offsets[i + 1]; ++k)
      out.insertBack(i, s.columns[k]) = values[k];
  }
  out.finalize();
  return out;
}

Eigen::VectorXd amplitude_ratio(const StencilBlocks& s, const Eigen::VectorXd& f, double lambda) {
  const Eigen::Matrix<double, 5, Eigen::Dynamic> x = stencil_values(s, f);
  const Eigen::Matrix2Xd q = squared_amplitudes(x, principal_frames(x), lambda);
  Eigen::VectorXd ratio(q.cols());
  for (Eigen::Index i = 0; i < q.cols(); ++i) {
    const double lo = std::min(q(0, i), q(1, i)), hi = std::max(q(0, i), q(1, i));
    ratio(i) = hi > 0 ? std::sqrt(lo / hi) : 1.0;
  }
  return ratio;
}

}  // namespace specquad::vibration
