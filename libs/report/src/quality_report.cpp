#include "specquad/report/quality_report.hpp"

#include <chrono>

#include "specquad/core/errors.hpp"

namespace specquad::report {
namespace {

/// Times consecutive groups of figures into QualityReport::timings.
class GroupClock {
 public:
  explicit GroupClock(QualityReport& r) : report_(r) {}
  void lap(const std::string& name) {
    const auto now = std::chrono::steady_clock::now();
    report_.timings.emplace_back(name, std::chrono::duration<double>(now - last_).count());
    last_ = now;
  }

 private:
  QualityReport& report_;
  std::chrono::steady_clock::time_point last_ = std::chrono::steady_clock::now();
};

void check_non_quads(const Polygons& faces, Eigen::Index n_vertices) {
  for (std::size_t i = 0; i < faces.size(); ++i) {
    if (faces[i].size() < 3)
      throw InvalidInput("quad mesh: non-quad face " + std::to_string(i) + " has < 3 vertices");
    for (int v : faces[i])
      if (v < 0 || v >= n_vertices)
        throw InvalidInput("quad mesh: non-quad face " + std::to_string(i) +
                           " has a vertex index out of range");
  }
}

}  // namespace

QualityReport quality_report(const quadmesh::QuadMesh& quads, const SurfaceReference& input,
                             const Polygons& non_quads) {
  quadmesh::validate(quads);
  validate(input);
  check_non_quads(non_quads, quads.V.rows());
  QualityReport r;
  GroupClock clock(r);
  r.n_vertices = static_cast<int>(quads.V.rows());
  r.n_quads = static_cast<int>(quads.Q.rows());
  r.n_non_quads = static_cast<int>(non_quads.size());
  r.pure_quad = non_quads.empty();
  const Polygons faces = all_faces(quads.Q, non_quads);
  const EdgeList edges = mesh_edges(faces);
  r.valence =
      valence_figures(r.n_vertices, edges, quads.corners, quads.vertex_curve, quads.curve_kind);
  clock.lap("valence_seconds");
  r.shape = shape_figures(quads.V, quads.Q);
  clock.lap("shape_seconds");
  const TriangleQuery input_query(input.V, input.F);
  Eigen::MatrixXd TV;
  Eigen::MatrixXi TF;
  face_fan_triangles(quads.V, faces, TV, TF);
  const TriangleQuery quad_query(std::move(TV), std::move(TF));
  clock.lap("search_trees_seconds");
  r.distance = distance_figures(quad_query, input_query, mean_edge_length(input.V, input.F));
  clock.lap("distance_seconds");
  r.alignment = feature_alignment(quads.V, edges, input);
  clock.lap("alignment_seconds");
  r.size = size_fidelity(quads.V, quads.Q, input, input_query);
  clock.lap("size_seconds");
  return r;
}

}  // namespace specquad::report
