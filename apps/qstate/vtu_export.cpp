// qstate vtu: the mesh of a state (or of its nearest upstream state) with the state's arrays.

#include <deque>
#include <optional>

#include "qstate.hpp"
#include "specquad/core/errors.hpp"
#include "specquad/core/log.hpp"
#include "specquad/store/state.hpp"
#include "specquad/store/vtu.hpp"

namespace specquad::qstate {
namespace {

using store::NpyArray;
using store::StateReader;

/// The state itself if it has V and F, else the nearest input state (breadth first) that has.
std::optional<StateReader> find_mesh_state(const StateReader& state) {
  std::deque<StateReader> queue{state};
  for (int visited = 0; !queue.empty() && visited < 1000; ++visited) {
    StateReader current = std::move(queue.front());
    queue.pop_front();
    if (current.has_output("V") && current.has_output("F")) return current;
    for (const auto& in : current.manifest().at("inputs"))
      if (in.at("kind") == "state")
        queue.push_back(*current.input_state(in.at("name").get<std::string>()));
  }
  return std::nullopt;
}

Eigen::MatrixXd read_vertices(const StateReader& s) {
  const NpyArray a = s.read_array("V");
  const std::string label = (s.dir() / "V.npy").string();
  if (a.shape.size() != 2) throw InvalidInput(label + ": V is not a 2-d array");
  if (a.dtype == store::DType::Float32) return store::npy_to_matrix<float>(a).cast<double>();
  if (a.dtype != store::DType::Float64)
    throw InvalidInput(label + ": V has dtype " + store::dtype_name(a.dtype) +
                       ", expected float64");
  return store::npy_to_matrix<double>(a);
}

Eigen::MatrixXi read_faces(const StateReader& s) {
  const NpyArray a = s.read_array("F");
  const std::string label = (s.dir() / "F.npy").string();
  if (a.shape.size() != 2) throw InvalidInput(label + ": F is not a 2-d array");
  if (a.dtype == store::DType::Int64) return store::npy_to_matrix<std::int64_t>(a).cast<int>();
  if (a.dtype != store::DType::Int32)
    throw InvalidInput(label + ": F has dtype " + store::dtype_name(a.dtype) + ", expected int32");
  return store::npy_to_matrix<std::int32_t>(a);
}

}  // namespace

void export_vtu(const std::filesystem::path& dir, const std::filesystem::path& out) {
  const StateReader state(dir);
  const std::optional<StateReader> mesh = find_mesh_state(state);
  if (!mesh)
    throw InvalidInput(
        dir.string() +
        ": no V.npy and F.npy in this state or any upstream state; no mesh to write");
  const bool own_mesh = mesh->dir() == state.dir();
  const Eigen::MatrixXd V = read_vertices(*mesh);
  const Eigen::MatrixXi F = read_faces(*mesh);
  log_detail("mesh from " + mesh->dir().string() + ": " + std::to_string(V.rows()) + " vertices, " +
             std::to_string(F.rows()) + " faces");

  std::vector<store::VtuField> point_fields, cell_fields;
  for (const auto& entry : state.manifest().at("outputs")) {
    const std::string name = entry.at("name");
    if (entry.value("format", "") != "npy" || entry.contains("csr")) continue;
    if (own_mesh && (name == "V" || name == "F")) continue;
    NpyArray a = state.read_array(name);
    if (!a.shape.empty() && a.shape[0] == V.rows() && a.shape[0] > 0) {
      point_fields.push_back({name, std::move(a)});
    } else if (!a.shape.empty() && a.shape[0] == F.rows() && a.shape[0] > 0) {
      cell_fields.push_back({name, std::move(a)});
    } else {
      log_detail("skipping " + name + ": its first dimension matches neither #V = " +
                 std::to_string(V.rows()) + " nor #F = " + std::to_string(F.rows()));
    }
  }
  if (!own_mesh && mesh->has_output("r") && !state.has_output("r")) {
    NpyArray r = mesh->read_array("r");
    if (!r.shape.empty() && r.shape[0] == V.rows()) point_fields.push_back({"r", std::move(r)});
  }
  store::write_vtu(out, V, F, point_fields, cell_fields);
  export_msc_extras(state, out);
  log_info("qstate: wrote " + out.string() + " (" + std::to_string(V.rows()) + " points, " +
           std::to_string(F.rows()) + " cells, " + std::to_string(point_fields.size()) +
           " point arrays, " + std::to_string(cell_fields.size()) + " cell arrays)");
}

}  // namespace specquad::qstate
