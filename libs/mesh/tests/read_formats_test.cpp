// Every supported format reads into the expected soup; write_mesh -> read_polygon_soup is exact.

#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>
#include <string>

#include "mesh_test_helpers.hpp"
#include "specquad/mesh/clean_mesh.hpp"
#include "specquad/mesh/edge_topology.hpp"
#include "specquad/mesh/mesh_io.hpp"
#include "specquad/testing/testing.hpp"

using namespace specquad;
using namespace specquad::mesh;
using specquad::testing::ScratchDir;
using specquad::testing::write_text;

namespace {

/// The unit square as two triangles: 4 points, faces (0 1 2) and (0 2 3).
void check_unit_square(const PolygonSoup& s) {
  REQUIRE(s.points.size() == 4);
  REQUIRE(s.polygons.size() == 2);
  CHECK(s.points[2] == Eigen::Vector3d(1, 1, 0));
  CHECK(s.polygons[0] == std::vector<std::int64_t>{0, 1, 2});
  CHECK(s.polygons[1] == std::vector<std::int64_t>{0, 2, 3});
}

const char* kSquarePlyHeader =
    "element vertex 4\nproperty float x\nproperty float y\nproperty float z\n"
    "element face 2\nproperty list uchar int vertex_indices\nend_header\n";

std::string binary_square_ply(bool big_endian) {
  std::string s = std::string("ply\nformat ") +
                  (big_endian ? "binary_big_endian" : "binary_little_endian") + " 1.0\n" +
                  "comment written by a test\n" + kSquarePlyHeader;
  auto f32 = [&](float x) { big_endian ? test::put_be(s, x) : test::put_le(s, x); };
  auto i32 = [&](std::int32_t x) { big_endian ? test::put_be(s, x) : test::put_le(s, x); };
  for (float c : {0.f, 0.f, 0.f, 1.f, 0.f, 0.f, 1.f, 1.f, 0.f, 0.f, 1.f, 0.f}) f32(c);
  for (int f = 0; f < 2; ++f) {
    s += char(3);
    for (int i : {0, 1 + f, 2 + f}) i32(i);
  }
  return s;
}

}  // namespace

TEST_CASE("mesh_format_from_path is case-insensitive", "[mesh][read]") {
  CHECK(mesh_format_from_path("a/b.OBJ") == MeshFormat::Obj);
  CHECK(mesh_format_from_path("x.Off") == MeshFormat::Off);
  CHECK(mesh_format_from_path("x.ply") == MeshFormat::Ply);
  CHECK(mesh_format_from_path("x.STL") == MeshFormat::Stl);
  CHECK_THROWS_AS(mesh_format_from_path("x.vtk"), InvalidInput);
}

TEST_CASE("OFF with comments, blank lines, odd whitespace and colours", "[mesh][read][off]") {
  ScratchDir dir("mesh-read-off-ok");
  write_text(dir / "a.off",
             "# a comment\n\nCOFF\n# counts next\n 4\t2  0 \n0 0 0 255 0 0\n\n1 0 0 0 255 0\n"
             "  1   1 0   0 0 255 # trailing comment\n0 1 0 9 9 9\r\n3 0 1 2 1 2 3\n3\t0 2 3\n");
  check_unit_square(read_polygon_soup(dir / "a.off"));
  write_text(dir / "b.off", "OFF 4 2 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n3 0 1 2\n3 0 2 3\n");
  check_unit_square(read_polygon_soup(dir / "b.off"));
  write_text(dir / "h.off", "4OFF\n4 2 0\n0 0 0 2\n2 0 0 2\n2 2 0 2\n0 2 0 2\n3 0 1 2\n3 0 2 3\n");
  check_unit_square(read_polygon_soup(dir / "h.off"));
}

TEST_CASE("OBJ with polygons, slashes, tabs, CRLF and polylines", "[mesh][read][obj]") {
  ScratchDir dir("mesh-read-obj-ok");
  // An L-shaped hexagon (non-convex, area 3, listed from a corner that does not see all others, so
  // a fan would fold over), a quad (area 1) and a triangle: 3 polygons.
  write_text(dir / "l.obj",
             "# L shape\nmtllib x.mtl\no thing\nv 0 0 0\nv 2 0 0\nv 2 1 0\nv 1 1 0\nv 1 2 0\n"
             "v 0 2 0\r\nvt 0 0\nvn 0 0 1\nv 3 0 0\nv 4 0 0\nv 4 1 0\nv 3 1 0\n"
             "f 3/1/1 4/1/1 5/1/1 6/1/1 1/1/1 2/1/1\nf 7//1\t8//1\t9//1\t10//1\ns off\n"
             "l 1 2\nf -4 -3 -1\n");
  const PolygonSoup s = read_polygon_soup(dir / "l.obj");
  REQUIRE(s.points.size() == 10);
  REQUIRE(s.polygons.size() == 3);
  CHECK(s.polygons[0] == std::vector<std::int64_t>{2, 3, 4, 5, 0, 1});
  CHECK(s.polygons[1] == std::vector<std::int64_t>{6, 7, 8, 9});
  CHECK(s.polygons[2] == std::vector<std::int64_t>{6, 7, 9});
  // The triangle duplicates half of the quad's area: drop it to get a valid mesh.
  PolygonSoup two = s;
  two.polygons.pop_back();
  const CleanMesh m = clean_mesh(two, {}, "l.obj");
  CHECK(m.report.triangulated_polygons == 2);
  CHECK(m.report.triangles_from_polygons == 4 + 2);
  REQUIRE(m.F.rows() == 6);
  CHECK(face_areas(m.V, m.F).sum() == Approx(4.0));
  const Eigen::MatrixXd N = face_normals(m.V, m.F);
  for (int f = 0; f < N.rows(); ++f) CHECK(N(f, 2) == Approx(1.0));  // all valid, all up
}

