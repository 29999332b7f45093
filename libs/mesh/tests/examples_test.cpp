// Known answers on the project's example models (examples/*/SOURCE.md).

#include <catch2/catch.hpp>

#include <string>

#include "specquad/mesh/clean_mesh.hpp"
#include "specquad/mesh/edge_topology.hpp"
#include "specquad/mesh/mesh_io.hpp"
#include "specquad/testing/testing.hpp"

using namespace specquad;
using namespace specquad::mesh;
using specquad::testing::example_mesh;

namespace {

struct Loaded {
  PolygonSoup soup;
  CleanMesh mesh;
  EdgeTopology topo;
  std::vector<std::vector<int>> loops;
};

Loaded load(const std::string& model, bool repair = false) {
  Loaded l;
  l.soup = read_polygon_soup(example_mesh(model));
  CleanMeshOptions o;
  o.repair = repair;
  l.mesh = clean_mesh(l.soup, o, model);
  l.topo = edge_topology(l.mesh.F, static_cast<int>(l.mesh.V.rows()));
  l.loops = boundary_loops(l.mesh.F, l.topo);
  return l;
}

int euler(const Loaded& l) {
  return euler_characteristic(l.mesh.F, static_cast<int>(l.mesh.V.rows()));
}

}  // namespace

TEST_CASE("bunny: 35947 vertices, 1113 unreferenced, 5 boundary loops", "[mesh][examples]") {
  const Loaded l = load("bunny");
  CHECK(l.soup.points.size() == 35947);
  CHECK(l.soup.polygons.size() == 69451);
  CHECK(l.mesh.report.input_vertices == 35947);
  CHECK(l.mesh.report.dropped_unreferenced_vertices == 1113);
  REQUIRE(l.mesh.report.warnings.size() == 1);
  CHECK(l.mesh.report.warnings[0] == "dropped 1113 unreferenced vertices");
  CHECK(l.mesh.V.rows() == 35947 - 1113);
  CHECK(l.mesh.F.rows() == 69451);
  CHECK(l.loops.size() == 5);
  // The maps are inverse to each other.
  for (int v = 0; v < l.mesh.V.rows(); ++v)
    CHECK(l.mesh.vertex_of_input(l.mesh.input_vertex(v)) == v);
}

TEST_CASE("fandisk is closed (Euler 2), square is a disc, beetle has 11 loops",
          "[mesh][examples]") {
  const Loaded fandisk = load("fandisk");
  CHECK(fandisk.loops.empty());
  CHECK(euler(fandisk) == 2);
  const Loaded square = load("square");
  CHECK(square.loops.size() == 1);
  CHECK(euler(square) == 1);
  const Loaded beetle = load("beetle");
  CHECK(beetle.mesh.V.rows() == 19887);
  CHECK(beetle.mesh.F.rows() == 38656);
  CHECK(beetle.loops.size() == 11);
  CHECK(euler(beetle) == -9);
  CHECK(beetle.mesh.report.warnings.empty());
  // Its coincident boundary vertices stay apart by default.
  CHECK(beetle.mesh.V.row(14) == beetle.mesh.V.row(386));
  CHECK(beetle.mesh.V.row(40) == beetle.mesh.V.row(387));
}

TEST_CASE("beetle with repair keeps its touching boundary loops apart",
          "[mesh][examples][repair]") {
  const Loaded beetle = load("beetle", true);
  CHECK(beetle.mesh.report.merged_coincident_vertices == 0);
  CHECK(beetle.mesh.V.rows() == 19887);
  CHECK(beetle.loops.size() == 11);
  CHECK(beetle.mesh.report.warnings ==
        std::vector<std::string>{
            "kept coincident vertices 14 and 386 apart: merging them would create a "
            "non-manifold vertex",
            "kept coincident vertices 40 and 387 apart: merging them would create a "
            "non-manifold vertex"});
}

TEST_CASE("every example reads and cleans without repair", "[mesh][examples]") {
  for (const char* model : {"beetle", "block", "bunny", "fandisk", "square", "star"}) {
    INFO(model);
    const Loaded l = load(model);
    CHECK(l.mesh.F.rows() == static_cast<Eigen::Index>(l.soup.polygons.size()));
    CHECK(l.mesh.report.flipped_faces == 0);
    CHECK(l.mesh.report.dropped_degenerate_faces == 0);
  }
}
