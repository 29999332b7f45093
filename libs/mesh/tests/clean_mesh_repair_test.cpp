// clean_mesh's repairs (merge, drop, orient) with exact counts, and its vertex maps.

#include <catch2/catch.hpp>

#include <algorithm>

#include "mesh_test_helpers.hpp"
#include "specquad/mesh/clean_mesh.hpp"
#include "specquad/mesh/edge_topology.hpp"

using namespace specquad;
using namespace specquad::mesh;
using specquad::mesh::test::grid_soup;

namespace {

CleanMesh repair(const PolygonSoup& s) {
  CleanMeshOptions o;
  o.repair = true;
  return clean_mesh(s, o, "in.off");
}

bool has_line(const std::vector<std::string>& lines, const std::string& text) {
  return std::find(lines.begin(), lines.end(), text) != lines.end();
}

/// Two n x n grids side by side, the second's left column a copy of the first's right column.
PolygonSoup split_grids(int n) {
  PolygonSoup a = grid_soup(n), b = grid_soup(n);
  const auto offset = static_cast<std::int64_t>(a.points.size());
  for (auto& p : b.points) a.points.push_back(p + Eigen::Vector3d(n, 0, 0));
  for (auto f : b.polygons) {
    for (auto& v : f) v += offset;
    a.polygons.push_back(f);
  }
  return a;
}

}  // namespace

TEST_CASE("unreferenced vertices are dropped, with or without repair", "[mesh][clean]") {
  PolygonSoup s = grid_soup(2);
  s.points.insert(s.points.begin(), Eigen::Vector3d(5, 5, 5));  // new vertex 0, unused
  for (auto& f : s.polygons)
    for (auto& v : f) ++v;
  s.points.emplace_back(7, 7, 7);  // vertex 10, unused
  const CleanMesh m = clean_mesh(s, {}, "in.off");
  CHECK(m.report.input_vertices == 11);
  CHECK(m.report.input_polygons == 8);
  CHECK(m.report.dropped_unreferenced_vertices == 2);
  CHECK(has_line(m.report.warnings, "dropped 2 unreferenced vertices"));
  CHECK(has_line(m.report.changes, "dropped 2 unreferenced vertices"));
  REQUIRE(m.V.rows() == 9);
  CHECK(m.vertex_of_input(0) == -1);
  CHECK(m.vertex_of_input(10) == -1);
  for (int v = 0; v < 9; ++v) {
    CHECK(m.input_vertex(v) == v + 1);  // input order, dropped ones removed
    CHECK(m.vertex_of_input(v + 1) == v);
    CHECK(m.V.row(v) == s.points[v + 1].transpose());
  }
  CHECK(m.F.row(0) == Eigen::RowVector3i(0, 1, 4));
}

TEST_CASE("repair merges exactly coincident vertices along a seam", "[mesh][clean][repair]") {
  const PolygonSoup s = split_grids(2);  // 18 vertices, 3 pairs coincide along x = 2
  const CleanMesh plain = clean_mesh(s, {}, "in.off");
  CHECK(plain.V.rows() == 18);
  CHECK(boundary_loops(plain.F, edge_topology(plain.F, 18)).size() == 2);
  const CleanMesh m = repair(s);
  CHECK(m.report.merged_coincident_vertices == 3);
  CHECK(m.report.warnings.empty());
  CHECK(has_line(m.report.changes, "merged 3 coincident vertices"));
  REQUIRE(m.V.rows() == 15);  // the 4 x 2 grid
  CHECK(m.F.rows() == 16);
  const EdgeTopology t = edge_topology(m.F, 15);
  CHECK(t.E.rows() == 30);
  CHECK(boundary_loops(m.F, t).size() == 1);
  // The second grid's column 0 (input 9, 12, 15) maps onto the first's column 2 (2, 5, 8).
  CHECK(m.vertex_of_input(9) == m.vertex_of_input(2));
  CHECK(m.vertex_of_input(12) == m.vertex_of_input(5));
  CHECK(m.vertex_of_input(15) == m.vertex_of_input(8));
  CHECK(m.input_vertex(m.vertex_of_input(9)) == 2);  // the lowest index is kept
}

