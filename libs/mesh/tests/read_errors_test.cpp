// Bad input files: each is rejected with one InvalidInput line naming the file (and the line, for
// ASCII formats), never a crash, hang or giant allocation. Includes the inputs on which CGAL 5.5's
// readers crash or misread (see src/read_polygon_soup.cpp).

#include <catch2/catch.hpp>

#include <limits>
#include <string>

#include "mesh_test_helpers.hpp"
#include "specquad/mesh/clean_mesh.hpp"
#include "specquad/mesh/mesh_io.hpp"
#include "specquad/testing/testing.hpp"

using namespace specquad;
using namespace specquad::mesh;
using specquad::mesh::test::expect_error;
using specquad::testing::ScratchDir;
using specquad::testing::write_text;

namespace {

/// Writes `text` to dir/name and expects read_polygon_soup to throw InvalidInput with `parts`.
std::string bad_file(const ScratchDir& dir, const std::string& name, const std::string& text,
                     std::initializer_list<std::string> parts) {
  const auto file = dir / name;
  test::write_bytes(file, text);
  return expect_error<InvalidInput>([&] { read_polygon_soup(file); }, parts);
}

const std::string kTriangleOff = "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n";

}  // namespace

TEST_CASE("read_polygon_soup rejects missing, empty and unknown files", "[mesh][read]") {
  ScratchDir dir("mesh-read-errors");
  expect_error<InvalidInput>([&] { read_polygon_soup(dir / "nothing.off"); },
                             {"nothing.off", "no such file"});
  bad_file(dir, "zero.off", "", {"zero.off", "empty file"});
  bad_file(dir, "blank.obj", " \n\t\r\n  ", {"blank.obj", "empty file"});
  bad_file(dir, "mesh.xyz", "1 2 3\n", {"mesh.xyz", "unknown mesh format '.xyz'", ".stl"});
  bad_file(dir, "noext", "1 2 3\n", {"noext", "unknown mesh format"});
  expect_error<InvalidInput>([&] { read_polygon_soup(dir.path()); }, {"is a directory"});
}

TEST_CASE("OFF parse errors name the line", "[mesh][read][off]") {
  ScratchDir dir("mesh-read-off");
  bad_file(dir, "coord.off", "OFF\n3 1 0\n0 0 0\n1.0 abc\n0 1 0\n3 0 1 2\n",
           {"coord.off:4: ", "vertex 1", "expected 3 coordinates, got \"1.0 abc\""});
  bad_file(dir, "header.off", "# comment\nMESH\n3 1 0\n", {"header.off:2: ", "OFF header"});
  bad_file(dir, "counts.off", "OFF\n3 1\n0 0 0\n", {"counts.off:2: ", "3 counts"});
  bad_file(dir, "short.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n",
           {"short.off:4: ", "announces 3 vertices", "ends after 2"});
  bad_file(dir, "nofaces.off", kTriangleOff, {"nofaces.off:5: ", "announces 1 faces"});
  bad_file(dir, "range.off", kTriangleOff + "3 0 1 3\n",
           {"range.off:6: ", "face 0 refers to vertex 3", "3 vertices"});
  bad_file(dir, "list.off", kTriangleOff + "4 0 1 2\n", {"list.off:6: ", "announces 4 vertices"});
  bad_file(dir, "binary.off", "OFF BINARY\n", {"binary.off:1: ", "binary OFF"});
  bad_file(dir, "nan.off", "OFF\n3 1 0\n0 0 nan\n1 0 0\n0 1 0\n3 0 1 2\n",
           {"nan.off:3: ", "vertex 0 has a non-finite coordinate (nan)"});
  bad_file(dir, "inf.off", "OFF\n3 1 0\n0 0 0\n-inf 0 0\n0 1 0\n3 0 1 2\n",
           {"inf.off:4: ", "vertex 1 has a non-finite coordinate (-inf)"});
  bad_file(dir, "overflow.off", "OFF\n3 1 0\n0 0 1e999\n1 0 0\n0 1 0\n3 0 1 2\n",
           {"overflow.off:3: ", "beyond the range of double"});
  bad_file(dir, "empty_mesh.off", "OFF\n0 0 0\n", {"empty_mesh.off", "no vertices"});
}

