#include <catch2/catch.hpp>

#include "grid_fixtures.hpp"
#include "specquad/core/errors.hpp"
#include "specquad/report/quality_report.hpp"

using namespace specquad::report;

TEST_CASE("the report of a regular grid against its own triangulation") {
  const auto m = test::grid_quad_mesh(8, 0.25);
  const QualityReport r = quality_report(m, test::grid_surface(8, 0.25));
  CHECK(r.n_quads == 64);
  CHECK(r.n_vertices == 81);
  CHECK(r.pure_quad);
  CHECK(r.valence.n_singularities == 0);
  CHECK(r.shape.min_scaled_jacobian == Approx(1.0));
  CHECK(r.distance.hausdorff == Approx(0.0).margin(1e-12));
  CHECK(r.alignment.fraction == Approx(1.0));
  CHECK(r.size.rms_log2_size_ratio == Approx(0.0).margin(1e-12));
  const auto j = to_json(r);
  CHECK(j["min_scaled_jacobian"].get<double>() == Approx(1.0));
  CHECK(j["hausdorff_fraction_of_diagonal"].get<double>() == Approx(0.0).margin(1e-12));
  CHECK(j["feature_alignment_fraction_feature"].is_null());
  CHECK(j["valence_histogram"][4].get<int>() == 49);
  for (const auto& [key, value] : j.items())
    CHECK(key.find_first_of("ABCDEFGHIJKLMNOPQRSTUVWXYZ -") == std::string::npos);
  CHECK(summary_table(r).find("scaled Jacobian min") != std::string::npos);
  CHECK(summary_table(r).find("non-manifold edges") != std::string::npos);
}

TEST_CASE("non-quad faces are counted and take part in the distance") {
  auto m = test::grid_quad_mesh(2, 1.0);
  // Replace the last quad by two triangles.
  const Eigen::RowVector4i last = m.Q.row(3);
  m.Q.conservativeResize(3, 4);
  const Polygons tris = {{last[0], last[1], last[2]}, {last[0], last[2], last[3]}};
  const QualityReport r = quality_report(m, test::grid_surface(2, 1.0), tris);
  CHECK(r.n_quads == 3);
  CHECK(r.n_non_quads == 2);
  CHECK_FALSE(r.pure_quad);
  CHECK(r.distance.hausdorff == Approx(0.0).margin(1e-12));
  CHECK(r.alignment.fraction == Approx(1.0));
}

TEST_CASE("a malformed quad mesh is rejected") {
  auto m = test::grid_quad_mesh(2, 1.0);
  m.Q(0, 0) = 99;
  CHECK_THROWS_AS(quality_report(m, test::grid_surface(2, 1.0)), specquad::InvalidInput);
}
