#include "state_inputs.hpp"

#include <deque>

#include "specquad/core/errors.hpp"

namespace specquad::render_app {
namespace {

std::vector<int> int_vector(const store::NpyArray& a) {
  const Eigen::VectorXi v = store::npy_to_vector<std::int32_t>(a);
  return {v.data(), v.data() + v.size()};
}

std::vector<int> byte_vector(const store::NpyArray& a) {
  const auto v = store::npy_to_vector<std::uint8_t>(a);
  return {v.data(), v.data() + v.size()};
}

std::vector<std::vector<Eigen::Vector3d>> read_arcs(const store::StateReader& msc) {
  const auto offsets = store::npy_to_vector<std::int64_t>(msc.read_array("arc_offsets"));
  const Eigen::MatrixXd points = store::npy_to_matrix<double>(msc.read_array("arc_points"));
  std::vector<std::vector<Eigen::Vector3d>> arcs;
  for (Eigen::Index a = 0; a + 1 < offsets.size(); ++a) {
    if (offsets[a] < 0 || offsets[a + 1] < offsets[a] || offsets[a + 1] > points.rows())
      throw InvalidInput(msc.dir().string() + ": arc_offsets[" + std::to_string(a) +
                         "] is out of range of arc_points");
    auto& arc = arcs.emplace_back();
    for (auto p = offsets[a]; p < offsets[a + 1]; ++p) arc.push_back(points.row(p).transpose());
  }
  return arcs;
}

}  // namespace

store::StateReader prep_of(const store::StateReader& state) {
  if (state.stage() == "prep-features") return state;
  auto prep = state.find_upstream("prep-features");
  if (!prep) throw InvalidInput(state.dir().string() + ": no prep-features state upstream of it");
  return *prep;
}

Surface read_surface(const store::StateReader& prep) {
  Surface s;
  s.V = store::npy_to_matrix<double>(prep.read_array("V"));
  s.F = store::npy_to_matrix<std::int32_t>(prep.read_array("F"));
  s.r = store::npy_to_vector<double>(prep.read_array("r"));
  s.curve_edges = store::npy_to_matrix<std::int32_t>(prep.read_array("curve_edges"));
  const std::string label = prep.dir().string() + ": ";
  if (s.V.cols() != 3 || s.F.cols() != 3) throw InvalidInput(label + "V or F is not n x 3");
  if (s.F.size() && (s.F.minCoeff() < 0 || s.F.maxCoeff() >= s.V.rows()))
    throw InvalidInput(label + "F has a vertex index out of range");
  if (s.r.size() != s.V.rows()) throw InvalidInput(label + "r does not have one value per vertex");
  if (s.curve_edges.size() &&
      (s.curve_edges.minCoeff() < 0 || s.curve_edges.maxCoeff() >= s.V.rows()))
    throw InvalidInput(label + "curve_edges has a vertex index out of range");
  return s;
}

Eigen::VectorXd read_f(const store::StateReader& state, Eigen::Index n_vertices) {
  Eigen::VectorXd f = store::npy_to_vector<double>(state.read_array("f"));
  if (f.size() != n_vertices)
    throw InvalidInput(state.dir().string() + ": f has " + std::to_string(f.size()) +
                       " values, the prep mesh " + std::to_string(n_vertices) + " vertices");
  return f;
}

Complex read_complex(const store::StateReader& msc) {
  Complex c;
  c.node_position = store::npy_to_matrix<double>(msc.read_array("node_position"));
  c.node_type = byte_vector(msc.read_array("node_type"));
  c.arcs = read_arcs(msc);
  c.arc_descending = byte_vector(msc.read_array("arc_descending"));
  c.sector_cell = int_vector(msc.read_array("sector_cell"));
  c.n_cells = static_cast<int>(msc.read_array("cell_kind").size());
  if (static_cast<Eigen::Index>(c.node_type.size()) != c.node_position.rows() ||
      c.arc_descending.size() != c.arcs.size())
    throw InvalidInput(msc.dir().string() + ": node or arc arrays disagree in length");
  return c;
}

std::string model_name(const store::StateReader& state) {
  std::filesystem::path dir = std::filesystem::absolute(state.dir()).lexically_normal();
  if (!dir.has_filename()) dir = dir.parent_path();
  return dir.parent_path().filename().string();
}

std::optional<double> find_lambda(const store::StateReader& state) {
  std::deque<store::StateReader> queue{state};
  while (!queue.empty()) {
    const store::StateReader s = queue.front();
    queue.pop_front();
    const auto& m = s.metrics();
    if (m.contains("lambda") && m["lambda"].is_number()) return m["lambda"].get<double>();
    for (const auto& in : s.manifest().at("inputs"))
      if (in.at("kind") == "state")
        if (auto up = s.input_state(in.at("name").get<std::string>())) queue.push_back(*up);
  }
  return std::nullopt;
}

}  // namespace specquad::render_app
