// The repair of double arcs (docs/DESIGN.md, "Double arcs"): a saddle whose two descending arcs
// end at the same minimum along different paths joins two nodes twice, which a quad mesh over the
// nodes cannot hold.
#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>

#include "specquad/msc/msc_geometry.hpp"
#include "specquad/testing/planar_grid.hpp"

using namespace specquad;

namespace {

/// Saddles of m whose two descending arcs end at one minimum.
int double_arcs(const msc::MorseSmaleComplex& m) {
  std::vector<std::vector<int>> down(m.nodes.size());
  for (const msc::Arc& a : m.arcs)
    if (a.descending) down[a.saddle].push_back(a.extremum);
  int count = 0;
  for (const auto& ends : down) count += ends.size() == 2 && ends[0] == ends[1];
  return count;
}

/// A ring valley of radius r0 about the centre of [-1,1]^2 (60 x 60 grid), tilted along x:
/// f = cos(theta) g(r) + C (r^2 - r0^2)^2 with g rising from 0 at the centre. On the ring, f has a
/// saddle at theta = 0 (a maximum along the ring, a minimum across it) and a minimum at
/// theta = pi; the saddle's two descending arcs run round the ring, one each way, to that same
/// minimum. Inside the ring three peaks 0.2 from the centre, with saddles between them whose
/// descending arcs also both reach that minimum.
struct Ring {
  test::PlanarGrid grid = test::planar_grid(60, 0.0);
  msc::MeshComplex complex;
  Eigen::VectorXd f;
  Ring() {
    Eigen::MatrixXi edges;
    std::vector<int> corners;
    test::grid_curves(grid, edges, corners);
    complex = msc::mesh_complex(grid.F, static_cast<int>(grid.V.rows()), edges, corners);
    const double r0 = 0.5, C = 32.0;
    f.resize(grid.V.rows());
    for (int v = 0; v < f.size(); ++v) {
      const double x = grid.V(v, 0), y = grid.V(v, 1);
      const double r = std::hypot(x, y);
      const double cos_theta = r > 0 ? x / r : 0.0;
      const auto peak = [&](double angle) {
        const double x0 = 0.2 * std::cos(angle), y0 = 0.2 * std::sin(angle);
        return std::exp(-((x - x0) * (x - x0) + (y - y0) * (y - y0)) / 0.01);
      };
      // A small y term breaks the mirror symmetry, so that no vertex ties with its mirror image.
      f(v) = cos_theta * std::min(r / r0, 1.0) + C * std::pow(r * r - r0 * r0, 2) + 3 * peak(0.0) +
             3 * peak(2.1) + 3 * peak(4.2) + 1e-3 * y;
    }
  }
};

}  // namespace

TEST_CASE("the repairs leave no saddle with both descending arcs at one minimum", "[msc]") {
  const Ring s;
  const msc::MscOptions no_repair{0.01, false};  // persistence merges the flat valley floor
  const auto raw = msc::morse_smale_complex(s.complex, s.f, no_repair, nullptr, &s.grid.V);
  REQUIRE(double_arcs(raw) >= 1);
  const auto fixed = msc::morse_smale_complex(s.complex, s.f, {0.01, true}, nullptr, &s.grid.V);
  // Here the enclosed-extremum and two-arc rules untangle the loops first (each cancels an
  // extremum inside one); the double-arc rule is the fallback for loops they leave, as on
  // rockerarm (tests/cases/test_quad.py checks its mesh for non-manifold edges).
  CHECK(fixed.n_cells_repaired >= 1);
  CHECK(double_arcs(fixed) == 0);
  const auto metrics = msc::msc_metrics(s.complex, s.grid.V, fixed);
  CHECK(metrics.euler_msc == metrics.euler_characteristic);
  CHECK(metrics.corners_as_nodes == Approx(1.0));
}
