#include "specquad/param/cell_parameterisation.hpp"

#include <algorithm>
#include <array>
#include <string>

#include <Eigen/SparseCholesky>

#include "specquad/core/errors.hpp"
#include "specquad/param/square_map.hpp"

namespace specquad::param {
namespace {

/// Boundary positions of a cell's loop: each side by arc length between its corners.
std::vector<Eigen::Vector2d> boundary_positions(const BarycentricSubdivision& bs,
                                                const CellPatch& p) {
  std::vector<Eigen::Vector2d> uv(p.loop.size());
  for (int k = 0; k < 4; ++k) {
    const int a = p.corner_index[k], b = p.corner_index[k + 1];
    std::vector<double> length{0.0};
    for (int n = a; n < b; ++n) {
      const int next = p.loop[(n + 1) % p.loop.size()];
      length.push_back(length.back() + (bs.X.row(next) - bs.X.row(p.loop[n])).norm());
    }
    const Eigen::Vector2d c0 = square_corner(k), c1 = square_corner(k + 1);
    for (int n = a; n < b; ++n) {
      const double t = length.back() > 0 ? length[n - a] / length.back() : 0.0;
      uv[n] = (1 - t) * c0 + t * c1;
    }
  }
  return uv;
}

/// The cell's points, sorted, with the boundary ones' fixed positions; returns false if the
/// harmonic solve fails.
bool parameterise_cell(const BarycentricSubdivision& bs, const CellPatch& p,
                       const Eigen::MatrixXd& w, CornerUV& uv) {
  std::vector<int> points;
  for (int s : p.triangles)
    for (int i = 0; i < 3; ++i) points.push_back(bs.T(s, i));
  std::sort(points.begin(), points.end());
  points.erase(std::unique(points.begin(), points.end()), points.end());
  auto index = [&](int x) {
    return static_cast<int>(std::lower_bound(points.begin(), points.end(), x) - points.begin());
  };
  // unknown[i]: interior unknown index of points[i], or -1 on the boundary (value in fixed[i]).
  std::vector<int> unknown(points.size(), 0);
  std::vector<Eigen::Vector2d> fixed(points.size(), Eigen::Vector2d::Zero());
  const std::vector<Eigen::Vector2d> boundary = boundary_positions(bs, p);
  for (std::size_t n = 0; n < p.loop.size(); ++n) {
    const int i = index(p.loop[n]);
    unknown[i] = -1;
    fixed[i] = boundary[n];
  }
  int n = 0;
  for (int& u : unknown)
    if (u == 0) u = n++;
  // Local index of every corner once (the edge loop below would look each up twice).
  std::vector<std::array<int, 3>> corner(p.triangles.size());
  for (std::size_t t = 0; t < p.triangles.size(); ++t)
    for (int i = 0; i < 3; ++i) corner[t][i] = index(bs.T(p.triangles[t], i));
  std::vector<Eigen::Triplet<double>> triplets;
  triplets.reserve(12 * p.triangles.size());
  Eigen::MatrixXd rhs = Eigen::MatrixXd::Zero(n, 2);
  for (std::size_t t = 0; t < p.triangles.size(); ++t)
    for (int i = 0; i < 3; ++i) {
      const int a = corner[t][i], b = corner[t][(i + 1) % 3];
      const double wi = w(p.triangles[t], i);
      const int ua = unknown[a], ub = unknown[b];
      if (ua >= 0) {
        triplets.emplace_back(ua, ua, wi);
        if (ub >= 0)
          triplets.emplace_back(ua, ub, -wi);
        else
          rhs.row(ua) += wi * fixed[b].transpose();
      }
      if (ub >= 0) {
        triplets.emplace_back(ub, ub, wi);
        if (ua >= 0)
          triplets.emplace_back(ub, ua, -wi);
        else
          rhs.row(ub) += wi * fixed[a].transpose();
      }
    }
  Eigen::MatrixXd x(n, 2);
  if (n > 0) {
    Eigen::SparseMatrix<double> L(n, n);
    L.setFromTriplets(triplets.begin(), triplets.end());
    Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver(L);
    if (solver.info() != Eigen::Success) return false;
    x = solver.solve(rhs);
  }
  for (std::size_t t = 0; t < p.triangles.size(); ++t)
    for (int i = 0; i < 3; ++i) {
      const int k = corner[t][i];
      const Eigen::Vector2d q = unknown[k] >= 0 ? Eigen::Vector2d(x.row(unknown[k])) : fixed[k];
      uv.block<1, 2>(p.triangles[t], 2 * i) = q.transpose();
    }
  return true;
}

}  // namespace

CornerUV cell_parameterisation(const BarycentricSubdivision& bs, const CellPatches& patches,
                               const Eigen::MatrixXd& weights) {
  CornerUV uv = CornerUV::Zero(bs.n_triangles(), 6);
  const auto n_cells = static_cast<int>(patches.cells.size());
  std::vector<char> ok(n_cells, 1);
  // Cells are independent (each writes only its own triangles' rows): the same bytes with any
  // number of threads.
#pragma omp parallel for schedule(dynamic, 16)
  for (int c = 0; c < n_cells; ++c)
    if (patches.cells[c].valid) ok[c] = parameterise_cell(bs, patches.cells[c], weights, uv);
  for (int c = 0; c < n_cells; ++c)
    if (!ok[c])
      throw SolverError("param-relax: the harmonic map of cell " + std::to_string(c) +
                        " could not be factored");
  return uv;
}

}  // namespace specquad::param
