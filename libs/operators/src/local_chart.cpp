#include "specquad/operators/local_chart.hpp"
#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace specquad::operators {
namespace {

double scale_for(const VertexFan& fan, AngleScaling scaling) {
  const double sum = fan.angle_sum();
  if (!(sum > 0)) return 1.0;
  switch (scaling) {
    case AngleScaling::FullTurn:
      return 2.0 * std::numbers::pi / sum;
    case AngleScaling::HalfTurn:
      return std::numbers::pi / sum;
    case AngleScaling::None:
      return 1.0;
  }
  return 1.0;
}

/// Per-thread scratch: slot[v] = index of v in the chart being built, -1 if absent;
/// pending[v] = accumulated unfolded position and count for a vertex being placed.
struct Workspace {
  std::vector<int> slot;
  std::vector<int> candidate;  // 1 if v may be placed in the ring being grown
  std::vector<Eigen::Vector3d> pending;
  std::vector<char> face_seen;                     // faces already listed for the ring being grown
  std::vector<int> faces, candidates, placed_now;  // grow_ring's lists, kept to reuse their memory
  void ensure(std::size_t n, std::size_t n_faces) {
    if (slot.size() < n) {
      slot.assign(n, -1);
      candidate.assign(n, 0);
      pending.assign(n, Eigen::Vector3d::Zero());
    }
    if (face_seen.size() < n_faces) face_seen.assign(n_faces, 0);
  }
};

Workspace& workspace(std::size_t n, std::size_t n_faces) {
  thread_local Workspace w;
  w.ensure(n, n_faces);
  return w;
}

void add_vertex(LocalChart& chart, Workspace& w, int v, const Eigen::Vector2d& p) {
  w.slot[v] = static_cast<int>(chart.vertices.size());
  chart.vertices.push_back(v);
  chart.uv.push_back(p);
}

/// Geodesic polar coordinates of the one-ring.
void place_one_ring(const ChartMesh& m, int v, const VertexFan& fan, LocalChart& chart,
                    Workspace& w) {
  const Eigen::Vector3d p = m.V->row(v);
  double phi = 0.0;
  for (std::size_t k = 0; k < fan.ring.size(); ++k) {
    const double radius = (Eigen::Vector3d(m.V->row(fan.ring[k])) - p).norm();
    add_vertex(chart, w, fan.ring[k], radius * Eigen::Vector2d(std::cos(phi), std::sin(phi)));
    if (k < fan.angles.size()) phi += chart.angle_scale * fan.angles[k];
  }
}

/// Position of z in the chart, given the chart positions of x and y where (x, y, z) is a face in
/// winding order: the triangle's true shape, placed counter-clockwise on the edge x->y.
Eigen::Vector2d unfold(const RowPositions& V, int x, int y, int z, const Eigen::Vector2d& px,
                       const Eigen::Vector2d& py) {
  const Eigen::Vector3d X = V.row(x), Y = V.row(y), Z = V.row(z);
  const Eigen::Vector3d e = Y - X, d = Z - X;
  const double len2 = e.squaredNorm();
  const double along = d.dot(e) / len2;
  const double across = e.cross(d).norm() / len2;
  const Eigen::Vector2d E = py - px;
  return px + along * E + across * Eigen::Vector2d(-E.y(), E.x());
}

/// Faces around the chart's vertices from index `from` on, appended to `faces` once each.
void collect_faces(const ChartMesh& m, const LocalChart& chart, std::size_t from,
                   std::vector<int>& faces, Workspace& w) {
  for (std::size_t i = from; i < chart.vertices.size(); ++i)
    for (int f : (*m.fans)[chart.vertices[i]].faces)
      if (!w.face_seen[f]) w.face_seen[f] = 1, faces.push_back(f);
}

/// Adds one ring of vertices to the chart by unfolding faces with two placed vertices; each new
/// vertex gets the mean of its unfoldings (identical on a planar mesh).
void grow_ring(const ChartMesh& m, LocalChart& chart, Workspace& w) {
  const RowFaces& F = *m.F;
  std::vector<int>& faces = w.faces;
  std::vector<int>& candidates = w.candidates;
  std::vector<int>& placed_now = w.placed_now;
  faces.clear();
  candidates.clear();
  collect_faces(m, chart, 0, faces, w);
  for (int f : faces)
    for (int k = 0; k < 3; ++k)
      if (w.slot[F(f, k)] < 0 && !w.candidate[F(f, k)]) {
        w.candidate[F(f, k)] = 1;
        candidates.push_back(F(f, k));
      }
  while (true) {
    placed_now.clear();
    for (int f : faces)
      for (int k = 0; k < 3; ++k) {
        const int x = F(f, k), y = F(f, (k + 1) % 3), z = F(f, (k + 2) % 3);
        if (w.slot[x] < 0 || w.slot[y] < 0 || w.slot[z] >= 0 || !w.candidate[z]) continue;
        if (w.pending[z].z() == 0) placed_now.push_back(z);
        w.pending[z].head<2>() += unfold(*m.V, x, y, z, chart.uv[w.slot[x]], chart.uv[w.slot[y]]);
        w.pending[z].z() += 1;
      }
    if (placed_now.empty()) break;
    std::sort(placed_now.begin(), placed_now.end());
    const std::size_t first_new = chart.vertices.size();
    for (int z : placed_now) {
      add_vertex(chart, w, z, w.pending[z].head<2>() / w.pending[z].z());
      w.pending[z].setZero();
      w.candidate[z] = 0;
    }
    collect_faces(m, chart, first_new, faces, w);
  }
  for (int c : candidates) w.candidate[c] = 0;
  for (int f : faces) w.face_seen[f] = 0;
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
  Workspace& w =
      workspace(static_cast<std::size_t>(m.V->rows()), static_cast<std::size_t>(m.F->rows()));
  const VertexFan& fan = (*m.fans)[v];
  LocalChart chart;
  chart.rings = std::max(1, rings);
  chart.angle_scale = scale_for(fan, scaling);
  add_vertex(chart, w, v, Eigen::Vector2d::Zero());
  place_one_ring(m, v, fan, chart, w);
  for (int r = 2; r <= chart.rings; ++r) grow_ring(m, chart, w);
  for (int u : chart.vertices) w.slot[u] = -1;
  return chart;
}

LocalChart grown_chart(const ChartMesh& m, const LocalChart& chart) {
  Workspace& w =
      workspace(static_cast<std::size_t>(m.V->rows()), static_cast<std::size_t>(m.F->rows()));
  LocalChart out = chart;
  for (std::size_t i = 0; i < out.vertices.size(); ++i)
    w.slot[out.vertices[i]] = static_cast<int>(i);
  ++out.rings;
  grow_ring(m, out, w);
  for (int u : out.vertices) w.slot[u] = -1;
  return out;
}

}  // namespace specquad::operators