TEST_CASE("OFF inputs that crash or fool CGAL's reader are clean errors", "[mesh][read][off]") {
  // CGAL 5.5 resizes to these counts before reading: std::bad_alloc / std::length_error or
  // gigabytes of zeros. Here they must fail fast with a line number.
  ScratchDir dir("mesh-read-off-weird");
  bad_file(dir, "negidx.off", kTriangleOff + "3 0 -1 2\n", {"negidx.off:6: ", "vertex -1"});
  bad_file(dir, "hugeidx.off", kTriangleOff + "3 0 99999999999 2\n",
           {"hugeidx.off:6: ", "vertex 99999999999"});
  bad_file(dir, "fracidx.off", kTriangleOff + "3 0 1.5 2\n",
           {"fracidx.off:6: ", "integer vertex index", "\"1.5\""});
  bad_file(dir, "negk.off", kTriangleOff + "-3 0 1 2\n", {"negk.off:6: ", "vertex count"});
  bad_file(dir, "hugek.off", kTriangleOff + "1e10 0 1 2\n", {"hugek.off:6: ", "vertex count"});
  bad_file(dir, "bigk.off", kTriangleOff + "2000000000 0 1 2\n",
           {"bigk.off:6: ", "announces 2000000000 vertices but lists 3"});
  bad_file(dir, "hugenv.off", "OFF\n2000000000 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n",
           {"hugenv.off:6: ", "announces 2000000000 vertices"});
  bad_file(dir, "toonv.off", "OFF\n99999999999 1 0\n0 0 0\n", {"toonv.off:2: ", "too large"});
  bad_file(dir, "negnv.off", "OFF\n-5 1 0\n0 0 0\n", {"negnv.off:2: ", "vertex count \"-5\""});
  bad_file(dir, "hugenf.off", "OFF\n3 2000000000 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n",
           {"hugenf.off:6: ", "announces 2000000000 faces", "ends after 1"});
}

TEST_CASE("OBJ parse errors name the line", "[mesh][read][obj]") {
  ScratchDir dir("mesh-read-obj");
  const std::string v3 = "v 0 0 0\nv 1 0 0\nv 0 1 0\n";
  bad_file(dir, "coord.obj", "v 0 0 0\nv 1.0 abc 0\n", {"coord.obj:2: ", "expected 3 coordinates"});
  bad_file(dir, "few.obj", "v 0 0\n", {"few.obj:1: ", "expected 3 coordinates"});
  bad_file(dir, "nan.obj", "# x\nv 0 0 NaN\n", {"nan.obj:2: ", "non-finite coordinate (NaN)"});
  // CGAL silently drops the unparsable index and returns a 2-vertex face.
  bad_file(dir, "abc.obj", v3 + "f 1 2 abc\n", {"abc.obj:4: ", "expected a vertex index", "abc"});
  bad_file(dir, "zero.obj", v3 + "f 0 1 2\n", {"zero.obj:4: ", "index 0 is invalid"});
  // CGAL accepts an index equal to the vertex count.
  bad_file(dir, "range.obj", v3 + "f 1 2 4\n",
           {"range.obj:4: ", "face 0 refers to vertex 4", "3 vertices"});
  bad_file(dir, "forward.obj", "v 0 0 0\nf 1 2 3\nv 1 0 0\nf 1 2 9\nv 0 1 0\n",
           {"forward.obj:4: ", "face 1 refers to vertex 9"});
  bad_file(dir, "rel.obj", v3 + "f -1 -2 -4\n", {"rel.obj:4: ", "relative vertex index -4"});
  bad_file(dir, "big.obj", v3 + "f 1 2 99999999999\n", {"big.obj:4: ", "too large"});
  bad_file(dir, "stmt.obj", v3 + "frobnicate 1\n", {"stmt.obj:4: ", "unknown OBJ statement"});
  bad_file(dir, "nofaces.obj", v3, {"nofaces.obj", "no faces"});
  bad_file(dir, "novertices.obj", "# nothing\ng group\n", {"novertices.obj", "no vertices"});
}

