#include <Eigen/Geometry>
#include "specquad/operators/local_chart.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>
#include <stdexcept>

namespace specquad::operators {
namespace {

double scale_for(const VertexFan& fan, AngleScaling scaling) {
  const double sum = fan.angle_sum();
  if (!(sum > 0)) return 1.0;
  switch (scaling) {
    case AngleScaling::FullTurn: return 2.0 * std::numbers::pi / sum;
    case AngleScaling::HalfTurn: return std::numbers::pi / sum;
    case AngleScaling::None: return 1.0;
  }
  return 1.0;
}

/// Geodesic polar coordinates of the one-ring.
void place_one_ring(const ChartMesh& m, int v, const VertexFan& fan, LocalChart& chart) {
  const Eigen::Vector3d p = m.V->row(v);
  double phi = 0.0;
  for (std::size_t k = 0; k < fan.ring.size(); ++k) {
    const double radius = (Eigen::Vector3d(m.V->row(fan.ring[k])) - p).norm();
    chart.vertices.push_back(fan.ring[k]);
    chart.uv.emplace_back(radius * std::cos(phi), radius * std::sin(phi));
    if (k < fan.angles.size()) phi += chart.angle_scale * fan.angles[k];
  }
}

/// Position of z in the chart, given the chart positions of x and y where (x, y, z) is a face in
/// winding order: the triangle's true shape, placed counter-clockwise on the edge x->y.
Eigen::Vector2d unfold(const Eigen::MatrixXd& V, int x, int y, int z, const Eigen::Vector2d& px,
                       const Eigen::Vector2d& py) {
  const Eigen::Vector3d X = V.row(x), Y = V.row(y), Z = V.row(z);
  const Eigen::Vector3d e = Y - X, w = Z - X;
  const double len2 = e.squaredNorm();
  const double along = w.dot(e) / len2;
  const double across = e.cross(w).norm() / len2;
  const Eigen::Vector2d E = py - px;
  return px + along * E + across * Eigen::Vector2d(-E.y(), E.x());
}

/// Adds one ring of vertices to the chart by unfolding faces with two placed vertices.
void grow_ring(const ChartMesh& m, LocalChart& chart, std::map<int, Eigen::Vector2d>& placed) {
  // Candidates: unplaced vertices of faces around already placed vertices.
  std::vector<int> faces;
  for (int w : chart.vertices)
    for (int f : (*m.fans)[w].faces) faces.push_back(f);
  std::sort(faces.begin(), faces.end());
  faces.erase(std::unique(faces.begin(), faces.end()), faces.end());
  const Eigen::MatrixXi& F = *m.F;
  std::map<int, char> allowed;
  for (int f : faces)
    for (int k = 0; k < 3; ++k)
      if (!placed.count(F(f, k))) allowed[F(f, k)] = 1;
  // Passes: a face with two placed vertices places its third; new vertices enable more faces.
  while (!allowed.empty()) {
    std::map<int, std::pair<Eigen::Vector2d, int>> sums;
    for (int f : faces)
      for (int k = 0; k < 3; ++k) {
        const int x = F(f, k), y = F(f, (k + 1) % 3), z = F(f, (k + 2) % 3);
        if (!placed.count(x) || !placed.count(y) || placed.count(z) || !allowed.count(z)) continue;
        auto& [sum, count] = sums.try_emplace(z, Eigen::Vector2d::Zero(), 0).first->second;
        sum += unfold(*m.V, x, y, z, placed.at(x), placed.at(y));
        ++count;
      }
    if (sums.empty()) break;
    for (const auto& [z, sc] : sums) {
      const Eigen::Vector2d p = sc.first / sc.second;
      placed[z] = p;
      chart.vertices.push_back(z);
      chart.uv.push_back(p);
      allowed.erase(z);
    }
    // Faces of the newly placed vertices may reach further allowed vertices.
    for (const auto& [z, sc] : sums)
      for (int f : (*m.fans)[z].faces) faces.push_back(f);
    std::sort(faces.begin(), faces.end());
    faces.erase(std::unique(faces.begin(), faces.end()), faces.end());
  }
}

}  // namespace

Eigen::Vector2d LocalChart::position_of(int v) const {
  const int i = index_of(v);
  if (i < 0) throw std::out_of_range("vertex " + std::to_string(v) + " is not in the chart");
  return uv[i];
}

int LocalChart::index_of(int v) const {
  for (std::size_t i = 0; i < vertices.size(); ++i)
    if (vertices[i] == v) return static_cast<int>(i);
  return -1;
}

LocalChart local_chart(const ChartMesh& m, int v, int rings, AngleScaling scaling) {
  const VertexFan& fan = (*m.fans)[v];
  LocalChart chart;
  chart.rings = std::max(1, rings);
  chart.angle_scale = scale_for(fan, scaling);
  chart.vertices.push_back(v);
  chart.uv.emplace_back(0.0, 0.0);
  place_one_ring(m, v, fan, chart);
  if (chart.rings == 1) return chart;
  std::map<int, Eigen::Vector2d> placed;
  for (std::size_t i = 0; i < chart.vertices.size(); ++i) placed[chart.vertices[i]] = chart.uv[i];
  for (int r = 2; r <= chart.rings; ++r) grow_ring(m, chart, placed);
  return chart;
}

}  // namespace specquad::operators
