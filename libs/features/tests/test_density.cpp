// Density specs, per-vertex value files, density evaluation, scaling, integral and lambda.

#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <numbers>
#include <string>
#include <vector>

#include <catch2/catch.hpp>

#include "load_off.hpp"
#include "specquad/core/errors.hpp"
#include "specquad/features/density.hpp"
#include "specquad/testing/testing.hpp"

using namespace specquad::features;
using specquad::InvalidInput;
using specquad::testing::ScratchDir;
using specquad::testing::write_text;
using test_support::load_example;

namespace {

/// Writes a 1-d little-endian .npy v1.0 file by hand (independent of libs/store).
template <class T>
void write_npy_vector(const std::string& file, const std::string& descr, const std::vector<T>& x) {
  std::string header = "{'descr': '" + descr + "', 'fortran_order': False, 'shape': (" +
                       std::to_string(x.size()) + ",), }";
  while ((10 + header.size() + 1) % 64 != 0) header += ' ';
  header += '\n';
  std::ofstream out(file, std::ios::binary);
  out.write("\x93NUMPY\x01\x00", 8);
  const std::uint16_t len = static_cast<std::uint16_t>(header.size());
  out.put(static_cast<char>(len & 0xff));
  out.put(static_cast<char>(len >> 8));
  out << header;
  out.write(reinterpret_cast<const char*>(x.data()), std::streamsize(x.size() * sizeof(T)));
}

const std::string kForms =
    "accepted forms: uniform, file:PATH, featuredist:ALPHA[,SIGMA], sizing:PATH, "
    "curvature:ALPHA[,SIGMA]";

}  // namespace

TEST_CASE("parse_density_spec accepts the five forms", "[features]") {
  CHECK(parse_density_spec("uniform").kind == DensitySpec::Kind::Uniform);
  const auto file = parse_density_spec("file:r.txt");
  CHECK(file.kind == DensitySpec::Kind::File);
  CHECK(file.path == "r.txt");
  const auto sizing = parse_density_spec("sizing:dir/h.npy");
  CHECK(sizing.kind == DensitySpec::Kind::Sizing);
  CHECK(sizing.path == "dir/h.npy");
  const auto fd = parse_density_spec("featuredist:3");
  CHECK(fd.kind == DensitySpec::Kind::FeatureDist);
  CHECK(fd.alpha == 3.0);
  CHECK(fd.sigma == 0.1);
  const auto fd2 = parse_density_spec("featuredist:2.5,0.25");
  CHECK(fd2.alpha == 2.5);
  CHECK(fd2.sigma == 0.25);
  CHECK(fd2.text == "featuredist:2.5,0.25");
  const auto cv = parse_density_spec("curvature:2");
  CHECK(cv.kind == DensitySpec::Kind::Curvature);
  CHECK(cv.alpha == 2.0);
  CHECK(cv.sigma == kDefaultCurvatureSigma);
  CHECK(parse_density_spec("curvature:0.5,0.2").sigma == 0.2);
}

TEST_CASE("parse_density_spec rejects bad specs with the accepted forms", "[features]") {
  CHECK_THROWS_WITH(parse_density_spec("featuredist:abc"),
                    "--density 'featuredist:abc': ALPHA must be a number; " + kForms);
  CHECK_THROWS_WITH(parse_density_spec("featuredist:-1"), Catch::Contains("ALPHA must be >= 0"));
  CHECK_THROWS_WITH(parse_density_spec("featuredist:1,0"), Catch::Contains("SIGMA must be > 0"));
  CHECK_THROWS_WITH(parse_density_spec("featuredist:1,x"),
                    Catch::Contains("SIGMA must be a number"));
  CHECK_THROWS_WITH(parse_density_spec("featuredist:nan"),
                    Catch::Contains("ALPHA must be a number"));
  CHECK_THROWS_WITH(parse_density_spec("curvature:-2"), Catch::Contains("ALPHA must be >= 0"));
  CHECK_THROWS_WITH(parse_density_spec("curvature:1,-0.1"), Catch::Contains("SIGMA must be > 0"));
  CHECK_THROWS_WITH(parse_density_spec("file:"), Catch::Contains("PATH is missing"));
  CHECK_THROWS_WITH(parse_density_spec("uniform:2"), Catch::Contains("takes no argument"));
  CHECK_THROWS_WITH(parse_density_spec("gaussian:1"),
                    Catch::Contains("unknown density kind 'gaussian'") && Catch::Contains(kForms));
  CHECK_THROWS_AS(parse_density_spec(""), InvalidInput);
}

TEST_CASE("read_vertex_values reads text and .npy, and checks counts", "[features]") {
  ScratchDir dir("features-values");
  const auto text = (dir / "r.txt").string();
  write_text(text, "# density\n1 2.5\n\n3e0   # third\n4\n");
  const Eigen::VectorXd r = read_vertex_values(text, 4);
  CHECK(r == Eigen::Vector4d(1, 2.5, 3, 4));
  CHECK_THROWS_WITH(read_vertex_values(text, 5),
                    Catch::Contains("has 4 values, expected 5 (one per input vertex)"));
  write_text(text, "1\n2\nabc\n");
  CHECK_THROWS_WITH(read_vertex_values(text, 3), Catch::Contains(text + ":3: 'abc'"));
  write_text(text, "1\ninf\n");
  CHECK_THROWS_WITH(read_vertex_values(text, 2), Catch::Contains(text + ":2:"));
  CHECK_THROWS_WITH(read_vertex_values((dir / "none.txt").string(), 2),
                    Catch::Contains("cannot open"));

  const auto f64 = (dir / "r.npy").string();
  write_npy_vector<double>(f64, "<f8", {1.5, 2.5, 3.5});
  CHECK(read_vertex_values(f64, 3) == Eigen::Vector3d(1.5, 2.5, 3.5));
  CHECK_THROWS_WITH(read_vertex_values(f64, 4), Catch::Contains("has 3 values, expected 4"));
  const auto f32 = (dir / "r32.npy").string();
  write_npy_vector<float>(f32, "<f4", {0.5f, 8.0f});
  CHECK(read_vertex_values(f32, 2) == Eigen::Vector2d(0.5, 8.0));
  const auto i32 = (dir / "ri.npy").string();
  write_npy_vector<std::int32_t>(i32, "<i4", {1, 2});
  CHECK_THROWS_WITH(read_vertex_values(i32, 2), Catch::Contains("float64 or float32"));
}

