#include "specquad/spatial/closest_point.hpp"

#include <algorithm>

namespace specquad::spatial {
namespace {

std::vector<Box> triangle_boxes(const Eigen::MatrixXd& V, const Eigen::MatrixXi& F) {
  std::vector<Box> boxes(F.rows());
  for (Eigen::Index f = 0; f < F.rows(); ++f)
    for (int k = 0; k < 3; ++k) boxes[f].extend(V.row(F(f, k)).transpose().eval());
  return boxes;
}

}  // namespace

// Voronoi regions of the triangle's vertices, edges and face, tested in turn.
Eigen::Vector3d closest_point_on_triangle(const Eigen::Vector3d& p, const Eigen::Vector3d& a,
                                          const Eigen::Vector3d& b, const Eigen::Vector3d& c,
                                          Eigen::Vector3d* bary) {
  auto out = [&](double wa, double wb, double wc) {
    if (bary) *bary = Eigen::Vector3d(wa, wb, wc);
    return Eigen::Vector3d(wa * a + wb * b + wc * c);
  };
  const Eigen::Vector3d ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0 && d2 <= 0) return out(1, 0, 0);
  const Eigen::Vector3d bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0 && d4 <= d3) return out(0, 1, 0);
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) {
    const double t = d1 / (d1 - d3);
    return out(1 - t, t, 0);
  }
  const Eigen::Vector3d cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0 && d5 <= d6) return out(0, 0, 1);
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) {
    const double t = d2 / (d2 - d6);
    return out(1 - t, 0, t);
  }
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0) {
    const double t = (d4 - d3) / ((d4 - d3) + (d5 - d6));
    return out(0, 1 - t, t);
  }
  const double denom = va + vb + vc;
  if (!(denom > 0)) return out(1, 0, 0);  // degenerate triangle: fall back to a vertex
  const double v = vb / denom, w = vc / denom;
  return out(1 - v - w, v, w);
}

double squared_distance_to_segment(const Eigen::Vector3d& p, const Eigen::Vector3d& a,
                                   const Eigen::Vector3d& b) {
  const Eigen::Vector3d ab = b - a;
  const double len2 = ab.squaredNorm();
  const double t = len2 > 0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return (a + t * ab - p).squaredNorm();
}

TriangleQuery::TriangleQuery(Eigen::MatrixXd V, Eigen::MatrixXi F)
    : V_(std::move(V)), F_(std::move(F)), tree_(triangle_boxes(V_, F_)) {}

double TriangleQuery::squared_distance(int f, const Eigen::Vector3d& p) const {
  const Eigen::Vector3d a = V_.row(F_(f, 0)), b = V_.row(F_(f, 1)), c = V_.row(F_(f, 2));
  return (closest_point_on_triangle(p, a, b, c) - p).squaredNorm();
}

SurfaceHit TriangleQuery::closest(const Eigen::Vector3d& p, int hint) const {
  const auto [face, d2] = tree_.nearest(
      p, [this](int f, const Eigen::Vector3d& q) { return squared_distance(f, q); }, hint);
  SurfaceHit hit;
  hit.face = face;
  if (face < 0) return hit;
  const Eigen::Vector3d a = V_.row(F_(face, 0)), b = V_.row(F_(face, 1)), c = V_.row(F_(face, 2));
  hit.point = closest_point_on_triangle(p, a, b, c, &hit.bary);
  hit.distance = std::sqrt(d2);
  return hit;
}

}  // namespace specquad::spatial
