// The density field r: specs, evaluation, scaling, integral and lambda (density.hpp).

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include "specquad/core/errors.hpp"
#include "specquad/core/log.hpp"
#include "specquad/features/curvature.hpp"
#include "specquad/features/density.hpp"
#include "specquad/mesh/edge_topology.hpp"
#include "specquad/store/npy.hpp"

namespace specquad::features {
namespace {

const char* const kAcceptedForms =
    "accepted forms: uniform, file:PATH, featuredist:ALPHA[,SIGMA], sizing:PATH, "
    "curvature:ALPHA[,SIGMA]";

/// Parses a whole string as a finite double.
bool parse_double(const std::string& text, double& value) {
  if (text.empty() || std::isspace(static_cast<unsigned char>(text.front()))) return false;
  char* end = nullptr;
  value = std::strtod(text.c_str(), &end);
  return end != text.c_str() && *end == '\0' && std::isfinite(value);
}

std::string format_number(double x) {
  std::ostringstream s;
  s.precision(17);
  s << x;
  return s.str();
}

bool has_npy_extension(const std::string& file) {
  std::string ext = std::filesystem::path(file).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext == ".npy";
}

Eigen::VectorXd read_npy_values(const std::string& file) {
  const store::NpyArray a = store::read_npy(file);
  const bool vector_shape = a.shape.size() == 1 || (a.shape.size() == 2 && a.shape[1] == 1);
  if (!vector_shape)
    throw InvalidInput(file + ": expected a 1-d array of per-vertex values, found " +
                       std::to_string(a.shape.size()) + " dimensions");
  if (a.dtype == store::DType::Float64) return store::npy_to_vector<double>(a);
  if (a.dtype == store::DType::Float32) return store::npy_to_vector<float>(a).cast<double>();
  throw InvalidInput(file + ": per-vertex values must be float64 or float32, found " +
                     store::dtype_name(a.dtype));
}

/// Text values: whitespace separated, '#' to the end of a line is a comment. `lines` receives the
/// line number of every value (for messages).
Eigen::VectorXd read_text_values(const std::string& file, std::vector<int>& lines) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InvalidInput(file + ": cannot open the per-vertex value file");
  std::vector<double> values;
  std::string line;
  for (int line_no = 1; std::getline(in, line); ++line_no) {
    if (const auto hash = line.find('#'); hash != std::string::npos) line.erase(hash);
    std::istringstream tokens(line);
    for (std::string t; tokens >> t;) {
      double x = 0;
      if (!parse_double(t, x))
        throw InvalidInput(file + ":" + std::to_string(line_no) + ": '" + t +
                           "' is not a finite number");
      values.push_back(x);
      lines.push_back(line_no);
    }
  }
  return Eigen::Map<const Eigen::VectorXd>(values.data(), static_cast<Eigen::Index>(values.size()));
}

/// Values of a per-input-vertex file at the mesh's vertices.
Eigen::VectorXd values_at_vertices(const std::string& file, const Eigen::VectorXi& input_vertex,
                                   int n_vertices, int n_input_vertices) {
  const Eigen::VectorXd values = read_vertex_values(file, n_input_vertices);
  if (input_vertex.size() == 0) {
    if (n_vertices != n_input_vertices)
      throw InvalidInput(file + ": no input-vertex map and the mesh has " +
                         std::to_string(n_vertices) + " vertices, not " +
                         std::to_string(n_input_vertices));
    return values;
  }
  if (input_vertex.size() != n_vertices)
    throw InvalidInput("density: input-vertex map has " + std::to_string(input_vertex.size()) +
                       " entries for " + std::to_string(n_vertices) + " vertices");
  Eigen::VectorXd out(n_vertices);
  for (int v = 0; v < n_vertices; ++v) {
    const int i = input_vertex(v);
    if (i < 0 || i >= n_input_vertices)
      throw InvalidInput("density: vertex " + std::to_string(v) + " maps to input vertex " +
                         std::to_string(i) + ", outside [0, " + std::to_string(n_input_vertices) +
                         ")");
    out(v) = values(i);
  }
  return out;
}

/// r = 1 + alpha * exp(-d / sigma), d the geodesic distance to the nearest curve vertex.
Eigen::VectorXd feature_distance_density(const DensitySpec& spec, const Eigen::MatrixXd& V,
                                         const Eigen::MatrixXi& F, const FeatureGraph& features) {
  std::vector<int> seeds;
  for (int i = 0; i < features.curve_edges.rows(); ++i)
    for (int k = 0; k < 2; ++k) seeds.push_back(features.curve_edges(i, k));
  std::sort(seeds.begin(), seeds.end());
  seeds.erase(std::unique(seeds.begin(), seeds.end()), seeds.end());
  if (seeds.empty()) {
    log_warning("--density '" + spec.text +
                "': the mesh has no boundary or feature curves; using uniform density r = 1");
    return Eigen::VectorXd::Ones(V.rows());
  }
  const Eigen::VectorXd d = geodesic_distance(V, F, seeds);
  Eigen::VectorXd r(V.rows());
  for (int v = 0; v < V.rows(); ++v) r(v) = 1.0 + spec.alpha * std::exp(-d(v) / spec.sigma);
  return r;  // unreachable vertices: exp(-inf) = 0, r = 1
}

}  // namespace

