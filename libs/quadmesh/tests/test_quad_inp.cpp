// Abaqus .inp export: nodes, S4 elements, curve node and element sets, corners, 16 ids a line.

#include <catch2/catch.hpp>

#include <algorithm>

#include "grid_mesh.hpp"
#include "specquad/quadmesh/quad_export.hpp"

using namespace specquad;
using namespace specquad::quadmesh::test;

namespace {

using Strings = std::vector<std::string>;

/// The data lines after the keyword line `keyword` (up to the next keyword line).
Strings block_after(const Strings& lines, const std::string& keyword) {
  auto it = std::find(lines.begin(), lines.end(), keyword);
  if (it == lines.end()) return {"<no " + keyword + ">"};
  Strings block;
  for (++it; it != lines.end() && (*it).rfind('*', 0) != 0; ++it) block.push_back(*it);
  return block;
}

/// The ids of a set's data lines.
std::vector<int> set_ids(const Strings& block) {
  std::vector<int> ids;
  for (const std::string& line : block)
    for (std::string w : words_of(line)) ids.push_back(std::stoi(w));
  return ids;
}

}  // namespace

TEST_CASE("inp of a grid: heading, nodes, S4 shells", "[quadmesh][export]") {
  const Strings lines = lines_of(quadmesh::quad_inp(grid_mesh()));
  CHECK(lines[0] == "*HEADING");
  CHECK(lines[1] == "specquad quad mesh: 12 vertices, 6 quads");
  const Strings nodes = block_after(lines, "*NODE");
  REQUIRE(nodes.size() == 12);
  CHECK(nodes[0] == "1, 0, 0, 0");
  CHECK(nodes[1] == "2, 0.33333333333333331, 0, 0");
  const Strings shells = block_after(lines, "*ELEMENT, TYPE=S4, ELSET=SURFACE");
  REQUIRE(shells.size() == 6);
  CHECK(shells[0] == "1, 1, 2, 6, 5");
  CHECK(shells[5] == "6, 7, 8, 12, 11");
}

TEST_CASE("inp of a grid: node and element sets per curve and the corners", "[quadmesh][export]") {
  const Strings lines = lines_of(quadmesh::quad_inp(grid_with_feature()));
  CHECK(set_ids(block_after(lines, "*NSET, NSET=BOUNDARY_0")) == std::vector<int>{1, 2, 3, 4});
  CHECK(set_ids(block_after(lines, "*ELSET, ELSET=BOUNDARY_0_ELEMENTS")) ==
        std::vector<int>{1, 2, 3});
  CHECK(set_ids(block_after(lines, "*NSET, NSET=BOUNDARY_1")) == std::vector<int>{4, 8, 12});
  CHECK(set_ids(block_after(lines, "*ELSET, ELSET=BOUNDARY_1_ELEMENTS")) == std::vector<int>{3, 6});
  CHECK(set_ids(block_after(lines, "*NSET, NSET=FEATURE_4")) == std::vector<int>{2, 6, 10});
  CHECK(set_ids(block_after(lines, "*ELSET, ELSET=FEATURE_4_ELEMENTS")) ==
        std::vector<int>{1, 2, 4, 5});
  CHECK(set_ids(block_after(lines, "*NSET, NSET=CORNERS")) == std::vector<int>{1, 4, 9, 12});
  CHECK(lines.back() == "1, 4, 9, 12");
}

TEST_CASE("inp set data lines hold at most 16 ids", "[quadmesh][export]") {
  const Strings lines = lines_of(quadmesh::quad_inp(grid_mesh(20, 1)));
  const Strings bottom = block_after(lines, "*NSET, NSET=BOUNDARY_0");
  REQUIRE(bottom.size() == 2);
  CHECK(words_of(bottom[0]).size() == 16);
  CHECK(words_of(bottom[0]).back() == "16");
  CHECK(bottom[0].rfind("1, 2, 3,", 0) == 0);
  CHECK(bottom[1] == "17, 18, 19, 20, 21");
}

TEST_CASE("inp without curves or corners has no sets", "[quadmesh][export]") {
  const std::string inp = quadmesh::quad_inp(grid_without_curves());
  CHECK_THAT(inp, !Catch::Contains("*NSET") && !Catch::Contains("ELSET=BOUNDARY"));
  CHECK(lines_of(inp).size() == 2 + 13 + 7);
}
