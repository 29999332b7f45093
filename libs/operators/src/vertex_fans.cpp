#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include "specquad/core/errors.hpp"
#include "specquad/operators/local_chart.hpp"

namespace specquad::operators {
namespace {

/// Angle at p between the directions to a and b, radians in [0, pi].
double tip_angle(const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  const Eigen::Vector3d u = a - p, w = b - p;
  return std::atan2(u.cross(w).norm(), u.dot(w));
}

struct Corner {
  int face, next, prev;  // face (v, next, prev) in winding order
};

/// Orders a vertex's incident corners into a fan (see VertexFan).
VertexFan order_fan(int v, std::vector<Corner> corners, const Eigen::MatrixXd& V) {
  VertexFan fan;
  std::sort(corners.begin(), corners.end(),
            [](const Corner& a, const Corner& b) { return a.next < b.next; });
  auto by_next = [&](int n) -> int {
    auto it = std::lower_bound(corners.begin(), corners.end(), n,
                               [](const Corner& c, int x) { return c.next < x; });
    return (it != corners.end() && it->next == n) ? static_cast<int>(it - corners.begin()) : -1;
  };
  // A boundary fan starts at the corner whose `next` is nobody's `prev`.
  int start = 0;
  for (std::size_t k = 0; k < corners.size(); ++k) {
    const bool is_prev = std::any_of(corners.begin(), corners.end(),
                                     [&](const Corner& c) { return c.prev == corners[k].next; });
    if (!is_prev) {
      start = static_cast<int>(k);
      fan.boundary = true;
      break;
    }
  }
  std::vector<char> used(corners.size(), 0);
  for (int k = start; k >= 0 && !used[k]; k = by_next(corners[k].prev)) {
    used[k] = 1;
    fan.ring.push_back(corners[k].next);
    fan.faces.push_back(corners[k].face);
    fan.angles.push_back(tip_angle(V.row(v), V.row(corners[k].next), V.row(corners[k].prev)));
    if (fan.boundary && by_next(corners[k].prev) < 0) fan.ring.push_back(corners[k].prev);
  }
  if (fan.faces.size() != corners.size())
    throw TopologyError("vertex " + std::to_string(v) + ": its " + std::to_string(corners.size()) +
                        " faces do not form one fan");
  return fan;
}

}  // namespace

double VertexFan::angle_sum() const {
  double s = 0;
  for (double a : angles) s += a;
  return s;
}

std::vector<VertexFan> vertex_fans(const Eigen::MatrixXd& V, const Eigen::MatrixXi& F) {
  std::vector<std::vector<Corner>> corners(static_cast<std::size_t>(V.rows()));
  for (int f = 0; f < F.rows(); ++f)
    for (int k = 0; k < 3; ++k)
      corners[F(f, k)].push_back({f, F(f, (k + 1) % 3), F(f, (k + 2) % 3)});
  std::vector<VertexFan> fans(corners.size());
  for (std::size_t v = 0; v < corners.size(); ++v)
    if (!corners[v].empty()) fans[v] = order_fan(static_cast<int>(v), std::move(corners[v]), V);
  return fans;
}

}  // namespace specquad::operators