TEST_CASE("featuredist on the square: 1 + alpha on the boundary, decaying inside", "[features]") {
  const auto m = load_example("square", false);
  const FeatureGraph g = detect_features(m.V, m.F, FeatureOptions{});
  const DensitySpec spec = parse_density_spec("featuredist:3,0.2");
  const Eigen::VectorXd r = evaluate_density(spec, m.V, m.F, g, Eigen::VectorXi(), 0);
  double max_error = 0;
  for (int v = 0; v < m.V.rows(); ++v) {
    const double x = m.V(v, 0), y = m.V(v, 1);
    const double exact_d = std::min(1 - std::abs(x), 1 - std::abs(y));
    if (exact_d == 0) CHECK(r(v) == 4.0);
    max_error = std::max(max_error, std::abs(r(v) - (1 + 3 * std::exp(-exact_d / 0.2))));
  }
  CHECK(max_error < 1e-4);  // geodesic distance error 2.2e-6, times |dr/dd| <= 15
  Eigen::Index centre = 0;
  m.V.rowwise().squaredNorm().minCoeff(&centre);
  CHECK(r(centre) == Approx(1 + 3 * std::exp(-5.0)).epsilon(1e-3));
  CHECK(r.minCoeff() >= 1.0);
  CHECK(r.maxCoeff() == 4.0);
}

TEST_CASE("featuredist without curves warns and gives r = 1", "[features]") {
  const auto m = load_example("fandisk", true);
  FeatureOptions none;
  none.feature_angle_deg = 0;  // closed surface, no detection: no curves at all
  const FeatureGraph g = detect_features(m.V, m.F, none);
  REQUIRE(g.n_curves() == 0);
  const Eigen::VectorXd r =
      evaluate_density(parse_density_spec("featuredist:3"), m.V, m.F, g, Eigen::VectorXi(), 0);
  CHECK((r.array() == 1.0).all());
}

TEST_CASE("file and sizing densities follow the input-vertex map", "[features]") {
  ScratchDir dir("features-density");
  Eigen::MatrixXd V(3, 3);
  V << 0, 0, 0, 1, 0, 0, 0, 1, 0;
  Eigen::MatrixXi F(1, 3);
  F << 0, 1, 2;
  const FeatureGraph g;
  const Eigen::VectorXi input_vertex = Eigen::Vector3i(3, 0, 2);  // 4 input vertices, one dropped
  const auto file = (dir / "values.txt").string();
  write_text(file, "1\n2\n3\n0.5\n");

  const Eigen::VectorXd r =
      evaluate_density(parse_density_spec("file:" + file), V, F, g, input_vertex, 4);
  CHECK(r == Eigen::Vector3d(0.5, 1, 3));
  const Eigen::VectorXd s =
      evaluate_density(parse_density_spec("sizing:" + file), V, F, g, input_vertex, 4);
  CHECK(s == Eigen::Vector3d(4, 1, 1.0 / 9));  // r = 1 / h^2

  write_text(file, "1\n-2\n3\n0.5\n");
  const Eigen::VectorXi identity_map = Eigen::Vector3i(0, 1, 2);
  CHECK_THROWS_WITH(evaluate_density(parse_density_spec("file:" + file), V, F, g, identity_map, 4),
                    Catch::Contains("density r at vertex 1 is -2"));
  CHECK_THROWS_WITH(
      evaluate_density(parse_density_spec("sizing:" + file), V, F, g, identity_map, 4),
      Catch::Contains("target edge length at vertex 1 is -2"));
  CHECK_THROWS_WITH(evaluate_density(parse_density_spec("file:" + file), V, F, g, input_vertex, 5),
                    Catch::Contains("expected 5"));
}

TEST_CASE("scale_to_unit_min, density_integral and lambda_for_target_quads", "[features]") {
  Eigen::VectorXd r(3);
  r << 4, 2, 8;
  CHECK(scale_to_unit_min(r) == 0.5);
  CHECK(r == Eigen::Vector3d(2, 1, 4));

  const auto m = load_example("square", false);
  const Eigen::VectorXd ones = Eigen::VectorXd::Ones(m.V.rows());
  CHECK(density_integral(m.V, m.F, ones) == Approx(4.0).epsilon(1e-12));
  // A linear r is integrated exactly: the integral of x + 2y + 3 over [-1,1]^2 is 12.
  const Eigen::VectorXd linear = m.V.col(0) + 2 * m.V.col(1) + 3 * ones;
  CHECK(density_integral(m.V, m.F, linear) == Approx(12.0).epsilon(1e-12));

  const double lambda = lambda_for_target_quads(64, m.V, m.F, ones);
  const double expected = -std::pow(4 * std::numbers::pi, 2);
  CHECK(std::abs(lambda - expected) <= 1e-9 * std::abs(expected));
  CHECK_THROWS_AS(lambda_for_target_quads(0, m.V, m.F, ones), InvalidInput);
}
