// Longest-edge refinement: surface, curves and counts are kept exactly.

#include <algorithm>
#include <cmath>
#include <iterator>
#include <vector>

#include <Eigen/Geometry>
#include <catch2/catch.hpp>

#include "load_off.hpp"
#include "specquad/core/errors.hpp"
#include "specquad/features/density.hpp"
#include "specquad/features/refine.hpp"
#include "specquad/mesh/edge_topology.hpp"

using namespace specquad::features;
using test_support::load_example;

namespace {

using Sets = std::vector<std::vector<int>>;

std::vector<int> intersect(const std::vector<int>& a, const std::vector<int>& b) {
  std::vector<int> out;
  std::set_intersection(a.begin(), a.end(), b.begin(), b.end(), std::back_inserter(out));
  return out;
}

/// For every refined vertex, the old faces (or old curve edges) whose closure contains it: an old
/// vertex's incident ones; a new vertex, the midpoint of (a, b), lies in every old closed face
/// (segment) that contains both a and b, because faces and segments are convex.
Sets carriers(const Eigen::MatrixXi& old_items, int n_old, const Eigen::MatrixXi& parent) {
  Sets sets(parent.rows());
  for (int i = 0; i < old_items.rows(); ++i)
    for (int k = 0; k < old_items.cols(); ++k) sets[old_items(i, k)].push_back(i);
  for (int v = 0; v < n_old; ++v) std::sort(sets[v].begin(), sets[v].end());
  for (int v = n_old; v < parent.rows(); ++v) {
    REQUIRE(parent(v, 0) < v);
    REQUIRE(parent(v, 1) < v);
    sets[v] = intersect(sets[parent(v, 0)], sets[parent(v, 1)]);
  }
  return sets;
}

int boundary_edge_count(const Eigen::MatrixXi& F, int n) {
  const auto topo = specquad::mesh::edge_topology(F, n);
  return static_cast<int>((topo.EF.col(1).array() < 0).count());
}

/// Checks every invariant refinement promises; returns the refined min angle (degrees).
double check_refinement(const Eigen::MatrixXd& V, const Eigen::MatrixXi& F,
                        const Eigen::VectorXd& r, const FeatureGraph& features,
                        const RefineResult& out, double lambda, double mu) {
  const int n_old = static_cast<int>(V.rows()), n = static_cast<int>(out.V.rows());
  REQUIRE(n == n_old + out.n_splits);
  CHECK(out.V.topRows(n_old) == V);
  CHECK(out.r.head(n_old) == r);
  for (int v = 0; v < n_old; ++v)
    CHECK((out.parent_edge(v, 0) == -1 && out.parent_edge(v, 1) == -1));

  // New vertices: exact midpoints of their parent edge, r the mean of the parents'.
  double midpoint_error = 0;
  for (int v = n_old; v < n; ++v) {
    const int a = out.parent_edge(v, 0), b = out.parent_edge(v, 1);
    const Eigen::RowVector3d mid = 0.5 * (out.V.row(a) + out.V.row(b));
    midpoint_error = std::max(midpoint_error, (out.V.row(v) - mid).norm());
    CHECK(out.r(v) == 0.5 * (out.r(a) + out.r(b)));
  }
  CHECK(midpoint_error <= 1e-15);

  // On the old surface, with the same orientation: every refined face lies inside one old face,
  // or (after the flips in flat regions) in the plane of an old face its corners lie on.
  const Sets face_sets = carriers(F, n_old, out.parent_edge);
  const Eigen::MatrixXd old_normals = specquad::mesh::face_normals(V, F);
  const Eigen::MatrixXd new_normals = specquad::mesh::face_normals(out.V, out.F);
  int faces_off_surface = 0, faces_across_old_edges = 0;
  for (int f = 0; f < out.F.rows(); ++f) {
    const auto common = intersect(intersect(face_sets[out.F(f, 0)], face_sets[out.F(f, 1)]),
                                  face_sets[out.F(f, 2)]);
    if (!common.empty() && old_normals.row(common[0]).dot(new_normals.row(f)) >= 1 - 1e-9) continue;
    ++faces_across_old_edges;
    const Eigen::RowVector3d centre =
        (out.V.row(out.F(f, 0)) + out.V.row(out.F(f, 1)) + out.V.row(out.F(f, 2))) / 3.0;
    bool in_plane = false;
    for (int k = 0; k < 3 && !in_plane; ++k)
      for (int g : face_sets[out.F(f, k)])
        in_plane = in_plane || (old_normals.row(g).dot(new_normals.row(f)) >= 1 - 1e-9 &&
                                std::abs((centre - V.row(F(g, 0))).dot(old_normals.row(g))) < 1e-9);
    faces_off_surface += !in_plane;
  }
  CHECK(faces_off_surface == 0);
  if (out.n_flips == 0) CHECK(faces_across_old_edges == 0);

  // Curves: every refined curve edge lies inside one old curve edge of the same kind, and the
  // total length of each kind is unchanged.
  const Sets curve_sets = carriers(features.curve_edges, n_old, out.parent_edge);
  REQUIRE(out.edge_kind.size() == std::size_t(out.curve_edges.rows()));
  double old_length[2] = {0, 0}, new_length[2] = {0, 0};
  for (int i = 0; i < features.curve_edges.rows(); ++i)
    old_length[int(features.edge_kind[i])] +=
        (V.row(features.curve_edges(i, 0)) - V.row(features.curve_edges(i, 1))).norm();
  int uncovered = 0;
  for (int i = 0; i < out.curve_edges.rows(); ++i) {
    const int a = out.curve_edges(i, 0), b = out.curve_edges(i, 1);
    CHECK(a < b);
    const auto common = intersect(curve_sets[a], curve_sets[b]);
    if (common.size() != 1 || features.edge_kind[common[0]] != out.edge_kind[i]) ++uncovered;
    new_length[int(out.edge_kind[i])] += (out.V.row(a) - out.V.row(b)).norm();
  }
  CHECK(uncovered == 0);
  for (int k = 0; k < 2; ++k) CHECK(new_length[k] == Approx(old_length[k]).epsilon(1e-12));

  // No edge is left longer than its threshold.
  const auto topo = specquad::mesh::edge_topology(out.F, n);
  int too_long = 0;
  for (int e = 0; e < topo.E.rows(); ++e) {
    const int a = topo.E(e, 0), b = topo.E(e, 1);
    const double h = max_edge_length(lambda, 0.5 * (out.r(a) + out.r(b)), mu);
    too_long += (out.V.row(a) - out.V.row(b)).norm() > h;
  }
  CHECK(too_long == 0);

  // Counts: an interior split adds 2 triangles, a boundary split 1 (and 1 boundary edge).
  const int boundary_splits = boundary_edge_count(out.F, n) - boundary_edge_count(F, n_old);
  const int interior_splits = int(out.n_splits) - boundary_splits;
  CHECK(out.F.rows() == F.rows() + 2 * interior_splits + boundary_splits);
  CHECK(specquad::mesh::euler_characteristic(out.F, n) ==
        specquad::mesh::euler_characteristic(F, n_old));
  return specquad::mesh::min_triangle_angle_deg(out.V, out.F);
}

void check_identical(const RefineResult& a, const RefineResult& b) {
  CHECK(a.V == b.V);
  CHECK(a.F == b.F);
  CHECK(a.r == b.r);
  CHECK(a.curve_edges == b.curve_edges);
  CHECK(a.edge_kind == b.edge_kind);
  CHECK(a.parent_edge == b.parent_edge);
  CHECK(a.n_splits == b.n_splits);
}

}  // namespace

