#include <cmath>
#include <cstdio>

#include "specquad/report/quality_report.hpp"

namespace specquad::report {
namespace {

using Json = nlohmann::ordered_json;

/// A number, or null when it is NaN or infinite (JSON has neither).
Json number(double x) {
  return std::isfinite(x) ? Json(x) : Json(nullptr);
}

Json fraction_of(double x, double diagonal) {
  return number(diagonal > 0 ? x / diagonal : NAN);
}

Json valence_json(const ValenceFigures& v) {
  std::vector<int> all(std::max(v.histogram_interior.size(), v.histogram_boundary.size()), 0);
  for (std::size_t k = 0; k < v.histogram_interior.size(); ++k) all[k] += v.histogram_interior[k];
  for (std::size_t k = 0; k < v.histogram_boundary.size(); ++k) all[k] += v.histogram_boundary[k];
  return Json{{"valence_histogram", all},
              {"valence_histogram_interior", v.histogram_interior},
              {"valence_histogram_boundary", v.histogram_boundary},
              {"n_interior_vertices", v.n_interior_vertices},
              {"n_boundary_vertices", v.n_boundary_vertices},
              {"n_isolated_vertices", v.n_isolated_vertices},
              {"n_corner_vertices", v.n_corner_vertices},
              {"n_singularities", v.n_singularities},
              {"n_interior_singularities", v.n_interior_singularities},
              {"n_boundary_singularities", v.n_boundary_singularities},
              {"n_feature_singularities", v.n_feature_singularities},
              {"n_nonmanifold_edges", v.n_nonmanifold_edges}};
}

Json point_json(const Eigen::Vector3d& p) {
  return Json{p.x(), p.y(), p.z()};
}

Json worst_quads_json(const std::vector<WorstQuad>& worst) {
  Json out = Json::array();
  for (const WorstQuad& w : worst)
    out.push_back(Json{{"quad", w.quad},
                       {"scaled_jacobian", number(w.scaled_jacobian)},
                       {"centroid", point_json(w.centroid)}});
  return out;
}

Json shape_json(const ShapeFigures& s) {
  return Json{
      {"min_scaled_jacobian", number(s.min_scaled_jacobian)},
      {"p01_scaled_jacobian", number(s.p01_scaled_jacobian)},
      {"mean_scaled_jacobian", number(s.mean_scaled_jacobian)},
      {"fraction_scaled_jacobian_below_half", number(s.fraction_scaled_jacobian_below_half)},
      {"n_inverted_quads", s.n_inverted},
      {"fraction_inverted_quads", number(s.fraction_inverted)},
      {"min_angle_deg", number(s.min_angle_deg)},
      {"max_angle_deg", number(s.max_angle_deg)},
      {"mean_angle_deviation_deg", number(s.mean_angle_deviation_deg)},
      {"max_aspect_ratio", number(s.max_aspect_ratio)},
      {"mean_aspect_ratio", number(s.mean_aspect_ratio)},
      {"worst_quads", worst_quads_json(s.worst)}};
}

Json distance_json(const DistanceFigures& d) {
  return Json{{"bounding_box_diagonal", number(d.diagonal)},
              {"hausdorff_fraction_of_diagonal", fraction_of(d.hausdorff, d.diagonal)},
              {"hausdorff_quad_to_input_fraction_of_diagonal",
               fraction_of(d.hausdorff_quad_to_input, d.diagonal)},
              {"hausdorff_input_to_quad_fraction_of_diagonal",
               fraction_of(d.hausdorff_input_to_quad, d.diagonal)},
              {"hausdorff_quad_to_input_at", point_json(d.farthest_quad_sample)},
              {"hausdorff_input_to_quad_at", point_json(d.farthest_input_sample)},
              {"mean_distance_fraction_of_diagonal", fraction_of(d.mean_distance, d.diagonal)},
              {"distance_sample_spacing", number(d.sample_spacing)},
              {"n_quad_surface_samples", d.n_quad_samples},
              {"n_input_surface_samples", d.n_input_samples}};
}

Json alignment_json(const AlignmentFigures& a) {
  return Json{{"feature_alignment_fraction", number(a.fraction)},
              {"feature_alignment_fraction_boundary", number(a.fraction_boundary)},
              {"feature_alignment_fraction_feature", number(a.fraction_feature)},
              {"boundary_curve_length", number(a.length_boundary)},
              {"feature_curve_length", number(a.length_feature)}};
}

Json size_json(const SizeFigures& s) {
  return Json{{"size_rms_log2_ratio", number(s.rms_log2_size_ratio)},
              {"size_max_abs_log2_ratio", number(s.max_abs_log2_size_ratio)},
              {"size_constant", number(s.size_constant)}};
}

std::string line(const char* name, double value, const char* unit = "") {
  char buf[160];
  if (std::isfinite(value))
    std::snprintf(buf, sizeof buf, "  %-36s %12.6g %s\n", name, value, unit);
  else
    std::snprintf(buf, sizeof buf, "  %-36s %12s\n", name, "n/a");
  return buf;
}

}  // namespace

Json to_json(const QualityReport& r) {
  Json m{{"n_vertices", r.n_vertices},
         {"n_quads", r.n_quads},
         {"n_non_quads", r.n_non_quads},
         {"pure_quad", r.pure_quad}};
  for (const Json& part : {valence_json(r.valence), shape_json(r.shape), distance_json(r.distance),
                           alignment_json(r.alignment), size_json(r.size)})
    for (const auto& [key, value] : part.items()) m[key] = value;
  return m;
}

std::string summary_table(const QualityReport& r) {
  const DistanceFigures& d = r.distance;
  const double diag = d.diagonal > 0 ? d.diagonal : NAN;
  std::string s = "quality report\n";
  s += line("vertices", r.n_vertices);
  s += line("quads", r.n_quads);
  s += line("non-quad faces", r.n_non_quads);
  s += line("non-manifold edges", r.valence.n_nonmanifold_edges);
  s += line("singularities (interior)", r.valence.n_interior_singularities);
  s += line("singularities (boundary)", r.valence.n_boundary_singularities);
  s += line("scaled Jacobian min", r.shape.min_scaled_jacobian);
  s += line("scaled Jacobian 1st percentile", r.shape.p01_scaled_jacobian);
  s += line("scaled Jacobian mean", r.shape.mean_scaled_jacobian);
  s += line("fraction scaled Jacobian < 0.5", r.shape.fraction_scaled_jacobian_below_half);
  s += line("inverted quads", r.shape.n_inverted);
  if (!r.shape.worst.empty()) {
    const WorstQuad& w = r.shape.worst.front();
    char buf[200];
    std::snprintf(buf, sizeof buf, "  %-36s %12d at (%.6g, %.6g, %.6g), scaled Jacobian %.3g\n",
                  "worst quad (0-based)", w.quad, w.centroid.x(), w.centroid.y(), w.centroid.z(),
                  w.scaled_jacobian);
    s += buf;
  }
  s += line("angle min", r.shape.min_angle_deg, "deg");
  s += line("angle max", r.shape.max_angle_deg, "deg");
  s += line("mean |angle - 90|", r.shape.mean_angle_deviation_deg, "deg");
  s += line("aspect ratio max", r.shape.max_aspect_ratio);
  s += line("aspect ratio mean", r.shape.mean_aspect_ratio);
  s += line("Hausdorff distance", d.hausdorff / diag, "of bbox diagonal");
  {
    const bool input_side = d.hausdorff_input_to_quad >= d.hausdorff_quad_to_input;
    const Eigen::Vector3d& p = input_side ? d.farthest_input_sample : d.farthest_quad_sample;
    char buf[200];
    std::snprintf(buf, sizeof buf, "  %-36s %12s at (%.6g, %.6g, %.6g)\n", "farthest point",
                  input_side ? "input" : "quad mesh", p.x(), p.y(), p.z());
    s += buf;
  }
  s += line("mean distance", d.mean_distance / diag, "of bbox diagonal");
  s += line("feature alignment (all curves)", r.alignment.fraction, "of curve length");
  s += line("feature alignment (boundary)", r.alignment.fraction_boundary, "of curve length");
  s += line("feature alignment (feature)", r.alignment.fraction_feature, "of curve length");
  s += line("size fidelity RMS", r.size.rms_log2_size_ratio, "log2 units");
  return s;
}

}  // namespace specquad::report
