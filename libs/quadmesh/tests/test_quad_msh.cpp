// MSH 4.1 export: physical names, entities with their bounding boxes, node classification,
// element blocks.

#include <catch2/catch.hpp>

#include "msh_reader.hpp"
#include "specquad/quadmesh/quad_export.hpp"

using namespace specquad;
using namespace specquad::quadmesh::test;

namespace {
using Names = std::map<std::tuple<int, int>, std::string>;
using Strings = std::vector<std::string>;
}  // namespace

TEST_CASE("msh of a grid: format, physical names, entities", "[quadmesh][export]") {
  const Msh msh = read_msh(quadmesh::quad_msh(grid_with_feature()));
  CHECK(msh.sections.at("$MeshFormat") == Strings{"4.1 0 8"});
  CHECK(msh.physical_names == Names{{{0, 1}, "corners"},
                                    {{1, 1}, "boundary_0"},
                                    {{1, 2}, "boundary_1"},
                                    {{1, 3}, "boundary_2"},
                                    {{1, 4}, "boundary_3"},
                                    {{1, 5}, "feature_4"},
                                    {{2, 1}, "surface"}});
  const Strings& entities = msh.sections.at("$Entities");
  REQUIRE(entities.size() == 1 + 4 + 5 + 1);
  CHECK(entities[0] == "4 5 1 0");
  CHECK(entities[1] == "1 0 0 0 1 1");                                    // corner vertex 0
  CHECK(entities[2] == "2 1 0 0 1 1");                                    // corner vertex 3
  CHECK(entities[4] == "4 1 1.3999999999999999 0.002 1 1");               // corner vertex 11
  CHECK(entities[6] == "2 1 0 0 1 1.3999999999999999 0.002 1 2 2 2 -4");  // right side
  CHECK(entities[7] == "3 0 1.3999999999999999 0 1 1.3999999999999999 0.002 1 3 2 4 -3");  // top
  CHECK(entities[9] ==
        "5 0.33333333333333331 0 0 0.33333333333333331 1.3999999999999999 "
        "0.00066666666666666664 1 5 0");  // the feature: no corners
  CHECK(entities[10] == "1 0 0 0 1 1.3999999999999999 0.002 1 1 4 1 2 3 4");
}

TEST_CASE("msh of a grid: every node once, on the entity it lies on", "[quadmesh][export]") {
  const quadmesh::QuadMesh m = grid_with_feature();
  const Msh msh = read_msh(quadmesh::quad_msh(m));
  CHECK(words_of(msh.sections.at("$Nodes")[0]) == Strings{"10", "12", "1", "12"});
  REQUIRE(msh.nodes.size() == 12);
  for (const auto& [tag, times] : msh.node_listings) CHECK(times == 1);
  for (const auto& [tag, node] : msh.nodes) {
    CHECK(node.x == m.V(tag - 1, 0));
    CHECK(node.y == m.V(tag - 1, 1));
    CHECK(node.z == m.V(tag - 1, 2));
  }
  const auto on = [&](long tag) {
    return std::pair(msh.nodes.at(tag).dim, msh.nodes.at(tag).entity);
  };
  CHECK(on(1) == std::pair(0, 1));  // corners
  CHECK(on(12) == std::pair(0, 4));
  CHECK(on(9) == std::pair(0, 3));
  CHECK(on(2) == std::pair(1, 1));  // bottom and feature: the lower curve id
  CHECK(on(6) == std::pair(1, 5));  // feature only
  CHECK(on(8) == std::pair(1, 2));  // right side
  CHECK(on(7) == std::pair(2, 1));  // interior
}

TEST_CASE("msh of a grid: quads, curve lines and corner points", "[quadmesh][export]") {
  const Msh msh = read_msh(quadmesh::quad_msh(grid_with_feature()));
  CHECK(words_of(msh.sections.at("$Elements")[0]) == Strings{"10", "22", "1", "22"});
  CHECK(count_type(msh, 3) == 6);
  CHECK(count_type(msh, 1) == 12);
  CHECK(count_type(msh, 15) == 4);
  const MshElement& first = msh.elements.front();
  CHECK((first.dim == 2 && first.entity == 1 && first.tag == 1));
  CHECK(first.nodes == std::vector<long>{1, 2, 6, 5});
  std::vector<std::vector<long>> feature;
  for (const auto& e : msh.elements)
    if (e.dim == 1 && e.entity == 5) feature.push_back(e.nodes);
  CHECK(feature == std::vector<std::vector<long>>{{2, 6}, {6, 10}});
  const MshElement& last = msh.elements.back();
  CHECK((last.dim == 0 && last.entity == 4 && last.type == 15 && last.tag == 22));
  CHECK(last.nodes == std::vector<long>{12});
}

TEST_CASE("msh without curves or corners: only the surface", "[quadmesh][export]") {
  const std::string text = quadmesh::quad_msh(grid_without_curves());
  const Msh msh = read_msh(text);
  CHECK(msh.physical_names == Names{{{2, 1}, "surface"}});
  CHECK(msh.sections.at("$Entities")[0] == "0 0 1 0");
  CHECK(msh.nodes.size() == 12);
  CHECK(msh.elements.size() == 6);
  CHECK(quadmesh::quad_msh(grid_without_curves()) == text);
}

TEST_CASE("every exporter writes an empty mesh", "[quadmesh][export]") {
  quadmesh::QuadMesh m;
  m.V.resize(0, 3);
  m.Q.resize(0, 4);
  const Msh msh = read_msh(quadmesh::quad_msh(m));
  CHECK(msh.sections.at("$Nodes") == Strings{"0 0 0 0"});
  CHECK(msh.sections.at("$Elements") == Strings{"0 0 0 0"});
  CHECK(msh.sections.at("$Entities") == Strings{"0 0 1 0", "1 0 0 0 0 0 0 1 1 0"});
  CHECK(quadmesh::quad_obj(m) == "# specquad quad mesh: 0 vertices, 0 quads\n");
  CHECK_THAT(quadmesh::quad_ply(m), Catch::Contains("element face 0\n"));
  CHECK_THAT(quadmesh::quad_vtu(m), Catch::Contains("NumberOfPoints=\"0\" NumberOfCells=\"0\""));
  CHECK(quadmesh::quad_inp(m) == "*HEADING\nspecquad quad mesh: 0 vertices, 0 quads\n");
}