TEST_CASE("refining the square keeps surface, curves, counts and angles", "[features]") {
  const auto m = load_example("square", false);
  const FeatureGraph g = detect_features(m.V, m.F, FeatureOptions{});
  const Eigen::VectorXd r = Eigen::VectorXd::Ones(m.V.rows());
  const double lambda = -2200;  // threshold 0.0167, just below the mean edge 0.0171
  const RefineOptions options;
  const RefineResult out = refine_for_wavelength(m.V, m.F, r, g, lambda, options);
  // Measured: 16074 -> 62258 vertices (most edges are a little longer than the threshold, so
  // nearly every triangle is bisected twice); min angle 42.92 -> 28.58 degrees (half: 21.46).
  CHECK(out.V.rows() > 2 * m.V.rows());
  const double old_angle = specquad::mesh::min_triangle_angle_deg(m.V, m.F);
  const double new_angle = check_refinement(m.V, m.F, r, g, out, lambda, options.mu);
  INFO("square: " << m.V.rows() << " -> " << out.V.rows() << " vertices, min angle " << old_angle
                  << " -> " << new_angle);
  CHECK(new_angle >= 0.5 * old_angle);
  for (int f = 0; f < out.F.rows(); ++f) {  // still counter-clockwise seen from +z
    const Eigen::Vector3d a = out.V.row(out.F(f, 0)), b = out.V.row(out.F(f, 1)),
                          c = out.V.row(out.F(f, 2));
    REQUIRE((b - a).cross(c - a).z() > 0);
  }

  // Rebuilding the curves with the old corners forced gives the same 4 curves and corners.
  const FeatureGraph h =
      build_feature_graph(out.V, out.F, out.curve_edges, out.edge_kind, g.corners, 40.0);
  CHECK(h.n_curves() == 4);
  CHECK(h.corners == g.corners);
  CHECK(h.n_boundary_loops == 1);

  check_identical(out, refine_for_wavelength(m.V, m.F, r, g, lambda, options));
}

