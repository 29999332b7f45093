#include <catch2/catch.hpp>

#include "grid_fixtures.hpp"
#include "specquad/report/quality_report.hpp"
#include "specquad/testing/testing.hpp"

using namespace specquad;
using namespace specquad::report;

namespace {

/// Writes the grid surface as a prep-features state whose V is normalised by `transform`.
void write_prep(const SurfaceReference& s, const Eigen::Matrix4d& transform,
                const std::filesystem::path& dir) {
  store::StateWriter w(dir, "prep-features");
  Eigen::MatrixXd Vn(s.V.rows(), 3);
  for (Eigen::Index i = 0; i < s.V.rows(); ++i)
    Vn.row(i) = (transform * s.V.row(i).transpose().homogeneous()).head<3>().transpose();
  std::vector<std::uint8_t> kind(s.curve_kind.size(), 0);
  w.write_array("V", store::matrix_to_npy<double>(Vn));
  w.write_array("F", store::matrix_to_npy<std::int32_t>(s.F));
  w.write_array("r", store::matrix_to_npy<double>(s.r));
  w.write_array("curve_edges", store::matrix_to_npy<std::int32_t>(s.curve_edges));
  w.write_array("curve_edge_curve", store::matrix_to_npy<std::int32_t>(s.curve_edge_curve));
  w.write_array("curve_kind", store::vector_to_npy(kind));
  w.write_array("corners", store::matrix_to_npy<std::int32_t>(s.corners));
  w.write_array("transform", store::matrix_to_npy<double>(transform));
  w.commit();
}

}  // namespace

TEST_CASE("a quad state's prep is found upstream and mapped back to input coordinates") {
  testing::ScratchDir dir("report-state");
  const SurfaceReference grid = test::grid_surface(4, 0.5);
  Eigen::Matrix4d transform = Eigen::Matrix4d::Identity();
  transform.topLeftCorner<3, 3>() *= 0.8;
  transform.topRightCorner<3, 1>() << -0.3, 0.1, 2.0;
  write_prep(grid, transform, dir / "prep");
  {
    store::StateWriter quad(dir / "quad", "subdivide");
    quad.add_input_state("param", store::StateReader(dir / "prep"));
    quadmesh::write_quad_arrays(test::grid_quad_mesh(4, 0.5), quad);
    quad.commit();
  }
  const store::StateReader quad(dir / "quad");
  const auto prep = quad.find_upstream("prep-features");
  REQUIRE(prep);
  const SurfaceReference s = read_surface_reference(*prep);
  CHECK((s.V - grid.V).cwiseAbs().maxCoeff() < 1e-12);
  CHECK(s.curve_kind.size() == 4);
  const QualityReport r = quality_report(quadmesh::read_quad_arrays(quad), s);
  CHECK(r.distance.hausdorff < 1e-12);
  CHECK(r.alignment.fraction == Approx(1.0));
  CHECK(r.valence.n_singularities == 0);
}

TEST_CASE("a singular transform is rejected") {
  testing::ScratchDir dir("report-state");
  write_prep(test::grid_surface(2, 1.0), Eigen::Matrix4d::Zero(), dir / "prep");
  CHECK_THROWS_AS(read_surface_reference(store::StateReader(dir / "prep")), InvalidInput);
}
