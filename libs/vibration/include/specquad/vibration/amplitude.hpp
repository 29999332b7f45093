#pragma once
// Local vibration amplitudes of a function on a triangle mesh (paper eqs. 15-17) and the
// per-vertex amplitude residual (q_u - q_v) / (q_u + q_v) with its exact Jacobian.
//
// At vertex i the derivative stencils give five values: the gradient (g_u, g_v) and the Hessian
// (h_uu, h_uv, h_vv), in the vertex's chart frame. Rotated by the principal angle theta of the
// Hessian (so that h_u'v' = 0), eq. 17 reads
//   q_u = g_u'^2 / (-lambda) + (h_u'u'^2 + h_u'v'^2) / lambda^2,
//   q_v = g_v'^2 / (-lambda) + (h_v'v'^2 + h_u'v'^2) / lambda^2,
// the squared amplitudes A_u^2, A_v^2 of eq. 16. Eq. 18's E_a,i equals 2 r_i^2 with
// r_i = (q_u - q_v) / (q_u + q_v).

#include <cstdint>
#include <vector>

#include <Eigen/Core>
#include <Eigen/SparseCore>

namespace specquad::vibration {

using SparseMatrix = Eigen::SparseMatrix<double, Eigen::RowMajor, std::int64_t>;

/// The five stencils D_u, D_v, D_uu, D_uv, D_vv merged per vertex: vertex i's rows share the
/// column list columns[offsets[i] .. offsets[i+1]) (ascending), and coefficients.col(k) holds the
/// five stencil coefficients (rows: u, v, uu, uv, vv) of column columns[k].
struct StencilBlocks {
  std::vector<std::int64_t> offsets;                      ///< #V + 1
  std::vector<std::int32_t> columns;                      ///< merged column indices
  Eigen::Matrix<double, 5, Eigen::Dynamic> coefficients;  ///< 5 x columns.size()
  int n_vertices() const { return static_cast<int>(offsets.size()) - 1; }
};

/// Merges the five #V x #V stencils. Throws InvalidInput if their shapes differ or are not square.
StencilBlocks merge_stencils(const SparseMatrix& Du, const SparseMatrix& Dv,
                             const SparseMatrix& Duu, const SparseMatrix& Duv,
                             const SparseMatrix& Dvv);

/// 5 x #V: (g_u, g_v, h_uu, h_uv, h_vv) of f at every vertex, chart frame.
Eigen::Matrix<double, 5, Eigen::Dynamic> stencil_values(const StencilBlocks& s,
                                                        const Eigen::VectorXd& f);

/// Principal frame per vertex: (cos theta, sin theta) of the angle from the chart's u axis to the
/// Hessian eigenvector of the larger eigenvalue. 2 x #V. An isotropic Hessian gives theta = 0.
Eigen::Matrix2Xd principal_frames(const Eigen::Matrix<double, 5, Eigen::Dynamic>& values);

/// Squared amplitudes (q_u, q_v) per vertex in the given frames (eq. 16-17), 2 x #V.
/// lambda < 0.
Eigen::Matrix2Xd squared_amplitudes(const Eigen::Matrix<double, 5, Eigen::Dynamic>& values,
                                    const Eigen::Matrix2Xd& frames, double lambda);

/// The residual r_i = (q_u - q_v) / (q_u + q_v + epsilon) per vertex (#V), frames fixed.
/// epsilon >= 0 keeps r defined where f is locally constant.
Eigen::VectorXd amplitude_residual(const StencilBlocks& s, const Eigen::VectorXd& f,
                                   const Eigen::Matrix2Xd& frames, double lambda, double epsilon);

/// dr/df at f with the frames fixed, written into `values` in the layout of `s` (row i's
/// entries at values[offsets[i] .. offsets[i+1]), matching s.columns). values.size() must be
/// s.columns.size().
void amplitude_jacobian_values(const StencilBlocks& s, const Eigen::VectorXd& f,
                               const Eigen::Matrix2Xd& frames, double lambda, double epsilon,
                               double* values);

/// dr/df as a #V x #V sparse matrix (the pattern of s, explicit zeros kept).
SparseMatrix amplitude_jacobian(const StencilBlocks& s, const Eigen::VectorXd& f,
                                const Eigen::Matrix2Xd& frames, double lambda, double epsilon);

/// min(A_u, A_v) / max(A_u, A_v) per vertex in f's own principal frames (1 where both vanish).
Eigen::VectorXd amplitude_ratio(const StencilBlocks& s, const Eigen::VectorXd& f, double lambda);

}  // namespace specquad::vibration
