// Ear-clipping triangulation of one polygon in its best-fit (Newell) plane.

#include <cmath>
#include <limits>
#include <utility>
#include <vector>

#include <Eigen/Geometry>

#include "clean_mesh_parts.hpp"

namespace specquad::mesh::detail {

namespace {

constexpr int kMaxEarClippingCorners = 500;  // O(n^2) work; larger polygons get a fan

std::vector<Triangle> fan(int n) {
  std::vector<Triangle> out;
  for (int k = 1; k + 1 < n; ++k) out.push_back({0, k, k + 1});
  return out;
}

double cross2(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return a.x() * b.y() - a.y() * b.x();
}

/// Ear clipping over a circular list of the polygon's corners projected to 2D (counter-clockwise).
class EarClipper {
 public:
  explicit EarClipper(std::vector<Eigen::Vector2d> q)
      : q_(std::move(q)), n_(static_cast<int>(q_.size())) {
    prev_.resize(n_);
    next_.resize(n_);
    alive_.assign(n_, 1);
    for (int i = 0; i < n_; ++i) prev_[i] = (i + n_ - 1) % n_, next_[i] = (i + 1) % n_;
    Eigen::Vector2d lo = q_[0], hi = q_[0];
    for (const auto& p : q_) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
    min_area2_ = 1e-12 * (hi - lo).squaredNorm();
    quality_.resize(n_);
    for (int i = 0; i < n_; ++i) quality_[i] = ear_quality(i);
  }

  std::vector<Triangle> run() {
    std::vector<Triangle> out;
    for (int remaining = n_; remaining > 3; --remaining) {
      const int i = choose_ear();
      out.push_back({prev_[i], i, next_[i]});
      alive_[i] = 0;
      next_[prev_[i]] = next_[i];
      prev_[next_[i]] = prev_[i];
      quality_[prev_[i]] = ear_quality(prev_[i]);
      quality_[next_[i]] = ear_quality(next_[i]);
    }
    int i = 0;
    while (!alive_[i]) ++i;
    out.push_back({prev_[i], i, next_[i]});
    return out;
  }

 private:
  /// Twice the signed area of the triangle (prev, i, next).
  double area2(int i) const { return cross2(q_[i] - q_[prev_[i]], q_[next_[i]] - q_[i]); }

  /// Shape quality in (0, 1] of a valid ear (convex, no other corner inside), else -1.
  double ear_quality(int i) const {
    const int a = prev_[i], c = next_[i];
    const double twice_area = area2(i);
    if (!(twice_area > min_area2_)) return -1;
    for (int r = next_[c]; r != a; r = next_[r]) {
      const Eigen::Vector2d& p = q_[r];
      if (p == q_[a] || p == q_[i] || p == q_[c]) continue;
      if (cross2(q_[i] - q_[a], p - q_[a]) >= 0 && cross2(q_[c] - q_[i], p - q_[i]) >= 0 &&
          cross2(q_[a] - q_[c], p - q_[c]) >= 0)
        return -1;
    }
    const double squares = (q_[i] - q_[a]).squaredNorm() + (q_[c] - q_[i]).squaredNorm() +
                           (q_[a] - q_[c]).squaredNorm();
    return 2.0 * std::sqrt(3.0) * twice_area / squares;
  }

  /// The best valid ear; if there is none (self-intersecting or degenerate polygon), the corner
  /// with the largest signed area, so that the clipping always finishes.
  int choose_ear() const {
    int best = -1;
    double best_quality = -1;
    for (int i = 0; i < n_; ++i)
      if (alive_[i] && quality_[i] > best_quality) best = i, best_quality = quality_[i];
    if (best >= 0) return best;
    double best_area = -std::numeric_limits<double>::infinity();
    for (int i = 0; i < n_; ++i)
      if (alive_[i] && area2(i) > best_area) best = i, best_area = area2(i);
    return best;
  }

  std::vector<Eigen::Vector2d> q_;
  int n_;
  std::vector<int> prev_, next_;
  std::vector<char> alive_;
  std::vector<double> quality_;
  double min_area2_ = 0;
};

}  // namespace

std::vector<Triangle> triangulate_polygon(const std::vector<Eigen::Vector3d>& corners) {
  const int n = static_cast<int>(corners.size());
  if (n < 3) return {};
  if (n == 3) return {{0, 1, 2}};
  if (n > kMaxEarClippingCorners) return fan(n);
  Eigen::Vector3d normal = Eigen::Vector3d::Zero();  // Newell: twice the vector area
  for (int i = 1; i + 1 < n; ++i)
    normal += (corners[i] - corners[0]).cross(corners[i + 1] - corners[0]);
  const double length = normal.norm();
  if (!(length > 0) || !std::isfinite(length)) return fan(n);
  const Eigen::Vector3d w = normal / length;
  const Eigen::Vector3d u = w.unitOrthogonal();
  const Eigen::Vector3d v = w.cross(u);  // (u, v, w) right-handed: the polygon runs CCW in (u, v)
  std::vector<Eigen::Vector2d> q(n);
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector3d d = corners[i] - corners[0];
    q[i] = Eigen::Vector2d(d.dot(u), d.dot(v));
  }
  return EarClipper(std::move(q)).run();
}

}  // namespace specquad::mesh::detail
