#pragma once
// Where the final quad mesh's vertices lie on the prep surface: a face and barycentric
// coordinates per vertex, for users who carry data (fields, densities, tags) from the triangle
// mesh to the quad mesh.

#include <Eigen/Core>

#include "specquad/spatial/closest_point.hpp"

namespace specquad::subdivide {

/// The prep-surface place of every vertex of a quad mesh.
struct SurfacePlaces {
  Eigen::VectorXi face;       ///< #V: triangle of the prep mesh
  Eigen::MatrixXd bary;       ///< #V x 3: barycentric coordinates in it (non-negative, sum 1)
  double max_distance = 0.0;  ///< largest |V - its place|, units of V (0 when V is on the surface)
};

/// The closest point of `surface` to every row of V (#V x 3, in the surface's frame). `hints`
/// (empty, or #V faces with -1 for none) are faces near each vertex, for instance where it lay
/// before it was moved; they only speed the search up. Where several faces are equally close (a
/// vertex on a prep edge or vertex) the lowest face index is kept, hint or not.
SurfacePlaces surface_places(const spatial::TriangleQuery& surface, const Eigen::MatrixXd& V,
                             const Eigen::VectorXi& hints = {});

}  // namespace specquad::subdivide
