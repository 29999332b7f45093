#include "specquad/param/cell_parameterisation.hpp"

#include <string>
#include <unordered_map>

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

void parameterise_cell(const BarycentricSubdivision& bs, const CellPatch& p,
                       const Eigen::MatrixXd& w, int c, CornerUV& uv) {
  std::unordered_map<int, int> local;  // subdivision point -> unknown index (interior only)
  std::unordered_map<int, Eigen::Vector2d> fixed;
  const std::vector<Eigen::Vector2d> boundary = boundary_positions(bs, p);
  for (std::size_t n = 0; n < p.loop.size(); ++n) fixed[p.loop[n]] = boundary[n];
  for (int s : p.triangles)
    for (int i = 0; i < 3; ++i)
      if (!fixed.count(bs.T(s, i)) && !local.count(bs.T(s, i)))
        local.emplace(bs.T(s, i), static_cast<int>(local.size()));
  const int n = static_cast<int>(local.size());
  std::vector<Eigen::Triplet<double>> triplets;
  Eigen::MatrixXd rhs = Eigen::MatrixXd::Zero(n, 2);
  for (int s : p.triangles)
    for (int i = 0; i < 3; ++i) {
      const int a = bs.T(s, i), b = bs.T(s, (i + 1) % 3);
      const double wi = w(s, i);
      const auto ia = local.find(a), ib = local.find(b);
      if (ia != local.end()) {
        triplets.emplace_back(ia->second, ia->second, wi);
        if (ib != local.end())
          triplets.emplace_back(ia->second, ib->second, -wi);
        else
          rhs.row(ia->second) += wi * fixed.at(b).transpose();
      }
      if (ib != local.end()) {
        triplets.emplace_back(ib->second, ib->second, wi);
        if (ia != local.end())
          triplets.emplace_back(ib->second, ia->second, -wi);
        else
          rhs.row(ib->second) += wi * fixed.at(a).transpose();
      }
    }
  Eigen::MatrixXd x(n, 2);
  if (n > 0) {
    Eigen::SparseMatrix<double> L(n, n);
    L.setFromTriplets(triplets.begin(), triplets.end());
    Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver(L);
    if (solver.info() != Eigen::Success)
      throw SolverError("param-relax: the harmonic map of cell " + std::to_string(c) +
                        " could not be factored");
    x = solver.solve(rhs);
  }
  for (int s : p.triangles)
    for (int i = 0; i < 3; ++i) {
      const auto it = local.find(bs.T(s, i));
      const Eigen::Vector2d q =
          it != local.end() ? Eigen::Vector2d(x.row(it->second)) : fixed.at(bs.T(s, i));
      uv.block<1, 2>(s, 2 * i) = q.transpose();
    }
}

}  // namespace

CornerUV cell_parameterisation(const BarycentricSubdivision& bs, const CellPatches& patches,
                               const Eigen::MatrixXd& weights) {
  CornerUV uv = CornerUV::Zero(bs.n_triangles(), 6);
  for (std::size_t c = 0; c < patches.cells.size(); ++c)
    if (patches.cells[c].valid)
      parameterise_cell(bs, patches.cells[c], weights, static_cast<int>(c), uv);
  return uv;
}

}  // namespace specquad::param