TEST_CASE("PLY ascii and binary (both byte orders)", "[mesh][read][ply]") {
  ScratchDir dir("mesh-read-ply-ok");
  write_text(dir / "a.ply", std::string("ply\nformat ascii 1.0\nobj_info x\n") + kSquarePlyHeader +
                                "0 0 0\n1 0 0\n1 1\n0\n0 1 0\n3 0 1 2 3 0 2 3\n");
  check_unit_square(read_polygon_soup(dir / "a.ply"));
  test::write_bytes(dir / "le.ply", binary_square_ply(false));
  check_unit_square(read_polygon_soup(dir / "le.ply"));
  test::write_bytes(dir / "be.ply", binary_square_ply(true));
  check_unit_square(read_polygon_soup(dir / "be.ply"));
}

TEST_CASE("STL ascii and binary, shared corners merged by the reader", "[mesh][read][stl]") {
  ScratchDir dir("mesh-read-stl-ok");
  write_text(dir / "a.stl",
             "solid square\n  facet normal 0 0 1\n    outer loop\n      vertex 0 0 0\n"
             "      vertex 1 0 0\n      vertex 1 1 0\n    endloop\n  endfacet\n"
             "  facet normal 0 0 1\n    outer loop\n      vertex 0 0 0\n      vertex 1 1 0\n"
             "      vertex 0 1 0\n    endloop\n  endfacet\nendsolid square\n");
  const std::vector<std::array<float, 9>> tris = {{0, 0, 0, 1, 0, 0, 1, 1, 0},
                                                  {0, 0, 0, 1, 1, 0, 0, 1, 0}};
  test::write_bytes(dir / "b.stl", test::binary_stl(tris));
  // Many exporters start the binary header with "solid"; CGAL then tries ASCII first.
  test::write_bytes(dir / "c.stl", test::binary_stl(tris, "solid exported by some CAD tool"));
  for (const char* name : {"a.stl", "b.stl", "c.stl"}) {
    INFO(name);
    check_unit_square(read_polygon_soup(dir / name));
  }
}

TEST_CASE("write_mesh -> read_polygon_soup is exact for OBJ, OFF and PLY", "[mesh][write]") {
  ScratchDir dir("mesh-roundtrip");
  Eigen::MatrixXd V(5, 3);
  V << 0.1, 1.0 / 3.0, -2.5e17, std::numbers::pi, 1e-300, -0.0, 5e-324, -1.0 / 7.0, 123456.789,
      std::sqrt(2.0), 1e300, -1e-5, 0, 0, 0;
  Eigen::MatrixXi T(3, 3), Q(2, 4);
  T << 0, 1, 2, 0, 2, 3, 4, 3, 2;
  Q << 0, 1, 2, 3, 4, 3, 2, 1;
  for (const char* ext : {".obj", ".off", ".ply"})
    for (const Eigen::MatrixXi* F : {&T, &Q}) {
      const auto file = dir / (std::string("m") + std::to_string(F->cols()) + ext);
      INFO(file.string());
      write_mesh(file, V, *F);
      const PolygonSoup s = read_polygon_soup(file);
      REQUIRE(s.points.size() == 5);
      for (int v = 0; v < 5; ++v)
        for (int c = 0; c < 3; ++c) CHECK(s.points[v][c] == V(v, c));  // bit-exact values
      CHECK(std::signbit(s.points[1][2]));                             // -0.0 survives
      REQUIRE(s.polygons.size() == static_cast<std::size_t>(F->rows()));
      for (int f = 0; f < F->rows(); ++f)
        for (int k = 0; k < F->cols(); ++k) CHECK(s.polygons[f][k] == (*F)(f, k));
    }
}

TEST_CASE("mesh_to_string writes the documented text", "[mesh][write]") {
  Eigen::MatrixXd V(3, 3);
  V << 0, 0, 0, 1, 0, 0, 0, 0.1, 0;
  Eigen::MatrixXi F(1, 3);
  F << 0, 1, 2;
  CHECK(mesh_to_string(MeshFormat::Obj, V, F) ==
        "v 0 0 0\nv 1 0 0\nv 0 0.10000000000000001 0\nf 1 2 3\n");
  CHECK(mesh_to_string(MeshFormat::Off, V, F) ==
        "OFF\n3 1 0\n0 0 0\n1 0 0\n0 0.10000000000000001 0\n3 0 1 2\n");
  CHECK(
      mesh_to_string(MeshFormat::Ply, V, F).rfind("ply\nformat ascii 1.0\nelement vertex 3\n", 0) ==
      0);
  CHECK_THROWS_AS(mesh_to_string(MeshFormat::Stl, V, F), InvalidInput);
  Eigen::MatrixXi bad(1, 3);
  bad << 0, 1, 3;
  CHECK_THROWS_AS(mesh_to_string(MeshFormat::Obj, V, bad), InvalidInput);
  ScratchDir dir("mesh-write-errors");
  CHECK_THROWS_AS(write_mesh(dir / "m.stl", V, F), InvalidInput);
  CHECK_THROWS_AS(write_mesh(dir / "no" / "such" / "dir.obj", V, F), IoError);
}
