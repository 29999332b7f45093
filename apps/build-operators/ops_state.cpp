#include "ops_state.hpp"

namespace specquad::operators {
namespace {

std::vector<int> as_int_vector(const store::NpyArray& a) {
  const Eigen::VectorXi v = store::npy_to_matrix<std::int32_t>(a).reshaped();
  return {v.data(), v.data() + v.size()};
}

void write_constraints(const CurveConstraints& c, store::StateWriter& state) {
  state.write_csr("B", c.B);
  state.write_array("C", store::matrix_to_npy<double>(c.C));
  std::vector<std::int32_t> vertex(c.vertex.begin(), c.vertex.end());
  std::vector<std::uint8_t> kind;
  for (auto k : c.kind) kind.push_back(static_cast<std::uint8_t>(k));
  state.write_array("constraint_vertex", store::vector_to_npy(vertex));
  state.write_array("constraint_kind", store::vector_to_npy(kind));
  state.write_array("constraint_normal", store::matrix_to_npy<double>(c.normal));
}

void fill_metrics(const Operators& ops, const OperatorInput& in, store::Json& m) {
  const auto& s = ops.stencils;
  const auto& c = ops.constraints;
  m["lambda"] = in.lambda;
  m["n_vertices"] = in.V.rows();
  m["n_faces"] = in.F.rows();
  m["nnz_laplacian"] = ops.L.nonZeros();
  m["nnz_stencils"] = s.Du.nonZeros();
  m["n_constraints"] = c.B.rows();
  m["n_candidate_constraints"] = c.n_candidate_rows;
  m["n_dropped_constraints"] = c.n_dropped;
  m["n_constrained_vertices"] = c.n_constrained_vertices;
  m["n_corners"] = c.n_corners;
  m["n_enlarged_stencils"] = s.n_enlarged;
  m["n_ill_conditioned_stencils"] = s.n_ill_conditioned;
  m["stencil_condition_max"] = s.max_condition;
  m["stencil_rings_max"] = ops.stencil_rings.size() ? ops.stencil_rings.maxCoeff() : 0;
  m["curve_fit_points_min"] = s.curve_fit_points_min;
  m["curve_fit_points_mean"] = s.curve_fit_points_mean;
  m["curve_fit_points_max"] = s.curve_fit_points_max;
  m["n_clamped_cotangents"] = ops.cot.n_clamped;
  m["vertex_area_min"] = ops.cot.vertex_area.size() ? ops.cot.vertex_area.minCoeff() : 0.0;
}

}  // namespace

OperatorInput read_prep_state(const store::StateReader& prep) {
  OperatorInput in;
  in.V = store::npy_to_matrix<double>(prep.read_array("V"));
  in.F = store::npy_to_matrix<std::int32_t>(prep.read_array("F"));
  in.r = store::npy_to_vector<double>(prep.read_array("r"));
  in.curves.curve_edges = store::npy_to_matrix<std::int32_t>(prep.read_array("curve_edges"));
  if (in.curves.curve_edges.size() == 0) in.curves.curve_edges.resize(0, 2);
  in.curves.corners = as_int_vector(prep.read_array("corners"));
  in.lambda = prep.metrics().at("lambda").get<double>();
  return in;
}

store::Json parameters_json(const OperatorOptions& o) {
  return store::Json{{"mass", o.mass == MassLumping::Voronoi ? "voronoi" : "barycentric"},
                     {"max_stencil_condition", o.stencil.max_condition},
                     {"max_stencil_rings", o.stencil.max_rings},
                     {"curve_fit_degree", o.stencil.curve_fit_degree},
                     {"curve_fit_points", o.stencil.curve_fit_points},
                     {"curve_fit_radius", o.stencil.curve_fit_radius},
                     {"dependence_tolerance", o.constraints.dependence_tolerance}};
}

void write_ops_state(const Operators& ops, const OperatorInput& in, store::StateWriter& state) {
  const auto n = static_cast<std::int64_t>(in.V.rows());
  state.write_csr("L", ops.L);
  state.write_csr("W", ops.cot.W);
  state.write_array("mass", store::matrix_to_npy<double>(ops.mass));
  state.write_array("vertex_area", store::matrix_to_npy<double>(ops.cot.vertex_area));
  const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> frames = ops.frames;
  state.write_array("frames", store::make_npy<double>(frames.data(), {n, 3, 3}));
  state.write_array("angle_scale", store::matrix_to_npy<double>(ops.angle_scale));
  state.write_array("stencil_rings", store::matrix_to_npy<std::int32_t>(ops.stencil_rings));
  state.write_csr("Du", ops.stencils.Du);
  state.write_csr("Dv", ops.stencils.Dv);
  state.write_csr("Duu", ops.stencils.Duu);
  state.write_csr("Duv", ops.stencils.Duv);
  state.write_csr("Dvv", ops.stencils.Dvv);
  write_constraints(ops.constraints, state);
  fill_metrics(ops, in, state.metrics());
}

}  // namespace specquad::operators
