#include <catch2/catch.hpp>
#include <cmath>
#include <numbers>

#include "specquad/msc/morse_smale_complex.hpp"
#include "specquad/testing/planar_grid.hpp"

using namespace specquad;

namespace {

struct Counts {
  int minima = 0, saddles = 0, maxima = 0, quads = 0, arcs = 0, cells = 0;
};

Counts count(const msc::MorseSmaleComplex& m) {
  Counts c;
  for (const auto& n : m.nodes) {
    c.minima += n.type == msc::NodeType::Minimum;
    c.saddles += n.type == msc::NodeType::Saddle;
    c.maxima += n.type == msc::NodeType::Maximum;
  }
  for (const auto& cell : m.cells) c.quads += cell.kind == msc::CellKind::Quad;
  c.arcs = static_cast<int>(m.arcs.size());
  c.cells = static_cast<int>(m.cells.size());
  return c;
}

msc::MorseSmaleComplex square_msc(int cells, double jitter, int n_periods) {
  const auto g = test::planar_grid(cells, jitter);
  Eigen::MatrixXi edges;
  std::vector<int> corners;
  test::grid_curves(g, edges, corners);
  const auto complex = msc::mesh_complex(g.F, static_cast<int>(g.V.rows()), edges, corners);
  const double k = n_periods * std::numbers::pi;
  const double a = -1.0 / (k * k * std::cos(k));
  Eigen::VectorXd f(g.V.rows());
  for (int v = 0; v < f.size(); ++v) f(v) = a * (std::cos(k * g.V(v, 0)) + std::cos(k * g.V(v, 1)));
  return msc::morse_smale_complex(complex, f, {});
}

}  // namespace

TEST_CASE("the analytic square QE at n = 4 has the (2n+1)^2-node quad layout") {
  for (double jitter : {0.0, 0.2}) {
    INFO("jitter " << jitter);
    const auto m = square_msc(64, jitter, 4);
    const Counts c = count(m);
    CHECK(c.minima == 25);
    CHECK(c.saddles == 40);
    CHECK(c.maxima == 16);
    CHECK(c.cells == 64);
    CHECK(c.quads == 64);
    CHECK(c.minima + c.saddles + c.maxima - c.arcs + c.cells == 1);
  }
}

TEST_CASE("the analytic square QE at n = 6 has 169 nodes and 144 quads") {
  const auto m = square_msc(96, 0.15, 6);
  const Counts c = count(m);
  CHECK(c.minima + c.saddles + c.maxima == 169);
  CHECK(c.quads == 144);
  CHECK(c.cells == 144);
}