DensitySpec parse_density_spec(const std::string& spec) {
  DensitySpec out;
  out.text = spec;
  const std::string where = "--density '" + spec + "': ";
  auto fail = [&](const std::string& what) {
    throw InvalidInput(where + what + "; " + kAcceptedForms);
  };
  const auto colon = spec.find(':');
  const std::string kind = spec.substr(0, colon);
  const std::string arg = colon == std::string::npos ? "" : spec.substr(colon + 1);
  if (kind == "uniform") {
    if (colon != std::string::npos) fail("'uniform' takes no argument");
    out.kind = DensitySpec::Kind::Uniform;
  } else if (kind == "file" || kind == "sizing") {
    if (arg.empty()) fail("PATH is missing");
    out.kind = kind == "file" ? DensitySpec::Kind::File : DensitySpec::Kind::Sizing;
    out.path = arg;
  } else if (kind == "featuredist" || kind == "curvature") {
    out.kind =
        kind == "featuredist" ? DensitySpec::Kind::FeatureDist : DensitySpec::Kind::Curvature;
    if (kind == "curvature") out.sigma = kDefaultCurvatureSigma;
    const auto comma = arg.find(',');
    const std::string alpha = arg.substr(0, comma);
    if (!parse_double(alpha, out.alpha)) fail("ALPHA must be a number");
    if (out.alpha < 0) fail("ALPHA must be >= 0");
    if (comma != std::string::npos) {
      if (!parse_double(arg.substr(comma + 1), out.sigma)) fail("SIGMA must be a number");
      if (!(out.sigma > 0)) fail("SIGMA must be > 0");
    }
  } else {
    fail("unknown density kind '" + kind + "'");
  }
  return out;
}

Eigen::VectorXd read_vertex_values(const std::string& file, int n) {
  std::vector<int> lines;
  const Eigen::VectorXd values =
      has_npy_extension(file) ? read_npy_values(file) : read_text_values(file, lines);
  if (values.size() != n)
    throw InvalidInput(file + ": has " + std::to_string(values.size()) + " values, expected " +
                       std::to_string(n) + " (one per input vertex)");
  for (int i = 0; i < n; ++i)
    if (!std::isfinite(values(i)))
      throw InvalidInput(file + (lines.empty() ? "" : ":" + std::to_string(lines[i])) + ": value " +
                         std::to_string(i) + " is not finite");
  return values;
}

Eigen::VectorXd evaluate_density(const DensitySpec& spec, const Eigen::MatrixXd& V,
                                 const Eigen::MatrixXi& F, const FeatureGraph& features,
                                 const Eigen::VectorXi& input_vertex, int n_input_vertices) {
  const int n = static_cast<int>(V.rows());
  Eigen::VectorXd r;
  switch (spec.kind) {
    case DensitySpec::Kind::Uniform:
      r = Eigen::VectorXd::Ones(n);
      break;
    case DensitySpec::Kind::File:
      r = values_at_vertices(spec.path, input_vertex, n, n_input_vertices);
      break;
    case DensitySpec::Kind::FeatureDist:
      r = feature_distance_density(spec, V, F, features);
      break;
    case DensitySpec::Kind::Curvature:
      r = curvature_density(V, F, features, spec.alpha, spec.sigma);
      break;
    case DensitySpec::Kind::Sizing: {
      const Eigen::VectorXd h = values_at_vertices(spec.path, input_vertex, n, n_input_vertices);
      r.resize(n);
      for (int v = 0; v < n; ++v) {
        if (!(h(v) > 0))
          throw InvalidInput("--density '" + spec.text + "': target edge length at vertex " +
                             std::to_string(v) + " is " + format_number(h(v)) +
                             "; sizes must be > 0");
        r(v) = 1.0 / (h(v) * h(v));
      }
      break;
    }
  }
  for (int v = 0; v < n; ++v)
    if (!(r(v) > 0) || !std::isfinite(r(v)))
      throw InvalidInput("--density '" + spec.text + "': density r at vertex " + std::to_string(v) +
                         " is " + format_number(r(v)) + "; r must be positive and finite");
  return r;
}

double scale_to_unit_min(Eigen::VectorXd& r) {
  if (r.size() == 0) return 1.0;
  const double lo = r.minCoeff();
  if (!(lo > 0) || !std::isfinite(r.maxCoeff()))
    throw InvalidInput("density: cannot scale r to min 1: min r is " + format_number(lo));
  const double factor = 1.0 / lo;
  r *= factor;
  return factor;
}

double density_integral(const Eigen::MatrixXd& V, const Eigen::MatrixXi& F,
                        const Eigen::VectorXd& r) {
  const Eigen::VectorXd area = mesh::face_areas(V, F);
  double total = 0.0;
  for (int f = 0; f < F.rows(); ++f)
    total += area(f) * (r(F(f, 0)) + r(F(f, 1)) + r(F(f, 2))) / 3.0;
  return total;
}

double lambda_for_target_quads(double n_quads, const Eigen::MatrixXd& V, const Eigen::MatrixXi& F,
                               const Eigen::VectorXd& r) {
  if (!(n_quads > 0) || !std::isfinite(n_quads))
    throw InvalidInput("target quad count " + format_number(n_quads) + " must be positive");
  const double integral = density_integral(V, F, r);
  if (!(integral > 0))
    throw InvalidInput("cannot derive lambda: the integral of r over the surface is " +
                       format_number(integral));
  return -n_quads * std::numbers::pi * std::numbers::pi / integral;
}

}  // namespace specquad::features