TEST_CASE("PLY inputs that crash or hang CGAL's reader are clean errors", "[mesh][read][ply]") {
  ScratchDir dir("mesh-read-ply");
  const std::string head = "ply\nformat ascii 1.0\nelement vertex 3\n";
  const std::string xyz = "property float x\nproperty float y\nproperty float z\n";
  const std::string face = "element face 1\nproperty list uchar int vertex_indices\nend_header\n";
  const std::string data = "0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n";
  // CGAL dereferences a null pointer on integer coordinates.
  bad_file(dir, "intx.ply",
           head + "property int x\nproperty float y\nproperty float z\n" + face + data,
           {"intx.ply:3: ", "float or double property 'x'"});
  bad_file(dir, "noz.ply", head + "property float x\nproperty float y\n" + face + data,
           {"noz.ply:3: ", "property 'z'"});
  // CGAL loops 2^64 times over an element without properties.
  bad_file(dir, "hang.ply",
           "ply\nformat ascii 1.0\nelement junk 18446744073709551615\n" + head.substr(21) + xyz +
               face + data,
           {"hang.ply", "expected \"element <name> <count>\""});
  bad_file(
      dir, "noprops.ply",
      "ply\nformat ascii 1.0\nelement junk 1000000000000\n" + head.substr(21) + xyz + face + data,
      {"noprops.ply:3: ", "no properties"});
  // CGAL resizes the index list to the claimed count: std::bad_alloc.
  bad_file(dir, "hugelist.ply",
           head + xyz + "element face 1\nproperty list uint int vertex_indices\nend_header\n" +
               "0 0 0\n1 0 0\n0 1 0\n4000000000 0 1 2\n",
           {"hugelist.ply:", "the file ends inside face 0"});
  std::string binary = "ply\nformat binary_little_endian 1.0\nelement vertex 3\n" + xyz +
                       "element face 1\nproperty list uint int vertex_indices\nend_header\n";
  for (float c : {0.f, 0.f, 0.f, 1.f, 0.f, 0.f, 0.f, 1.f, 0.f}) test::put_le(binary, c);
  test::put_le<std::uint32_t>(binary, 4000000000u);
  for (int i : {0, 1, 2}) test::put_le<std::int32_t>(binary, i);
  bad_file(dir, "hugelist_bin.ply", binary,
           {"hugelist_bin.ply", "binary PLY", "claims 4000000000"});
  bad_file(dir, "truncated.ply", binary.substr(0, binary.size() - 20),
           {"truncated.ply", "ends inside"});
  bad_file(dir, "uchar300.ply", head + xyz + face + "0 0 0\n1 0 0\n0 1 0\n300 0 1 2\n",
           {"uchar300.ply:13: ", "0..255", "\"300\""});
  bad_file(dir, "nan.ply", head + xyz + face + "0 0 0\n1 nan 0\n0 1 0\n3 0 1 2\n",
           {"nan.ply:11: ", "vertex 1, property 'y'", "non-finite"});
  bad_file(dir, "short.ply", head + xyz + face + "0 0 0\n1 0 0\n0 1 0\n3 0 1\n",
           {"short.ply:13: ", "ends inside face 0"});
  bad_file(dir, "int64.ply", head + "property int64 w\n" + xyz + face + data,
           {"int64.ply:4: ", "unknown PLY property type \"int64\""});
  bad_file(dir, "early.ply", "ply\nformat ascii 1.0\nproperty float x\n",
           {"early.ply:3: ", "before any element"});
  bad_file(dir, "noend.ply", head + xyz, {"noend.ply", "end_header"});
  bad_file(dir, "format.ply", "ply\nformat text 1.0\n", {"format.ply:2: ", "unknown PLY format"});
  bad_file(dir, "notply.ply", "PLY?\n", {"notply.ply:1: ", "\"ply\""});
  bad_file(
      dir, "shortidx.ply",
      head + xyz + "element face 1\nproperty list uchar short vertex_indices\nend_header\n" + data,
      {"shortidx.ply:7: ", "list of int or uint"});
  bad_file(dir, "colour.ply",
           head + xyz +
               "property uchar red\nproperty uchar g\nproperty float green\nproperty uchar blue\n" +
               face + "0 0 0 1 2 0.5 3\n1 0 0 1 2 0.5 3\n0 1 0 1 2 0.5 3\n3 0 1 2\n",
           {"colour.ply:3: ", "colour property 'green'"});
}

TEST_CASE("PLY indices out of range pass the reader and fail in clean_mesh", "[mesh][read][ply]") {
  ScratchDir dir("mesh-read-ply-range");
  const auto file = dir / "range.ply";
  write_text(file,
             "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
             "property float z\nelement face 2\nproperty list uchar int vertex_indices\n"
             "end_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n3 0 -1 7\n");
  const PolygonSoup s = read_polygon_soup(file);
  REQUIRE(s.polygons.size() == 2);
  CHECK(s.polygons[1] == std::vector<std::int64_t>{0, -1, 7});
  expect_error<InvalidInput>([&] { clean_mesh(s, {}, file.string()); },
                             {"range.ply: face 1 refers to vertex -1", "only 3 vertices"});
}

TEST_CASE("STL parse errors", "[mesh][read][stl]") {
  ScratchDir dir("mesh-read-stl");
  const std::string facet3 =
      "facet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 0 1 "
      "0\nendloop\nendfacet\n";
  // CGAL re-reads a failed ASCII file as binary and returns garbage coordinates.
  bad_file(dir, "quad.stl",
           "solid q\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 0 1 0\n"
           "vertex 1 1 0\nendloop\nendfacet\nendsolid q\n",
           {"quad.stl:7: ", "more than 3 vertices"});
  bad_file(dir, "nan_ascii.stl",
           "solid q\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 nan 0\n",
           {"nan_ascii.stl:5: ", "facet 0 has a non-finite coordinate (nan)"});
  bad_file(dir, "noend.stl", "solid q\n" + facet3, {"noend.stl:", "endsolid"});
  bad_file(dir, "word.stl", "solid q\n" + facet3 + "banana\nendsolid\n",
           {"word.stl:9: ", "banana"});
  // NaN breaks the ordering of CGAL's std::map of points (undefined behaviour).
  const float nan = std::numeric_limits<float>::quiet_NaN();
  bad_file(dir, "nan.stl",
           test::binary_stl({{0, 0, 0, 1, 0, 0, 0, 1, 0}, {1, 0, 0, 1, 1, nan, 0, 1, 0}}),
           {"nan.stl", "facet 1 has a non-finite coordinate (nan)"});
  const std::string two =
      test::binary_stl({{0, 0, 0, 1, 0, 0, 0, 1, 0}, {1, 0, 0, 1, 1, 0, 0, 1, 0}});
  bad_file(dir, "truncated.stl", two.substr(0, two.size() - 1),
           {"truncated.stl", "neither ASCII STL"});
  bad_file(dir, "none.stl", test::binary_stl({}), {"none.stl", "no faces"});
}
