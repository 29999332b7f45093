// VTU output: counts, connectivity, offsets, cell types and data arrays of small meshes.

#include <catch2/catch.hpp>

#include <cstdlib>
#include <fstream>
#include <sstream>

#include "specquad/store/vtu.hpp"
#include "specquad/testing/testing.hpp"

using namespace specquad;
using namespace specquad::store;

namespace {

std::string read_text(const std::filesystem::path& file) {
  std::ifstream in(file);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

/// The whitespace-separated values of the DataArray whose opening tag contains `tag_part`.
std::vector<std::string> array_values(const std::string& xml, const std::string& tag_part) {
  const std::size_t tag = xml.find(tag_part);
  if (tag == std::string::npos) return {"<no such array>"};
  const std::size_t begin = xml.find('>', tag) + 1;
  const std::size_t end = xml.find("</DataArray>", begin);
  std::istringstream in(xml.substr(begin, end - begin));
  std::vector<std::string> values;
  for (std::string v; in >> v;) values.push_back(v);
  return values;
}

using Strings = std::vector<std::string>;

bool well_formed_xml(const std::filesystem::path& file) {
  const std::string cmd =
      "python3 -c 'import sys, xml.etree.ElementTree as E; E.parse(sys.argv[1])' '" +
      file.string() + "'";
  return std::system(cmd.c_str()) == 0;
}

}  // namespace

TEST_CASE("vtu of two triangles with point and cell fields", "[vtu]") {
  testing::ScratchDir dir("vtu");
  Eigen::MatrixXd V(4, 3);
  V << 0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0.5;
  Eigen::MatrixXi F(2, 3);
  F << 0, 1, 2, 0, 2, 3;
  const std::vector<VtuField> point_fields = {
      {"r", vector_to_npy(std::vector<double>{1, 2, 3, 4.25})},
      {"frame", make_npy<float>(std::vector<float>(12, 0.5f).data(), {4, 3})}};
  const std::vector<VtuField> cell_fields = {
      {"patch", vector_to_npy(std::vector<std::int32_t>{7, -8})},
      {"flag <&\">", vector_to_npy(std::vector<std::uint8_t>{0, 255})}};
  write_vtu(dir / "m.vtu", V, F, point_fields, cell_fields);
  const std::string xml = read_text(dir / "m.vtu");

  CHECK_THAT(xml, Catch::Contains("<VTKFile type=\"UnstructuredGrid\""));
  CHECK_THAT(xml, Catch::Contains("NumberOfPoints=\"4\" NumberOfCells=\"2\""));
  CHECK(array_values(xml, "Name=\"connectivity\"") == Strings{"0", "1", "2", "0", "2", "3"});
  CHECK(array_values(xml, "Name=\"offsets\"") == Strings{"3", "6"});
  CHECK(array_values(xml, "Name=\"types\"") == Strings{"5", "5"});
  CHECK(array_values(xml, "Name=\"r\"") == Strings{"1", "2", "3", "4.25"});
  CHECK_THAT(xml, Catch::Contains("type=\"Float32\" Name=\"frame\" NumberOfComponents=\"3\""));
  CHECK(array_values(xml, "Name=\"frame\"").size() == 12);
  CHECK_THAT(xml, Catch::Contains("type=\"Int32\" Name=\"patch\""));
  CHECK(array_values(xml, "Name=\"patch\"") == Strings{"7", "-8"});
  CHECK_THAT(xml, Catch::Contains("type=\"UInt8\" Name=\"flag &lt;&amp;&quot;&gt;\""));
  CHECK(array_values(xml, "Name=\"flag") == Strings{"0", "255"});
  const auto points = array_values(xml.substr(xml.find("<Points>")), "<DataArray");
  REQUIRE(points.size() == 12);
  CHECK(points[11] == "0.5");
  CHECK(xml.find("<PointData>") < xml.find("<CellData>"));
  CHECK(well_formed_xml(dir / "m.vtu"));
}

TEST_CASE("vtu of quads and of lines uses VTK_QUAD and VTK_LINE", "[vtu]") {
  testing::ScratchDir dir("vtu-quad");
  Eigen::MatrixXd V(4, 2);  // 2D points get z = 0
  V << 0, 0, 1, 0, 1, 1, 0, 1;
  Eigen::MatrixXi Q(1, 4);
  Q << 0, 1, 2, 3;
  write_vtu(dir / "q.vtu", V, Q, {}, {});
  const std::string q = read_text(dir / "q.vtu");
  CHECK(array_values(q, "Name=\"offsets\"") == Strings{"4"});
  CHECK(array_values(q, "Name=\"types\"") == Strings{"9"});
  CHECK(array_values(q.substr(q.find("<Points>")), "<DataArray")[2] == "0");
  Eigen::MatrixXi E(2, 2);
  E << 0, 1, 1, 2;
  write_vtu(dir / "e.vtu", V, E, {}, {});
  const std::string e = read_text(dir / "e.vtu");
  CHECK(array_values(e, "Name=\"offsets\"") == Strings{"2", "4"});
  CHECK(array_values(e, "Name=\"types\"") == Strings{"3", "3"});
  CHECK(well_formed_xml(dir / "e.vtu"));
}

TEST_CASE("vtu rejects fields of the wrong length and bad faces", "[vtu]") {
  testing::ScratchDir dir("vtu-bad");
  Eigen::MatrixXd V = Eigen::MatrixXd::Zero(3, 3);
  Eigen::MatrixXi F(1, 3);
  F << 0, 1, 2;
  const VtuField three{"r", vector_to_npy(std::vector<double>{1, 2, 3})};
  CHECK_NOTHROW(write_vtu(dir / "ok.vtu", V, F, {three}, {}));
  CHECK_THROWS_WITH(write_vtu(dir / "a.vtu", V, F, {}, {three}),
                    Catch::Contains("cell field 'r' has 3 rows, expected 1"));
  Eigen::MatrixXi bad(1, 3);
  bad << 0, 1, 3;
  CHECK_THROWS_WITH(write_vtu(dir / "b.vtu", V, bad, {}, {}), Catch::Contains("face 0"));
  Eigen::MatrixXi five(1, 5);
  five << 0, 1, 2, 0, 1;
  CHECK_THROWS_AS(write_vtu(dir / "c.vtu", V, five, {}, {}), InvalidInput);
}

TEST_CASE("vtu_text is the bytes write_vtu writes", "[vtu]") {
  testing::ScratchDir dir("vtu-text");
  Eigen::MatrixXd V(3, 3);
  V << 0, 0, 0, 0.1, 0, 0, 0, 1, 1e-300;
  Eigen::MatrixXi F(1, 3);
  F << 0, 1, 2;
  const std::vector<VtuField> cells = {{"id", vector_to_npy(std::vector<std::int32_t>{3})}};
  write_vtu(dir / "t.vtu", V, F, {}, cells);
  const std::string text = vtu_text(V, F, {}, cells);
  CHECK(text == read_text(dir / "t.vtu"));
  CHECK(text == vtu_text(V, F, {}, cells));
}
