// clean_mesh rejects each kind of bad soup with one line naming the element.

#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <numbers>

#include "mesh_test_helpers.hpp"
#include "specquad/mesh/clean_mesh.hpp"

using namespace specquad;
using namespace specquad::mesh;
using specquad::mesh::test::expect_error;
using specquad::mesh::test::grid_soup;

namespace {

CleanMesh clean(const PolygonSoup& s, bool repair = false) {
  CleanMeshOptions o;
  o.repair = repair;
  return clean_mesh(s, o, "in.obj");
}

/// Two cones (4 triangles each) whose apexes are the same vertex 0.
PolygonSoup double_cone() {
  PolygonSoup s;
  s.points.emplace_back(0, 0, 0);
  for (double z : {1.0, -1.0})
    for (int k = 0; k < 4; ++k) {
      const double a = k * std::numbers::pi / 2;
      s.points.emplace_back(std::cos(a), std::sin(a), z);
    }
  for (int cone = 0; cone < 2; ++cone)
    for (int k = 0; k < 4; ++k) {
      const std::int64_t a = 1 + 4 * cone + k, b = 1 + 4 * cone + (k + 1) % 4;
      s.polygons.push_back(cone == 0 ? std::vector<std::int64_t>{0, a, b}
                                     : std::vector<std::int64_t>{0, b, a});
    }
  return s;
}

}  // namespace

/// A Moebius strip of n quads (2n triangles), width 1, radius 2.
PolygonSoup moebius_strip(int n) {
  PolygonSoup s;
  for (int i = 0; i < n; ++i) {
    const double t = 2 * std::numbers::pi * i / n;
    for (double w : {-0.5, 0.5}) {
      const double r = 2 + w * std::cos(t / 2);
      s.points.emplace_back(r * std::cos(t), r * std::sin(t), w * std::sin(t / 2));
    }
  }
  for (int i = 0; i < n; ++i) {
    const std::int64_t a = 2 * i, b = 2 * i + 1;
    // After a full turn the strip comes back upside down: bottom meets top.
    const std::int64_t c = i + 1 < n ? 2 * (i + 1) + 1 : 0, d = i + 1 < n ? 2 * (i + 1) : 1;
    s.polygons.push_back({a, d, c});
    s.polygons.push_back({a, c, b});
  }
  return s;
}

TEST_CASE("clean_mesh: empty soups", "[mesh][clean]") {
  expect_error<InvalidInput>([] { clean(PolygonSoup{}); }, {"in.obj: ", "no vertices"});
  PolygonSoup s = grid_soup(1);
  s.polygons.clear();
  expect_error<InvalidInput>([&] { clean(s); }, {"in.obj: ", "no faces"});
}

TEST_CASE("clean_mesh: non-finite coordinates", "[mesh][clean]") {
  PolygonSoup s = grid_soup(2);
  s.points[4].z() = std::numeric_limits<double>::quiet_NaN();
  expect_error<InvalidInput>([&] { clean(s, true); },
                             {"in.obj: vertex 4 has a non-finite coordinate (nan)"});
  s = grid_soup(2);
  s.points[7].x() = -std::numeric_limits<double>::infinity();
  expect_error<InvalidInput>([&] { clean(s); }, {"vertex 7 has a non-finite coordinate (-inf)"});
}

TEST_CASE("clean_mesh: bad polygons", "[mesh][clean]") {
  PolygonSoup s = grid_soup(2);
  s.polygons[3] = {0, 1, 99};
  expect_error<InvalidInput>([&] { clean(s, true); },
                             {"in.obj: face 3 refers to vertex 99", "only 9 vertices"});
  s.polygons[3] = {0, -1, 2};
  expect_error<InvalidInput>([&] { clean(s); }, {"face 3 refers to vertex -1"});
  s = grid_soup(2);
  s.polygons[1] = {0, 1};
  expect_error<InvalidInput>([&] { clean(s, true); }, {"face 1 has 2 vertices"});
  s.polygons[1] = {};
  expect_error<InvalidInput>([&] { clean(s); }, {"face 1 has 0 vertices"});
  s = grid_soup(2);
  s.polygons[2] = {0, 1, 1};
  expect_error<InvalidInput>([&] { clean(s); }, {"in.obj: face 2 repeats vertex 1"});
  s.polygons[2] = {3, 4, 5, 4};
  expect_error<InvalidInput>([&] { clean(s); }, {"face 2 repeats vertex 4"});
}

TEST_CASE("clean_mesh: zero-area faces", "[mesh][clean]") {
  PolygonSoup s = grid_soup(2);
  s.polygons.push_back({0, 1, 2});  // (0,0) (1,0) (2,0): collinear
  expect_error<InvalidInput>([&] { clean(s); }, {"in.obj: face 8 has zero area"});
  s = grid_soup(2);
  s.points.emplace_back(1, 1e-9, 0);  // nearly on the edge 0-1 .. 2
  s.polygons.push_back({0, 2, 9});
  CleanMeshOptions o;
  o.zero_area_relative = 1e-6;
  expect_error<InvalidInput>([&] { clean_mesh(s, o, "in.obj"); }, {"face 8 has zero area"});
  o.zero_area_relative = 1e-12;
  CHECK_THROWS_AS(clean_mesh(s, o, "in.obj"), TopologyError);  // not zero-area now: overlaps
}

TEST_CASE("clean_mesh: non-manifold edges and vertices", "[mesh][clean]") {
  PolygonSoup s = grid_soup(2);
  s.points.emplace_back(0.5, 0.5, 1);
  s.polygons.push_back({0, 4, 9});  // a fin on the diagonal 0-4 of the first square
  expect_error<TopologyError>(
      [&] { clean(s, true); },
      {"in.obj: non-manifold edge between vertices 0 and 4", "shared by 3 faces (0, 1, 8)"});
  expect_error<TopologyError>([] { clean(double_cone()); },
                              {"in.obj: non-manifold vertex 0", "2 separate fans"});
  PolygonSoup bowtie;
  for (auto p : {Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(1, 0, 0), Eigen::Vector3d(0, 1, 0),
                 Eigen::Vector3d(-1, 0, 0), Eigen::Vector3d(0, -1, 0)})
    bowtie.points.push_back(p);
  bowtie.polygons = {{0, 1, 2}, {0, 3, 4}};
  expect_error<TopologyError>([&] { clean(bowtie, true); }, {"non-manifold vertex 0"});
}

TEST_CASE("clean_mesh: orientation", "[mesh][clean]") {
  PolygonSoup s = grid_soup(2);
  std::swap(s.polygons[3][1], s.polygons[3][2]);
  expect_error<TopologyError>([&] { clean(s); },
                              {"in.obj: inconsistent orientation", "face", "3", "same direction"});
  // Without repair too, a surface no orientation fits is named as such (repair cannot help).
  expect_error<TopologyError>([] { clean(moebius_strip(8)); },
                              {"in.obj: the surface is not orientable"});
  expect_error<TopologyError>([] { clean(moebius_strip(8), true); },
                              {"in.obj: the surface is not orientable"});
}
