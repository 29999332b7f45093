#include "specquad/param/param_locator.hpp"
#include "specquad/param/square_map.hpp"

namespace specquad::param {
namespace {

/// The side through which a point leaves the unit square (-1 if it is inside).
int exit_side(const Eigen::Vector2d& p) {
  const double violation[4] = {-p(1), p(0) - 1, p(1) - 1, -p(0)};
  int side = -1;
  double worst = 1e-12;
  for (int k = 0; k < 4; ++k)
    if (violation[k] > worst) worst = violation[k], side = k;
  return side;
}

}  // namespace

CellParameterisation relabel(const CellPatches& patches, const std::vector<int>& cell,
                             const CornerUV& uv) {
  CellParameterisation out{cell, uv};
  // Triangles are independent.
#pragma omp parallel for schedule(static)
  for (Eigen::Index s = 0; s < uv.rows(); ++s) {
    for (int step = 0; step < 8 && patches.cells[out.cell[s]].valid; ++step) {
      const Eigen::Vector2d centroid((out.uv(s, 0) + out.uv(s, 2) + out.uv(s, 4)) / 3.0,
                                     (out.uv(s, 1) + out.uv(s, 3) + out.uv(s, 5)) / 3.0);
      const int side = exit_side(centroid);
      if (side < 0) break;
      const SideNeighbour nb = patches.cells[out.cell[s]].neighbour[side];
      if (nb.cell < 0) break;
      const SquareMap m = side_transition(side, nb.side);
      for (int i = 0; i < 3; ++i)
        out.uv.block<1, 2>(s, 2 * i) = m.apply(out.uv.block<1, 2>(s, 2 * i).transpose());
      out.cell[s] = nb.cell;
    }
  }
  return out;
}

}  // namespace specquad::param
