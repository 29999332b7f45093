// Synthetic traps: an exact plateau, a monkey saddle, equal values at an edge's two ends, and the
// shipped square mesh with the analytic QE sampled at its vertices.
#include <catch2/catch.hpp>
#include <cmath>
#include <numbers>

#include "specquad/mesh/clean_mesh.hpp"
#include "specquad/mesh/mesh_io.hpp"
#include "specquad/msc/msc_geometry.hpp"
#include "specquad/testing/planar_grid.hpp"
#include "specquad/testing/testing.hpp"

using namespace specquad;

namespace {

struct Square {
  test::PlanarGrid grid;
  msc::MeshComplex complex;
};

Square square(int n, double jitter) {
  Square s{test::planar_grid(n, jitter), {}};
  Eigen::MatrixXi edges;
  std::vector<int> corners;
  test::grid_curves(s.grid, edges, corners);
  s.complex = msc::mesh_complex(s.grid.F, static_cast<int>(s.grid.V.rows()), edges, corners);
  return s;
}

/// The invariants every complex must satisfy, whatever f is.
void check_invariants(const msc::MeshComplex& c, const Eigen::MatrixXd& V,
                      const msc::MorseSmaleComplex& m) {
  const auto metrics = msc::msc_metrics(c, V, m);
  CHECK(metrics.euler_msc == metrics.euler_characteristic);
  CHECK(metrics.feature_coverage == Approx(1.0));
  CHECK(metrics.corners_as_nodes == Approx(1.0));
  int saddle_arcs = 0;
  for (const auto& a : m.arcs) {
    CHECK(m.nodes[a.saddle].type == msc::NodeType::Saddle);
    CHECK(m.nodes[a.extremum].type ==
          (a.descending ? msc::NodeType::Minimum : msc::NodeType::Maximum));
    ++saddle_arcs;
  }
  CHECK(saddle_arcs == static_cast<int>(m.arcs.size()));
  for (int v = 0; v < c.n_vertices(); ++v) CHECK(m.vertex_minimum[v] >= 0);
  for (int f = 0; f < c.n_faces(); ++f) CHECK(m.face_maximum[f] >= 0);
}

}  // namespace

TEST_CASE("an exact plateau gives a consistent complex") {
  const Square s = square(20, 0.0);
  Eigen::VectorXd f(s.grid.V.rows());
  for (int v = 0; v < f.size(); ++v) {
    const double x = s.grid.V(v, 0), y = s.grid.V(v, 1);
    f(v) = std::max(0.0, 0.5 - x * x - y * y);  // flat (exactly 0) outside a bump
  }
  const auto m = msc::morse_smale_complex(s.complex, f, {});
  check_invariants(s.complex, s.grid.V, m);
}

TEST_CASE("a monkey saddle is split into simple saddles") {
  const Square s = square(24, 0.1);
  Eigen::VectorXd f(s.grid.V.rows());
  for (int v = 0; v < f.size(); ++v) {
    const double x = s.grid.V(v, 0), y = s.grid.V(v, 1);
    f(v) = x * x * x - 3 * x * y * y + 0.5 * (x * x + y * y) * (x * x + y * y);
  }
  const auto m = msc::morse_smale_complex(s.complex, f, {0.0});
  check_invariants(s.complex, s.grid.V, m);
  for (std::size_t n = 0; n < m.nodes.size(); ++n) {
    if (m.nodes[n].type != msc::NodeType::Saddle) continue;
    int arcs = 0;
    for (const auto& a : m.arcs) arcs += a.saddle == static_cast<int>(n);
    CHECK((arcs == 4 || arcs == 3));  // 3 on the boundary, 4 inside: never more
  }
}

TEST_CASE("equal values at the two ends of an edge are ordered, not tied") {
  const Square s = square(12, 0.0);
  Eigen::VectorXd f = Eigen::VectorXd::Zero(s.grid.V.rows());
  const int a = s.grid.index(5, 6), b = s.grid.index(6, 6);
  f(a) = f(b) = -1.0;  // two equal minima joined by an edge
  check_invariants(s.complex, s.grid.V, msc::morse_smale_complex(s.complex, f, {0.0, true}));
  const auto m = msc::morse_smale_complex(s.complex, f, {0.0, false});  // the raw complex
  check_invariants(s.complex, s.grid.V, m);
  // Simulation of simplicity: the lower index wins, so exactly one of them is a minimum.
  int minima = 0;
  for (const auto& n : m.nodes)
    minima += n.type == msc::NodeType::Minimum && (n.cell == a || n.cell == b);
  CHECK(minima == 1);
}

TEST_CASE("the analytic QE sampled on examples/square gives 25 + 40 + 16 nodes and 64 quads") {
  const auto soup = mesh::read_polygon_soup(testing::example_mesh("square"));
  const auto clean = mesh::clean_mesh(soup, {}, "square.off");
  const int n = static_cast<int>(clean.V.rows());
  const auto topo = mesh::edge_topology(clean.F, n);
  std::vector<std::array<int, 2>> boundary;
  for (int e = 0; e < topo.E.rows(); ++e)
    if (topo.is_boundary(e)) boundary.push_back({topo.E(e, 0), topo.E(e, 1)});
  Eigen::MatrixXi edges(static_cast<Eigen::Index>(boundary.size()), 2);
  for (std::size_t k = 0; k < boundary.size(); ++k) edges.row(k) << boundary[k][0], boundary[k][1];
  std::vector<int> corners;
  for (int v = 0; v < n; ++v)
    if (std::abs(std::abs(clean.V(v, 0)) - 1) < 1e-12 &&
        std::abs(std::abs(clean.V(v, 1)) - 1) < 1e-12)
      corners.push_back(v);
  REQUIRE(corners.size() == 4);
  const auto complex = msc::mesh_complex(clean.F, n, edges, corners);
  for (int periods : {4, 6}) {
    const double k = periods * std::numbers::pi, amp = -1.0 / (k * k * std::cos(k));
    Eigen::VectorXd f(n);
    for (int v = 0; v < n; ++v)
      f(v) = amp * (std::cos(k * clean.V(v, 0)) + std::cos(k * clean.V(v, 1)));
    const auto m = msc::morse_smale_complex(complex, f, {});
    const auto metrics = msc::msc_metrics(complex, clean.V, m);
    INFO("n = " << periods);
    CHECK(metrics.n_minima == (periods + 1) * (periods + 1));
    CHECK(metrics.n_maxima == periods * periods);
    CHECK(metrics.n_saddles == 2 * periods * (periods + 1));
    CHECK(metrics.n_quad_cells == 4 * periods * periods);
    CHECK(metrics.n_cells == 4 * periods * periods);
    CHECK(metrics.n_irregular_interior_nodes == 0);
    check_invariants(complex, clean.V, m);
  }
}
