#include "specquad/subdivide/reflex_corners.hpp"

#include <cmath>
#include <limits>

#include <Eigen/Geometry>

namespace specquad::subdivide {
namespace {

/// Angle at a between the directions to b and c.
double angle_at(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
  const Eigen::Vector3d u = b - a, w = c - a;
  return std::atan2(u.cross(w).norm(), u.dot(w));
}

/// The faces around each corner vertex of the prep mesh (empty lists elsewhere).
std::vector<std::vector<int>> faces_at_corners(const param::LayoutContext& ctx) {
  std::vector<std::vector<int>> faces(ctx.corner.size());
  for (Eigen::Index f = 0; f < ctx.F.rows(); ++f)
    for (int k = 0; k < 3; ++k)
      if (ctx.corner[ctx.F(f, k)]) faces[ctx.F(f, k)].push_back(static_cast<int>(f));
  return faces;
}

/// The neighbour x of corner p for which (p, x) is an edge of curve `curve` and points most
/// nearly at `towards`; -1 if p has no edge of that curve.
int first_curve_edge(const param::LayoutContext& ctx, const std::vector<int>& faces_at_p, int p,
                     int curve, const Eigen::Vector3d& towards) {
  const Eigen::Vector3d x0 = ctx.V.row(p).transpose();
  const Eigen::Vector3d want = (towards - x0).normalized();
  int best = -1;
  double best_cos = -2.0;
  for (int f : faces_at_p)
    for (int k = 0; k < 3; ++k) {
      const int x = ctx.F(f, k);
      if (x == p || x == best) continue;
      const int e = ctx.topo.find(p, x);
      if (e < 0 || ctx.edge_curve[e] != curve) continue;
      const double c = (ctx.V.row(x).transpose() - x0).normalized().dot(want);
      if (c > best_cos || (c == best_cos && x < best)) {
        best = x;
        best_cos = c;
      }
    }
  return best;
}

}  // namespace

double surface_sector_angle(const Eigen::MatrixXd& V, const Eigen::MatrixXi& F,
                            const std::vector<int>& faces_at_p, int p, int from, int to) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  if (from == to) return nan;
  double sum = 0.0;
  int x = from;
  for (std::size_t step = 0; step < faces_at_p.size() && x != to; ++step) {
    int next = -1;
    for (int f : faces_at_p) {
      int k = 0;
      while (k < 3 && F(f, k) != p) ++k;
      if (k < 3 && F(f, (k + 1) % 3) == x) {
        next = F(f, (k + 2) % 3);
        sum += angle_at(V.row(p).transpose(), V.row(x).transpose(), V.row(next).transpose());
        break;
      }
    }
    if (next < 0) return nan;  // the surface ends before `to`
    x = next;
  }
  return x == to ? sum : nan;
}

std::vector<ReflexCorner> reflex_corner_cells(const param::LayoutContext& ctx, double min_angle) {
  std::vector<ReflexCorner> out;
  const std::vector<std::vector<int>> faces = faces_at_corners(ctx);
  for (Eigen::Index c = 0; c < ctx.layout.cell_nodes.rows(); ++c) {
    const int node = ctx.layout.cell_nodes(c, 0);
    if (ctx.node_type(node) != 0) continue;
    const int p = ctx.node_cell(node);
    if (!ctx.corner[p] || ctx.layout.corner(static_cast<int>(c), 0) != ctx.layout.node_point[node])
      continue;
    const int side0 = ctx.cell_arcs(c, 0), side3 = ctx.cell_arcs(c, 3);
    if (ctx.arc_curve[side0] < 0 || ctx.arc_curve[side3] < 0) continue;
    const Eigen::Vector3d to_a = ctx.node_position.row(ctx.layout.cell_nodes(c, 1)).transpose();
    const Eigen::Vector3d to_b = ctx.node_position.row(ctx.layout.cell_nodes(c, 3)).transpose();
    const int a = first_curve_edge(ctx, faces[p], p, ctx.arc_curve[side0], to_a);
    const int b = first_curve_edge(ctx, faces[p], p, ctx.arc_curve[side3], to_b);
    if (a < 0 || b < 0) continue;
    const double angle = surface_sector_angle(ctx.V, ctx.F, faces[p], p, a, b);
    if (angle > min_angle) out.push_back({static_cast<int>(c), p, angle});
  }
  return out;
}

}  // namespace specquad::subdivide
