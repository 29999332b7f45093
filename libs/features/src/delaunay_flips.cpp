// Lawson edge flips restricted to flat regions (delaunay_flips.hpp).

#include "specquad/features/delaunay_flips.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <deque>
#include <numbers>
#include <unordered_map>
#include <unordered_set>
#include <vector>

#include <Eigen/Geometry>

namespace specquad::features {
namespace {

std::uint64_t edge_key(int a, int b) {
  if (a > b) std::swap(a, b);
  return (static_cast<std::uint64_t>(a) << 32) | static_cast<std::uint32_t>(b);
}

/// Angle at p of the triangle (p, q, s).
double angle_at(const Eigen::Vector3d& p, const Eigen::Vector3d& q, const Eigen::Vector3d& s) {
  const Eigen::Vector3d u = q - p, v = s - p;
  return std::atan2(u.cross(v).norm(), u.dot(v));
}

class FlipMesh {
 public:
  FlipMesh(const Eigen::MatrixXd& V, Eigen::MatrixXi& F, const Eigen::MatrixXi& curve_edges)
      : V_(V), F_(F) {
    for (int i = 0; i < curve_edges.rows(); ++i)
      curves_.insert(edge_key(curve_edges(i, 0), curve_edges(i, 1)));
    faces_of_.reserve(static_cast<std::size_t>(F.rows()) * 3 / 2 + 1);
    for (int f = 0; f < F.rows(); ++f)
      for (int k = 0; k < 3; ++k) attach(F(f, k), F(f, (k + 1) % 3), f);
  }

  /// Every edge once, in increasing key order.
  std::vector<std::uint64_t> sorted_edges() const {
    std::vector<std::uint64_t> keys;
    keys.reserve(faces_of_.size());
    for (const auto& [key, faces] : faces_of_) keys.push_back(key);
    std::sort(keys.begin(), keys.end());
    return keys;
  }

  /// Flips the edge if it satisfies every condition of flip_flat_edges_to_delaunay; appends the
  /// four edges around it to `touched` then. Returns whether it flipped.
  bool try_flip(std::uint64_t key, double max_normal_angle, std::vector<std::uint64_t>& touched) {
    const auto it = faces_of_.find(key);
    if (it == faces_of_.end() || it->second[1] < 0 || curves_.count(key)) return false;
    const int f = it->second[0], g = it->second[1];
    const int x = static_cast<int>(key >> 32), y = static_cast<int>(key & 0xffffffffu);
    const int z = opposite(f, x, y), w = opposite(g, x, y);
    if (z == w || faces_of_.count(edge_key(z, w))) return false;
    const Eigen::Vector3d X = V_.row(x), Y = V_.row(y), Z = V_.row(z), W = V_.row(w);
    if (!(face_normal_angle(f, g) <= max_normal_angle)) return false;
    if (!(angle_at(Z, X, Y) + angle_at(W, X, Y) > std::numbers::pi + 1e-12)) return false;
    if (!((Z - W).squaredNorm() < (X - Y).squaredNorm())) return false;
    flip(f, g, x, y, z, w);
    for (const auto& [a, b] : {std::pair{x, z}, {z, y}, {y, w}, {w, x}})
      touched.push_back(edge_key(a, b));
    return true;
  }

 private:
  void attach(int a, int b, int f) {
    auto& faces = faces_of_.try_emplace(edge_key(a, b), std::array<int, 2>{-1, -1}).first->second;
    (faces[0] < 0 ? faces[0] : faces[1]) = f;
  }
  void replace(int a, int b, int from, int to) {
    for (int& h : faces_of_.at(edge_key(a, b)))
      if (h == from) h = to;
  }
  int opposite(int f, int a, int b) const {
    for (int k = 0; k < 3; ++k)
      if (F_(f, k) != a && F_(f, k) != b) return F_(f, k);
    return -1;
  }
  /// True if face f runs a -> b in its winding.
  bool winding_has(int f, int a, int b) const {
    for (int k = 0; k < 3; ++k)
      if (F_(f, k) == a && F_(f, (k + 1) % 3) == b) return true;
    return false;
  }
  Eigen::Vector3d normal(int f) const {
    const Eigen::Vector3d p = V_.row(F_(f, 0)), q = V_.row(F_(f, 1)), s = V_.row(F_(f, 2));
    return (q - p).cross(s - p);
  }
  double face_normal_angle(int f, int g) const {
    const Eigen::Vector3d a = normal(f), b = normal(g);
    return std::atan2(a.cross(b).norm(), a.dot(b));
  }
  /// Replaces faces f (holding x, y, z) and g (holding y, x, w) by the two triangles on the
  /// diagonal z-w, each keeping its orientation.
  void flip(int f, int g, int x, int y, int z, int w) {
    // Name the edge's ends so that f runs a -> b: then f = (a, b, z), g = (b, a, w), and the
    // quadrilateral is a, w, b, z counter-clockwise in the faces' winding.
    const int a = winding_has(f, x, y) ? x : y, b = a == x ? y : x;
    F_.row(f) << a, w, z;
    F_.row(g) << w, b, z;
    faces_of_.erase(edge_key(x, y));
    faces_of_[edge_key(z, w)] = {f, g};
    replace(a, w, g, f);  // (a, w) moved from g to f
    replace(b, z, f, g);  // (b, z) moved from f to g
  }

  const Eigen::MatrixXd& V_;
  Eigen::MatrixXi& F_;
  std::unordered_set<std::uint64_t> curves_;
  std::unordered_map<std::uint64_t, std::array<int, 2>> faces_of_;
};

}  // namespace

std::int64_t flip_flat_edges_to_delaunay(const Eigen::MatrixXd& V, Eigen::MatrixXi& F,
                                         const Eigen::MatrixXi& curve_edges,
                                         const FlipOptions& options) {
  FlipMesh mesh(V, F, curve_edges);
  const std::vector<std::uint64_t> initial = mesh.sorted_edges();
  std::deque<std::uint64_t> queue(initial.begin(), initial.end());
  std::vector<std::uint64_t> touched;
  std::int64_t flips = 0;
  while (!queue.empty()) {
    const std::uint64_t key = queue.front();
    queue.pop_front();
    touched.clear();
    if (!mesh.try_flip(key, options.max_normal_angle, touched)) continue;
    ++flips;
    queue.insert(queue.end(), touched.begin(), touched.end());
  }
  return flips;
}

}  // namespace specquad::features
