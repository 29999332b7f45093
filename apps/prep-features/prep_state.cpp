#include "prep_state.hpp"

#include <cmath>
#include <numbers>

#include "specquad/mesh/edge_topology.hpp"

namespace specquad::prep {
namespace {

using store::Json;

Json optional_number(const std::optional<double>& x) {
  return x ? Json(*x) : Json(nullptr);
}

template <class Enum>
std::vector<std::uint8_t> as_bytes(const std::vector<Enum>& v) {
  std::vector<std::uint8_t> out(v.size());
  for (std::size_t i = 0; i < v.size(); ++i) out[i] = static_cast<std::uint8_t>(v[i]);
  return out;
}

/// Curves as a ragged array: curve_offsets (n+1, int64) into curve_vertices (int32).
void write_curves(const features::FeatureGraph& g, store::StateWriter& state) {
  std::vector<std::int64_t> offsets{0};
  std::vector<std::int32_t> vertices;
  for (const auto& c : g.curves) {
    vertices.insert(vertices.end(), c.begin(), c.end());
    offsets.push_back(static_cast<std::int64_t>(vertices.size()));
  }
  state.write_array("curve_offsets", store::vector_to_npy(offsets));
  state.write_array("curve_vertices", store::vector_to_npy(vertices));
  state.write_array("curve_kind", store::vector_to_npy(as_bytes(g.curve_kind)));
}

Json clean_report_json(const mesh::CleanMeshReport& r) {
  return Json{{"dropped_unreferenced_vertices", r.dropped_unreferenced_vertices},
              {"merged_coincident_vertices", r.merged_coincident_vertices},
              {"dropped_degenerate_faces", r.dropped_degenerate_faces},
              {"dropped_duplicate_faces", r.dropped_duplicate_faces},
              {"flipped_faces", r.flipped_faces},
              {"triangulated_polygons", r.triangulated_polygons},
              {"triangles_from_polygons", r.triangles_from_polygons},
              {"dropped_small_parts", r.dropped_small_parts},
              {"changes", r.changes}};
}

void fill_metrics(const PreparedSurface& s, Json& m) {
  const auto& g = s.features;
  int n_boundary_edges = 0;
  for (auto k : g.edge_kind) n_boundary_edges += (k == features::CurveKind::Boundary);
  int n_boundary_curves = 0;
  for (auto k : g.curve_kind) n_boundary_curves += (k == features::CurveKind::Boundary);
  m["n_input_vertices"] = s.n_input_vertices;
  m["n_input_faces"] = s.clean_report.input_polygons;
  m["n_vertices"] = s.V.rows();
  m["n_faces"] = s.F.rows();
  m["euler_characteristic"] = mesh::euler_characteristic(s.F, static_cast<int>(s.V.rows()));
  m["n_boundary_loops"] = g.n_boundary_loops;
  m["n_feature_curves"] = g.n_curves();
  m["n_boundary_curves"] = n_boundary_curves;
  m["n_corners"] = g.corners.size();
  m["n_feature_edges"] = g.n_feature_edges();
  m["n_boundary_edges"] = n_boundary_edges;
  m["n_sharp_edges_detected"] = s.feature_report.n_sharp_edges;
  m["n_user_edges"] = s.feature_report.n_user_edges;
  m["n_fragments_removed"] = s.feature_report.n_fragments_removed;
  m["n_fragment_edges_removed"] = s.feature_report.n_fragment_edges_removed;
  m["removed_fragment_length"] = s.feature_report.removed_fragment_length;
  m["n_short_features_removed"] = s.prune_report.n_curves_removed;
  m["n_close_features_removed"] = s.close_report.n_curves_removed;
  m["n_small_region_curves_removed"] = s.region_report.n_curves_removed;
  m["n_corners_thinned"] = s.corner_report.n_removed;
  m["short_feature_length_removed"] = s.prune_report.length_removed;
  m["lambda"] = s.lambda;
  m["lambda_source"] = s.lambda_source;
  m["target_quads"] = s.target_quads;
  m["requested_quads"] = s.requested_quads;
  m["layout_levels"] = s.layout_levels;
  m["quad_edge_length"] = std::numbers::pi / std::sqrt(-s.lambda);
  m["density_scale"] = s.density_scale;
  m["density_integral"] = s.density_integral;
  m["density_min"] = s.r.minCoeff();
  m["density_max"] = s.r.maxCoeff();
  m["refined_from_vertices"] = s.refined_from_vertices;
  m["refined_from_faces"] = s.refined_from_faces;
  m["n_tube_seams"] = s.n_tube_seams;
  m["n_disk_seams"] = s.n_disk_seams;
  m["refine_method"] = s.refine_method;
  m["sliver_area_fraction"] = s.sliver_area_fraction;
  m["n_remesh_vertices"] = s.n_remesh_vertices;
  m["n_refine_splits"] = s.n_refine_splits;
  m["n_refine_flips"] = s.n_refine_flips;
  m["min_angle_before_deg"] = s.min_angle_before_deg;
  m["min_angle_deg"] = s.min_angle_deg;
  m["normalise_scale"] = s.transform.scale;
  m["normalise_center"] = {s.transform.center.x(), s.transform.center.y(), s.transform.center.z()};
  m["mesh_changes"] = clean_report_json(s.clean_report);
}

}  // namespace

Json parameters_json(const PrepOptions& o, const std::string& mesh_path,
                     const std::string& features_path) {
  return Json{{"mesh", mesh_path},
              {"features", features_path.empty() ? Json(nullptr) : Json(features_path)},
              {"repair", o.repair},
              {"feature_angle", o.feature_angle},
              {"corner_angle", o.corner_angle},
              {"min_fragment_length", o.min_fragment_length},
              {"min_feature_quads", o.min_feature_quads},
              {"min_feature_separation", o.min_feature_separation},
              {"min_region_quads", o.min_region_quads},
              {"corner_window", o.corner_window},
              {"density", o.density},
              {"lambda", optional_number(o.lambda)},
              {"target_quads", optional_number(o.target_quads)},
              {"tube_seams", o.tube_seams},
              {"disk_seams", o.disk_seams},
              {"layout_levels", o.layout_levels},
              {"refine", o.refine},
              {"refine_mu", o.refine_mu},
              {"max_vertices", o.max_vertices}};
}

void write_prep_state(const PreparedSurface& s, store::StateWriter& state) {
  const auto& g = s.features;
  state.write_array("V", store::matrix_to_npy<double>(s.V));
  state.write_array("F", store::matrix_to_npy<std::int32_t>(s.F));
  state.write_array("r", store::matrix_to_npy<double>(s.r));
  state.write_array("input_vertex", store::matrix_to_npy<std::int32_t>(s.input_vertex));
  state.write_array("vertex_tag", store::vector_to_npy(g.vertex_tag));
  state.write_array("vertex_curve", store::matrix_to_npy<std::int32_t>(g.vertex_curve));
  state.write_array("curve_edges", store::matrix_to_npy<std::int32_t>(g.curve_edges));
  state.write_array("curve_edge_curve", store::matrix_to_npy<std::int32_t>(g.edge_curve));
  state.write_array("curve_edge_kind", store::vector_to_npy(as_bytes(g.edge_kind)));
  std::vector<std::int32_t> corners(g.corners.begin(), g.corners.end());
  state.write_array("corners", store::vector_to_npy(corners));
  write_curves(g, state);
  state.write_array("transform", store::matrix_to_npy<double>(s.transform.to_normalised()));
  fill_metrics(s, state.metrics());
}

}  // namespace specquad::prep
