#include "specquad/subdivide/surface_places.hpp"

#include <algorithm>

namespace specquad::subdivide {

SurfacePlaces surface_places(const spatial::TriangleQuery& surface, const Eigen::MatrixXd& V,
                             const Eigen::VectorXi& hints) {
  SurfacePlaces places;
  places.face.resize(V.rows());
  places.bary.resize(V.rows(), 3);
  for (Eigen::Index v = 0; v < V.rows(); ++v) {
    const int hint = v < hints.size() ? hints(v) : -1;
    const spatial::SurfaceHit hit = surface.closest(V.row(v).transpose(), hint);
    places.face(v) = hit.face;
    places.bary.row(v) = hit.bary.transpose();
    places.max_distance = std::max(places.max_distance, hit.distance);
  }
  return places;
}

}  // namespace specquad::subdivide
