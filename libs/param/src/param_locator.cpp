#include "specquad/param/param_locator.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/Geometry>
#include <Eigen/LU>

#include "specquad/param/square_map.hpp"

namespace specquad::param {
namespace {

/// Barycentric weights of p in the uv triangle of small triangle s.
Eigen::Vector3d weights_in(const CornerUV& uv, Eigen::Index s, const Eigen::Vector2d& p) {
  const Eigen::Vector2d a(uv(s, 0), uv(s, 1)), b(uv(s, 2), uv(s, 3)), c(uv(s, 4), uv(s, 5));
  const double det = (b - a).x() * (c - a).y() - (b - a).y() * (c - a).x();
  if (std::abs(det) < 1e-300) return Eigen::Vector3d::Constant(-1e300);
  const double wb = ((p - a).x() * (c - a).y() - (p - a).y() * (c - a).x()) / det;
  const double wc = ((b - a).x() * (p - a).y() - (b - a).y() * (p - a).x()) / det;
  return {1.0 - wb - wc, wb, wc};
}

}  // namespace

ParamLocator::ParamLocator(const BarycentricSubdivision& bs, const CellPatches& patches,
                           const CellParameterisation& param)
    : bs_(bs),
      patches_(patches),
      param_(param),
      triangles_(patches.cells.size()),
      cell_box_(patches.cells.size(), Eigen::Vector4d(1e300, 1e300, -1e300, -1e300)) {
  for (std::size_t s = 0; s < param.cell.size(); ++s) {
    triangles_[param.cell[s]].push_back(static_cast<int>(s));
    Eigen::Vector4d& box = cell_box_[param.cell[s]];
    for (int i = 0; i < 3; ++i) {
      const double u = param.uv(static_cast<Eigen::Index>(s), 2 * i);
      const double v = param.uv(static_cast<Eigen::Index>(s), 2 * i + 1);
      box = Eigen::Vector4d(std::min(box(0), u), std::min(box(1), v), std::max(box(2), u),
                            std::max(box(3), v));
    }
  }
}

ParamLocator::Hit ParamLocator::search(int cell, const Eigen::Vector2d& p, const Hit& start) const {
  Hit best = start;
  const Eigen::Vector4d& box = cell_box_[cell];
  const double cell_slack = std::max(0.0, -best.inside) + 1e-9;
  if (p.x() < box(0) - cell_slack || p.x() > box(2) + cell_slack || p.y() < box(1) - cell_slack ||
      p.y() > box(3) + cell_slack)
    return best;
  for (int s : triangles_[cell]) {
    const auto& uv = param_.uv;
    // Cheap box test first: skip triangles whose uv box misses p by more than the best miss.
    const double slack = std::max(0.0, -best.inside) + 1e-9;
    if (p.x() < std::min({uv(s, 0), uv(s, 2), uv(s, 4)}) - slack ||
        p.x() > std::max({uv(s, 0), uv(s, 2), uv(s, 4)}) + slack ||
        p.y() < std::min({uv(s, 1), uv(s, 3), uv(s, 5)}) - slack ||
        p.y() > std::max({uv(s, 1), uv(s, 3), uv(s, 5)}) + slack)
      continue;
    const Eigen::Vector3d w = weights_in(uv, s, p);
    if (w.minCoeff() > best.inside) best = {s, w, w.minCoeff()};
    if (best.inside >= 0) break;
  }
  return best;
}

ParamLocator::Hit ParamLocator::locate(int cell, const Eigen::Vector2d& uv) const {
  if (!patches_.cells[cell].valid) return {};
  Hit best = search(cell, uv, Hit{});
  if (best.inside >= -1e-9) return best;
  // Beyond the cell's own triangles: look across each side, then across the next side.
  for (int k = 0; k < 4; ++k)
    for (const SideNeighbour& nb : patches_.cells[cell].neighbours[k]) {
      const Eigen::Vector2d q = side_transition(k, nb.side).apply(uv);
      const Hit h = search(nb.cell, q, best);
      if (h.inside > best.inside) best = h;
      if (best.inside >= -1e-9) return best;
      for (int k2 = 0; k2 < 4; ++k2)
        for (const SideNeighbour& nb2 : patches_.cells[nb.cell].neighbours[k2]) {
          if (k2 == nb.side) continue;
          const Hit h2 = search(nb2.cell, side_transition(k2, nb2.side).apply(q), best);
          if (h2.inside > best.inside) best = h2;
          if (best.inside >= -1e-9) return best;
        }
    }
  return best;
}

Eigen::Vector3d ParamLocator::position(const Hit& h) const {
  Eigen::Vector3d x = Eigen::Vector3d::Zero();
  const Eigen::Vector3d w = h.weights.cwiseMax(0.0) / h.weights.cwiseMax(0.0).sum();
  for (int i = 0; i < 3; ++i) x += w(i) * bs_.X.row(bs_.T(h.triangle, i)).transpose();
  return x;
}

Distortion parametric_distortion(const BarycentricSubdivision& bs, const CellParameterisation& p,
                                 const std::vector<char>& valid) {
  const int n_cells = static_cast<int>(valid.size());
  Distortion d{Eigen::VectorXd::Zero(n_cells), 0};
  Eigen::VectorXd area = Eigen::VectorXd::Zero(n_cells);
  for (int s = 0; s < bs.n_triangles(); ++s) {
    if (!valid[p.cell[s]]) continue;
    const Eigen::Vector3d a = bs.X.row(bs.T(s, 0)), b = bs.X.row(bs.T(s, 1)),
                          c = bs.X.row(bs.T(s, 2));
    const Eigen::Vector3d e1 = b - a, e2 = c - a;
    const double l1 = e1.norm();
    const double A = 0.5 * e1.cross(e2).norm();
    if (l1 <= 0 || A <= 0) continue;
    // Surface triangle in a 2D frame: e1 along x.
    Eigen::Matrix2d S;
    S << l1, e1.dot(e2) / l1, 0.0, 2.0 * A / l1;
    Eigen::Matrix2d P;
    P << p.uv(s, 2) - p.uv(s, 0), p.uv(s, 4) - p.uv(s, 0), p.uv(s, 3) - p.uv(s, 1),
        p.uv(s, 5) - p.uv(s, 1);
    const Eigen::Matrix2d J = P * S.inverse();
    if (J.determinant() <= 0) ++d.n_flipped;
    // Singular values of a 2x2 matrix in closed form.
    const double f = 0.5 * (J(0, 0) + J(1, 1)), g = 0.5 * (J(1, 0) - J(0, 1));
    const double h = 0.5 * (J(0, 0) - J(1, 1)), k = 0.5 * (J(1, 0) + J(0, 1));
    const double q = std::hypot(f, g), r = std::hypot(h, k);
    const double smax = q + r, smin = std::abs(q - r);
    const double ratio = smin > 1e-300 ? smax / smin : 1e6;
    d.per_cell(p.cell[s]) += A * std::min(ratio, 1e6);
    area(p.cell[s]) += A;
  }
  for (int c = 0; c < n_cells; ++c)
    d.per_cell(c) = valid[c] && area(c) > 0 ? d.per_cell(c) / area(c) : (valid[c] ? 1.0 : NAN);
  return d;
}

}  // namespace specquad::param