TEST_CASE("repair does not merge vertices when that would be non-manifold",
          "[mesh][clean][repair]") {
  // Two triangles whose corners 0 and 3 coincide: merging would make a bow tie.
  PolygonSoup s;
  for (auto p : {Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(1, 0, 0), Eigen::Vector3d(0, 1, 0),
                 Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(-1, 0, 0), Eigen::Vector3d(0, -1, 0)})
    s.points.push_back(p);
  s.polygons = {{0, 1, 2}, {3, 4, 5}};
  const CleanMesh m = repair(s);
  CHECK(m.report.merged_coincident_vertices == 0);
  CHECK(m.V.rows() == 6);
  REQUIRE(m.report.warnings.size() == 1);
  CHECK(m.report.warnings[0] ==
        "kept coincident vertices 0 and 3 apart: merging them would create a "
        "non-manifold vertex");
}

TEST_CASE("repair: a merge that would make an edge non-manifold is refused",
          "[mesh][clean][repair]") {
  // Triangles 0-1-2 and 1-0-3 share the edge 0-1; a third triangle's edge 4-5 coincides with it.
  PolygonSoup s;
  for (auto p : {Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(1, 0, 0), Eigen::Vector3d(0, 1, 0),
                 Eigen::Vector3d(0, -1, 0), Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(1, 0, 0),
                 Eigen::Vector3d(0, 0, 1)})
    s.points.push_back(p);
  s.polygons = {{0, 1, 2}, {1, 0, 3}, {4, 5, 6}};
  const CleanMesh m = repair(s);
  CHECK(m.report.merged_coincident_vertices == 0);
  CHECK(m.report.warnings ==
        std::vector<std::string>{"kept coincident vertices 0 and 4 apart: merging them would "
                                 "create a non-manifold edge",
                                 "kept coincident vertices 1 and 5 apart: merging them would "
                                 "create a non-manifold edge"});
}

TEST_CASE("repair: a face exported twice with split vertices collapses to one",
          "[mesh][clean][repair]") {
  PolygonSoup s;
  for (int copy = 0; copy < 2; ++copy)
    for (auto p : {Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(1, 0, 0), Eigen::Vector3d(0, 1, 0)})
      s.points.push_back(p);
  s.polygons = {{0, 1, 2}, {3, 4, 5}};
  CHECK(clean_mesh(s, {}, "x").F.rows() == 2);  // without repair: two separate triangles
  const CleanMesh m = repair(s);
  CHECK(m.report.merged_coincident_vertices == 3);
  CHECK(m.report.dropped_duplicate_faces == 1);
  CHECK(m.V.rows() == 3);
  CHECK(m.F.rows() == 1);
  CHECK(m.vertex_of_input == Eigen::Vector<int, 6>(0, 1, 2, 0, 1, 2));
}

TEST_CASE("repair drops degenerate and duplicate faces", "[mesh][clean][repair]") {
  PolygonSoup s = grid_soup(2);
  s.polygons.push_back({0, 1, 1});      // repeated index
  s.polygons.push_back({0, 1, 2});      // collinear: zero area
  s.polygons.push_back(s.polygons[5]);  // duplicate
  s.polygons.push_back({4, 8, 5});      // duplicate of face 6 {4, 5, 8} (other orientation)
  const CleanMesh m = repair(s);
  CHECK(m.report.dropped_degenerate_faces == 2);
  CHECK(m.report.dropped_duplicate_faces == 2);
  CHECK(m.report.flipped_faces == 0);
  CHECK(m.F.rows() == 8);
  CHECK(m.F == clean_mesh(grid_soup(2), {}, "grid").F);
  CHECK(has_line(m.report.changes, "dropped 2 degenerate faces (repeated vertex or zero area)"));
  CHECK(has_line(m.report.changes, "dropped 2 duplicate faces"));
  PolygonSoup all_bad = grid_soup(1);
  all_bad.polygons = {{0, 1, 1}};
  CHECK_THROWS_AS(repair(all_bad), InvalidInput);
}

