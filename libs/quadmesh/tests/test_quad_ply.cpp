// PLY export: header, counts, 0-based face lists.

#include <catch2/catch.hpp>

#include <cstdlib>

#include "grid_mesh.hpp"
#include "specquad/quadmesh/quad_export.hpp"

using namespace specquad;
using namespace specquad::quadmesh::test;

TEST_CASE("ply of a grid: header, vertex and face elements", "[quadmesh][export]") {
  const quadmesh::QuadMesh m = grid_mesh();
  const auto lines = lines_of(quadmesh::quad_ply(m));
  const std::vector<std::string> header = {"ply",
                                           "format ascii 1.0",
                                           "comment specquad quad mesh",
                                           "element vertex 12",
                                           "property double x",
                                           "property double y",
                                           "property double z",
                                           "element face 6",
                                           "property list uchar int vertex_indices",
                                           "end_header"};
  REQUIRE(lines.size() == header.size() + 12 + 6);
  CHECK(std::vector<std::string>(lines.begin(), lines.begin() + 10) == header);
  const auto last_vertex = words_of(lines[10 + 11]);
  REQUIRE(last_vertex.size() == 3);
  CHECK(std::strtod(last_vertex[2].c_str(), nullptr) == m.V(11, 2));
  CHECK(lines[22] == "4 0 1 5 4");
  CHECK(lines[27] == "4 6 7 11 10");
}
