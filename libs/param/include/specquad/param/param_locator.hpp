#pragma once
// The relaxed parameterisation as the rest of the pipeline uses it: every small triangle in the
// cell whose square holds its centroid, with its corners' (u, v) in that cell's frame, and the
// inverse map from a cell's (u, v) to a point on the surface.

#include <vector>

#include <Eigen/Core>

#include "specquad/param/cell_parameterisation.hpp"

namespace specquad::param {

struct CellParameterisation {
  std::vector<int> cell;  ///< 6 #F: cell of each small triangle
  CornerUV uv;            ///< 6 #F x 6: its corners' (u, v) in that cell's frame
};

/// Moves each small triangle (uv in the frame of `cell`) across cell sides, with the transition
/// maps, until its centroid lies in its cell's square (or it meets the surface boundary).
CellParameterisation relabel(const CellPatches& patches, const std::vector<int>& cell,
                             const CornerUV& uv);

/// Finds surface points by cell coordinates.
class ParamLocator {
 public:
  /// A point on a small triangle: barycentric weights of its corners; `inside` is the smallest
  /// weight (>= 0 inside the triangle, slightly negative for points on the square's edge that
  /// fall between triangles by rounding).
  struct Hit {
    int triangle = -1;
    Eigen::Vector3d weights = Eigen::Vector3d::Zero();
    double inside = -1e300;
  };
  ParamLocator(const BarycentricSubdivision& bs, const CellPatches& patches,
               const CellParameterisation& param);
  /// The surface point at (u, v) of `cell` (looking into neighbouring cells when (u, v) lies
  /// beyond the triangles of the cell itself). No hit (triangle -1) in an invalid cell.
  Hit locate(int cell, const Eigen::Vector2d& uv) const;
  /// Its position (the subdivision's coordinates).
  Eigen::Vector3d position(const Hit& h) const;

 private:
  /// The best of `best` and the triangles of `cell` at uv: cells and triangles whose uv box
  /// misses uv by more than best's miss are skipped, as none of them could beat it.
  Hit search(int cell, const Eigen::Vector2d& uv, const Hit& best) const;
  const BarycentricSubdivision& bs_;
  const CellPatches& patches_;
  const CellParameterisation& param_;
  std::vector<std::vector<int>> triangles_;  ///< per cell
  std::vector<Eigen::Vector4d>
      cell_box_;  ///< per cell: min u, min v, max u, max v of its triangles
};

/// Per cell, the area-weighted mean over its small triangles of the conformal distortion
/// sigma_max / sigma_min of the map surface -> square (1 = conformal). Also counts small
/// triangles whose image is flipped (negative orientation). Invalid cells (valid[c] == 0) are
/// skipped and get NaN.
struct Distortion {
  Eigen::VectorXd per_cell;
  int n_flipped = 0;
};
Distortion parametric_distortion(const BarycentricSubdivision& bs, const CellParameterisation& p,
                                 const std::vector<char>& valid);

}  // namespace specquad::param
