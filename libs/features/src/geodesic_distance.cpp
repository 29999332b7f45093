// Fast marching on triangle meshes (Kimmel and Sethian 1998): vertices are finalised in order of
// tentative distance; a triangle with two finalised vertices updates its third vertex with a
// locally planar wavefront (density.hpp). Planar fronts (distance from a straight line) are
// reproduced exactly; a point source has the usual first-order error (a few % within a few edge
// lengths, decreasing with distance); in the tests the result never falls below the exact distance.

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <queue>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Geometry>

#include "specquad/core/errors.hpp"
#include "specquad/features/density.hpp"

namespace specquad::features {
namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();
/// A planar update's front must be within acos(this) of the fronts at its two known vertices.
constexpr double kMinFrontCosine = 0.9;

/// Distance at C from the planar wavefront that passes A at distance dA and B at distance dB,
/// travelling toward C. +infinity if the update is not causal: the characteristic through C does
/// not cross segment AB, the front cannot have those two values (|dB - dA| >= |AB|), or the
/// result is below max(dA, dB). `direction` receives the front's unit direction (3D).
double planar_front_update(const Eigen::Vector3d& A, const Eigen::Vector3d& B,
                           const Eigen::Vector3d& C, double dA, double dB,
                           Eigen::Vector3d& direction) {
  const Eigen::Vector3d ab = B - A;
  const double L = ab.norm();
  if (!(L > 0)) return kInfinity;
  const Eigen::Vector3d x_axis = ab / L;
  const Eigen::Vector3d ac = C - A;
  const double cx = ac.dot(x_axis);             // C in the triangle's plane: A = (0,0),
  const double cy = (ac - cx * x_axis).norm();  // B = (L,0), C = (cx,cy), cy > 0
  if (!(cy > 0)) return kInfinity;
  const double nx = (dB - dA) / L;  // unit front direction n = (nx, ny), ny > 0
  if (!(std::abs(nx) < 1)) return kInfinity;
  const double ny = std::sqrt(1.0 - nx * nx);
  const double foot = cx - nx * cy / ny;  // where the characteristic through C meets AB
  if (foot < 0 || foot > L) return kInfinity;
  const double dC = dA + nx * cx + ny * cy;
  direction = nx * x_axis + ny * (ac - cx * x_axis) / cy;
  return dC >= std::max(dA, dB) ? dC : kInfinity;
}

/// Faces around each vertex, CSR.
void vertex_faces(const Eigen::MatrixXi& F, int n, std::vector<int>& offsets,
                  std::vector<int>& faces) {
  offsets.assign(static_cast<std::size_t>(n) + 1, 0);
  for (int f = 0; f < F.rows(); ++f)
    for (int k = 0; k < 3; ++k) ++offsets[F(f, k) + 1];
  for (int v = 0; v < n; ++v) offsets[v + 1] += offsets[v];
  faces.resize(static_cast<std::size_t>(offsets.back()));
  std::vector<int> fill(offsets.begin(), offsets.end() - 1);
  for (int f = 0; f < F.rows(); ++f)
    for (int k = 0; k < 3; ++k) faces[fill[F(f, k)]++] = f;
}

}  // namespace

Eigen::VectorXd geodesic_distance(const Eigen::MatrixXd& V, const Eigen::MatrixXi& F,
                                  const std::vector<int>& seeds) {
  const int n = static_cast<int>(V.rows());
  for (int f = 0; f < F.rows(); ++f)
    for (int k = 0; k < 3; ++k)
      if (F(f, k) < 0 || F(f, k) >= n)
        throw InvalidInput("geodesic distance: face " + std::to_string(f) + " refers to vertex " +
                           std::to_string(F(f, k)) + " of " + std::to_string(n));
  std::vector<int> offsets, faces;
  vertex_faces(F, n, offsets, faces);

  Eigen::VectorXd dist = Eigen::VectorXd::Constant(n, kInfinity);
  std::vector<char> alive(static_cast<std::size_t>(n), 0);
  using Entry = std::pair<double, int>;  // (tentative distance, vertex): ties by vertex id
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> heap;
  for (int s : seeds) {
    if (s < 0 || s >= n)
      throw InvalidInput("geodesic distance: seed " + std::to_string(s) +
                         " is not a vertex of the mesh");
    if (dist(s) == 0) continue;
    dist(s) = 0;
    heap.push({0.0, s});
  }

  // Front direction at each vertex (unit; zero at seeds): the edge or the planar front that gave
  // its distance. A triangle update is used only if its front agrees with the fronts at both
  // finalised vertices; where two fronts collide (a shock, e.g. the diagonals of a square
  // marched from its boundary) mixing them would fall below the true distance.
  std::vector<Eigen::Vector3d> direction(static_cast<std::size_t>(n), Eigen::Vector3d::Zero());
  auto agrees = [&](int v, const Eigen::Vector3d& front) {
    return direction[v].isZero() || direction[v].dot(front) >= kMinFrontCosine;
  };
  auto position = [&](int v) { return Eigen::Vector3d(V.row(v)); };
  while (!heap.empty()) {
    const auto [d, v] = heap.top();
    heap.pop();
    if (alive[v] || d > dist(v)) continue;
    alive[v] = 1;
    const Eigen::Vector3d pv = position(v);
    for (int i = offsets[v]; i < offsets[v + 1]; ++i) {
      const int f = faces[i];
      int k = 0;
      while (F(f, k) != v) ++k;
      const int p = F(f, (k + 1) % 3), q = F(f, (k + 2) % 3);
      for (const auto& [w, u] : {std::pair{p, q}, std::pair{q, p}}) {
        if (alive[w]) continue;
        const Eigen::Vector3d pw = position(w);
        double candidate = dist(v) + (pw - pv).norm();
        Eigen::Vector3d front = Eigen::Vector3d::Zero();  // edge update: direction unknown
        if (alive[u]) {
          Eigen::Vector3d planar = Eigen::Vector3d::Zero();
          const double t = planar_front_update(pv, position(u), pw, dist(v), dist(u), planar);
          if (t < candidate && agrees(v, planar) && agrees(u, planar)) {
            candidate = t;
            front = planar;
          }
        }
        if (candidate < dist(w)) {
          dist(w) = candidate;
          direction[w] = front;
          heap.push({candidate, w});
        }
      }
    }
  }
  return dist;
}

}  // namespace specquad::features
