// The repair of flat corners at curve minima (docs/DESIGN.md, "Flat curve minima"): a boundary
// minimum whose only arcs run along the boundary gives a cell with a 180-degree corner.
#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>

#include "specquad/msc/msc_geometry.hpp"
#include "specquad/testing/planar_grid.hpp"

using namespace specquad;

namespace {

/// Cells whose minimum is a non-corner curve vertex with curve saddles on both sides.
int flat_cells(const msc::MeshComplex& c, const msc::MorseSmaleComplex& m) {
  int count = 0;
  for (const msc::Cell& cell : m.cells) {
    if (cell.kind != msc::CellKind::Quad) continue;
    const int v = m.nodes[cell.corners[0]].cell;
    const auto curve_saddle = [&](int n) {
      return m.nodes[n].type == msc::NodeType::Saddle && c.curve_edge[m.nodes[n].cell];
    };
    count += c.curve_vertex[v] && !c.corner[v] && curve_saddle(cell.corners[1]) &&
             curve_saddle(cell.corners[3]);
  }
  return count;
}

/// f = -(cos 4 pi x + cos 4 pi y) on a 40 x 40 grid of [-1,1]^2 (an 8 x 8 layout, the boundary
/// a minimal line) plus `amplitude` times a Gaussian of variance-like width `width2` at (x0, y0).
struct Scene {
  test::PlanarGrid grid = test::planar_grid(40, 0.0);
  msc::MeshComplex complex;
  Eigen::VectorXd f;
  Scene(double x0, double y0, double width2, double amplitude) {
    Eigen::MatrixXi edges;
    std::vector<int> corners;
    test::grid_curves(grid, edges, corners);
    complex = msc::mesh_complex(grid.F, static_cast<int>(grid.V.rows()), edges, corners);
    const double k = 4 * std::numbers::pi;
    f.resize(grid.V.rows());
    for (int v = 0; v < f.size(); ++v) {
      const double x = grid.V(v, 0), y = grid.V(v, 1);
      const double bump = std::exp(-(std::pow(x - x0, 2) + std::pow(y - y0, 2)) / width2);
      f(v) = -(std::cos(k * x) + std::cos(k * y)) + amplitude * bump;
    }
  }
};

/// A narrow dip on the boundary y = -1 at x = 0.19, between the boundary minimum at x = 0 and
/// the saddle at x = 0.25: a new boundary minimum (x = 0.2) and saddle (0.175), and no interior
/// arc into that minimum.
Scene boundary_dip() {
  return Scene(0.19, -1.0, 0.0016, -1.0);
}

}  // namespace

TEST_CASE("a dip on the boundary between a minimum and a saddle is cancelled, not left flat",
          "[msc]") {
  const Scene s = boundary_dip();
  const msc::MeshComplex& c = s.complex;
  const auto& grid = s.grid;
  const auto& f = s.f;
  const msc::MscOptions keep_all{0.0, true};
  const auto raw = msc::morse_smale_complex(c, f, keep_all);  // no positions: no flat repair
  REQUIRE(flat_cells(c, raw) == 1);
  CHECK(raw.n_flat_curve_minima == 0);

  const auto fixed = msc::morse_smale_complex(c, f, keep_all, nullptr, &grid.V);
  CHECK(fixed.n_flat_curve_minima == 1);
  CHECK(flat_cells(c, fixed) == 0);
  CHECK(fixed.cells.size() == 64);
  for (const auto& cell : fixed.cells) CHECK(cell.kind == msc::CellKind::Quad);
  const auto metrics = msc::msc_metrics(c, grid.V, fixed);
  CHECK(metrics.euler_msc == metrics.euler_characteristic);
  CHECK(metrics.corners_as_nodes == Approx(1.0));
}

TEST_CASE("a curve minimum on a bent stretch keeps its corner", "[msc]") {
  // The same dip, but the positions bent so that the boundary turns by 60 degrees at the dip's
  // minimum: the corner there is not flat, and cancelling would lengthen a chord along a bend.
  const Scene s = boundary_dip();
  const msc::MeshComplex& c = s.complex;
  // Fold the sheet about the line x = 0.2, through the dip's minimum, by 60 degrees: the same
  // complex, but the boundary bends there.
  Eigen::MatrixXd bent = s.grid.V;
  for (int v = 0; v < bent.rows(); ++v) {
    const double d = bent(v, 0) - 0.2;
    if (d > 0)
      bent.row(v) << 0.2 + d * std::cos(std::numbers::pi / 3), bent(v, 1),
          d * std::sin(std::numbers::pi / 3);
  }
  const auto m = msc::morse_smale_complex(c, s.f, {0.0, true}, nullptr, &bent);
  CHECK(m.n_flat_curve_minima == 0);
  CHECK(flat_cells(c, m) == 1);
}

TEST_CASE("a maximum with two arcs (a doublet of cells) is cancelled", "[msc]") {
  // f = -(cos 4 pi x + cos 4 pi y) with a bump on the interior saddle at (0.25, 0): the saddle
  // becomes a maximum with a new saddle on each side, and its only two arcs come from them.
  const Scene s(0.25, 0.0, 0.003, 1.5);
  const msc::MeshComplex& c = s.complex;
  const auto& grid = s.grid;
  const auto& f = s.f;
  const auto two_arc_extrema = [&c](const msc::MorseSmaleComplex& m) {  // off the curves
    std::vector<int> arcs(m.nodes.size(), 0);
    for (const auto& a : m.arcs) ++arcs[a.extremum];
    int count = 0;
    for (std::size_t n = 0; n < m.nodes.size(); ++n)
      count += arcs[n] == 2 &&
               !(m.nodes[n].type == msc::NodeType::Minimum && c.curve_vertex[m.nodes[n].cell]);
    return count;
  };
  const auto raw = msc::morse_smale_complex(c, f, {0.0, false}, nullptr, &grid.V);
  REQUIRE(two_arc_extrema(raw) == 1);
  const auto fixed = msc::morse_smale_complex(c, f, {0.0, true}, nullptr, &grid.V);
  CHECK(fixed.n_two_arc_extrema == 1);
  CHECK(two_arc_extrema(fixed) == 0);
  CHECK(fixed.cells.size() == 64);
  for (const auto& cell : fixed.cells) CHECK(cell.kind == msc::CellKind::Quad);
  const auto metrics = msc::msc_metrics(c, grid.V, fixed);
  CHECK(metrics.euler_msc == metrics.euler_characteristic);
}