TEST_CASE("graded refinement of the square (featuredist) keeps the invariants", "[features]") {
  const auto m = load_example("square", false);
  const FeatureGraph g = detect_features(m.V, m.F, FeatureOptions{});
  const Eigen::VectorXd r =
      evaluate_density(parse_density_spec("featuredist:3,0.2"), m.V, m.F, g, {}, 0);
  const double lambda = -1500;  // refines near the boundary (r = 4) only
  const RefineResult out = refine_for_wavelength(m.V, m.F, r, g, lambda, RefineOptions{});
  CHECK(out.n_splits > 1000);
  const double old_angle = specquad::mesh::min_triangle_angle_deg(m.V, m.F);
  CHECK(check_refinement(m.V, m.F, r, g, out, lambda, 0.25) >= 0.5 * old_angle);
  // The centre (r ~ 1, threshold 0.0203 > every edge) is untouched: no new vertex there.
  for (int v = int(m.V.rows()); v < out.V.rows(); ++v) CHECK(out.V.row(v).norm() > 0.3);
}

TEST_CASE("refining fandisk at lambda -2000 keeps surface and feature curves", "[features]") {
  const auto m = load_example("fandisk", true);
  const FeatureGraph g = detect_features(m.V, m.F, FeatureOptions{});
  const Eigen::VectorXd r = Eigen::VectorXd::Ones(m.V.rows());
  const RefineResult out = refine_for_wavelength(m.V, m.F, r, g, -2000, RefineOptions{});
  CHECK(out.n_splits > m.V.rows());
  const double old_angle = specquad::mesh::min_triangle_angle_deg(m.V, m.F);
  const double new_angle = check_refinement(m.V, m.F, r, g, out, -2000, 0.25);
  CHECK(new_angle >= 0.5 * old_angle);
  WARN("fandisk: " << m.V.rows() << " -> " << out.V.rows() << " vertices, min angle " << old_angle
                   << " -> " << new_angle);
  const FeatureGraph h =
      build_feature_graph(out.V, out.F, out.curve_edges, out.edge_kind, g.corners, 40.0);
  CHECK(h.n_curves() == g.n_curves());
  CHECK(h.corners == g.corners);
  check_identical(out, refine_for_wavelength(m.V, m.F, r, g, -2000, RefineOptions{}));
}

TEST_CASE("refinement refuses to exceed max_vertices and rejects bad arguments", "[features]") {
  const auto m = load_example("square", false);
  const FeatureGraph g = detect_features(m.V, m.F, FeatureOptions{});
  const Eigen::VectorXd r = Eigen::VectorXd::Ones(m.V.rows());
  RefineOptions options;
  options.max_vertices = 20000;  // lambda -1e6 would need ~ 8 million
  CHECK_THROWS_WITH(refine_for_wavelength(m.V, m.F, r, g, -1e6, options),
                    Catch::StartsWith("refinement would need more than 20000 vertices: lambda") &&
                        Catch::Contains("--refine none"));
  // A limit only the splitting loop can notice: at -2050 about 1300 edges are split, and the
  // up-front lower bound (#F / 2 + chi, every edge already near the threshold) stays below it.
  options.max_vertices = m.V.rows() + 10;
  CHECK_THROWS_WITH(refine_for_wavelength(m.V, m.F, r, g, -2050, options),
                    Catch::StartsWith("refinement would need more than"));
  CHECK_THROWS_AS(refine_for_wavelength(m.V, m.F, r, g, 10, RefineOptions{}),
                  specquad::InvalidInput);
  const RefineResult none = refine_for_wavelength(m.V, m.F, r, g, -10, RefineOptions{});
  CHECK(none.n_splits == 0);
  CHECK(none.F == m.F);
  CHECK(none.curve_edges == g.curve_edges);
}
