#pragma once
// The cotangent Laplacian and the density-modulated L_r of paper eq. 8.

#include <cstdint>

#include <Eigen/Core>
#include <Eigen/SparseCore>

namespace specquad::operators {

using SparseMatrix = Eigen::SparseMatrix<double, Eigen::RowMajor, std::int64_t>;

/// Cotangent stiffness of a triangle mesh and its barycentric lumped areas.
struct CotanLaplacian {
  /// #V x #V symmetric: W(i,j) = (cot a_ij + cot b_ij)/2 for an edge ij, W(i,i) = -sum_j W(i,j).
  /// Negative semi-definite; constants are in its null space.
  SparseMatrix W;
  Eigen::VectorXd vertex_area;  ///< #V: the lumped area of each vertex (see MassLumping)
  int n_clamped = 0;            ///< cotangents clamped to +-kMaxCotangent (needle triangles)
};

/// Cotangents beyond this magnitude (angles below ~0.006 degrees or near 180) are clamped, so a
/// needle triangle cannot produce Inf or NaN.
inline constexpr double kMaxCotangent = 1e4;

/// How a vertex's area is lumped. Barycentric is eq. 8 literally (A_i / 3); Voronoi is the mixed
/// Voronoi area of Meyer et al. 2002 (the paper's own reference for the cot formula): a quarter or
/// half of an obtuse triangle, the Voronoi share otherwise. Both sum to the surface's area.
enum class MassLumping { Barycentric, Voronoi };

/// W and the lumped areas of V (#V x 3), F (#F x 3). Vertices in no face get area 0.
CotanLaplacian cotangent_laplacian(const Eigen::MatrixXd& V, const Eigen::MatrixXi& F,
                                   MassLumping lumping = MassLumping::Barycentric);

/// Density-weighted lumped mass m_i = r_i A_i / 3 (#V).
Eigen::VectorXd density_mass(const CotanLaplacian& cot, const Eigen::VectorXd& r);

/// L_r = diag(m)^-1 W: (L_r f)_i = 3 / (2 A_i r_i) sum_j (cot a_ij + cot b_ij)(f_j - f_i) (eq. 8).
SparseMatrix density_laplacian(const CotanLaplacian& cot, const Eigen::VectorXd& r);

}  // namespace specquad::operators