TEST_CASE("repair orients each component like the majority of its faces", "[mesh][clean][repair]") {
  PolygonSoup s = grid_soup(3);  // 18 faces, all counter-clockwise seen from +z
  for (int f : {2, 5, 11}) std::swap(s.polygons[f][1], s.polygons[f][2]);
  CleanMesh m = repair(s);
  CHECK(m.report.flipped_faces == 3);
  CHECK(has_line(m.report.changes, "flipped 3 faces to orient consistently"));
  Eigen::MatrixXd N = face_normals(m.V, m.F);
  CHECK(N.col(2).minCoeff() == Approx(1.0));
  s = grid_soup(3);
  for (int f = 0; f < 18; ++f)
    if (f != 2 && f != 5 && f != 11) std::swap(s.polygons[f][1], s.polygons[f][2]);
  m = repair(s);  // now 15 of 18 are clockwise: the other 3 flip
  CHECK(m.report.flipped_faces == 3);
  N = face_normals(m.V, m.F);
  CHECK(N.col(2).maxCoeff() == Approx(-1.0));
  // Components are oriented independently: one far-away copy, mostly clockwise.
  PolygonSoup two = grid_soup(3);
  std::swap(two.polygons[4][1], two.polygons[4][2]);
  const PolygonSoup b = grid_soup(3);
  for (const auto& p : b.points) two.points.push_back(p + Eigen::Vector3d(10, 0, 0));
  for (int f = 0; f < 18; ++f) {
    auto poly = b.polygons[f];
    for (auto& v : poly) v += 16;
    if (f != 7 && f != 8) std::swap(poly[1], poly[2]);
    two.polygons.push_back(poly);
  }
  m = repair(two);
  CHECK(m.report.flipped_faces == 3);
  N = face_normals(m.V, m.F);
  CHECK(N.col(2).head(18).minCoeff() == Approx(1.0));
  CHECK(N.col(2).tail(18).maxCoeff() == Approx(-1.0));
  CHECK_THROWS_AS(clean_mesh(two, {}, "two"), TopologyError);
}

TEST_CASE("polygons are triangulated with counts reported", "[mesh][clean]") {
  PolygonSoup s;
  for (int i = 0; i < 4; ++i) s.points.emplace_back(i % 3 == 0 ? 0 : 1, i < 2 ? 0 : 1, 0);
  s.points.emplace_back(2, 0.5, 0);
  s.polygons = {{0, 1, 2, 3}, {1, 4, 2}};
  const CleanMesh m = clean_mesh(s, {}, "q");
  CHECK(m.report.triangulated_polygons == 1);
  CHECK(m.report.triangles_from_polygons == 2);
  CHECK(m.F.rows() == 3);
  CHECK(face_areas(m.V, m.F).sum() == Approx(1.5));
  CHECK(has_line(m.report.changes, "triangulated 1 polygons into 2 triangles"));
  // A triangle with an extra corner on one side: a fan from corner 0 would give a zero-area
  // triangle (0, 1, 2); ear clipping does not.
  PolygonSoup mid;
  for (auto p : {Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(1, 0, 0), Eigen::Vector3d(2, 0, 0),
                 Eigen::Vector3d(1, 1, 0)})
    mid.points.push_back(p);
  mid.polygons = {{0, 1, 2, 3}};
  const CleanMesh t = clean_mesh(mid, {}, "mid");
  REQUIRE(t.F.rows() == 2);
  CHECK(face_areas(t.V, t.F).minCoeff() == Approx(0.5));
  CHECK(face_normals(t.V, t.F).col(2).minCoeff() == Approx(1.0));
}
