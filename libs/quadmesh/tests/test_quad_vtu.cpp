// VTU export: quad cells and the curve and corner point arrays.

#include <catch2/catch.hpp>

#include "grid_mesh.hpp"
#include "specquad/quadmesh/quad_export.hpp"

using namespace specquad;
using namespace specquad::quadmesh::test;

namespace {

/// The words of the DataArray whose opening tag contains `tag_part`.
std::vector<std::string> array_values(const std::string& xml, const std::string& tag_part) {
  const std::size_t tag = xml.find(tag_part);
  if (tag == std::string::npos) return {"<no such array>"};
  const std::size_t begin = xml.find('>', tag) + 1;
  return words_of(xml.substr(begin, xml.find("</DataArray>", begin) - begin));
}

using Strings = std::vector<std::string>;

}  // namespace

TEST_CASE("vtu of a grid: VTK_QUAD cells, curve and corner point data", "[quadmesh][export]") {
  const std::string xml = quadmesh::quad_vtu(grid_mesh());
  CHECK_THAT(xml, Catch::Contains("NumberOfPoints=\"12\" NumberOfCells=\"6\""));
  CHECK(array_values(xml, "Name=\"types\"") == Strings(6, "9"));
  CHECK(array_values(xml, "Name=\"connectivity\"").size() == 24);
  CHECK_THAT(xml, Catch::Contains("type=\"Int32\" Name=\"curve\""));
  CHECK(array_values(xml, "Name=\"curve\"") ==
        Strings{"0", "0", "0", "1", "3", "-1", "-1", "1", "3", "2", "2", "2"});
  CHECK_THAT(xml, Catch::Contains("type=\"UInt8\" Name=\"corner\""));
  CHECK(array_values(xml, "Name=\"corner\"") ==
        Strings{"1", "0", "0", "1", "0", "0", "0", "0", "1", "0", "0", "1"});
  CHECK(xml.find("Name=\"curve\"") < xml.find("</PointData>"));
}

TEST_CASE("vtu of a mesh without curves or quads", "[quadmesh][export]") {
  quadmesh::QuadMesh m = grid_without_curves();
  CHECK(array_values(quadmesh::quad_vtu(m), "Name=\"corner\"") == Strings(12, "0"));
  m.Q.resize(0, 0);
  CHECK_THAT(quadmesh::quad_vtu(m), Catch::Contains("NumberOfCells=\"0\""));
}
