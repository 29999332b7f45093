// qstate vtu for an msc state: besides OUT (the mesh with f and the manifold labels), the nodes and
// the arcs go to OUT's siblings <stem>.nodes.vtu (points: node_type, node_valence, node_curve) and
// <stem>.arcs.vtu (line segments: arc id, arc_descending), to open together in ParaView.
#include <Eigen/Core>

#include "qstate.hpp"
#include "specquad/core/log.hpp"
#include "specquad/store/state.hpp"
#include "specquad/store/vtu.hpp"

namespace specquad::qstate {
namespace {

std::filesystem::path sibling(const std::filesystem::path& out, const std::string& what) {
  return out.parent_path() / (out.stem().string() + "." + what + ".vtu");
}

void write_nodes(const store::StateReader& s, const std::filesystem::path& file) {
  const Eigen::MatrixXd P = store::npy_to_matrix<double>(s.read_array("node_position"));
  Eigen::MatrixXi cells(P.rows(), 1);
  for (Eigen::Index i = 0; i < P.rows(); ++i) cells(i, 0) = static_cast<int>(i);
  store::write_vtu(file, P, cells, {},
                   {{"node_type", s.read_array("node_type")},
                    {"node_valence", s.read_array("node_valence")},
                    {"node_curve", s.read_array("node_curve")}});
}

void write_arcs(const store::StateReader& s, const std::filesystem::path& file) {
  const Eigen::MatrixXd P = store::npy_to_matrix<double>(s.read_array("arc_points"));
  const store::NpyArray offsets = s.read_array("arc_offsets");
  const store::NpyArray descending = s.read_array("arc_descending");
  const std::int64_t* off = offsets.as<std::int64_t>();
  const std::uint8_t* desc = descending.as<std::uint8_t>();
  std::vector<std::array<int, 2>> segments;
  std::vector<std::int32_t> arc_id;
  std::vector<std::uint8_t> arc_desc;
  for (std::int64_t a = 0; a + 1 < offsets.size(); ++a)
    for (std::int64_t p = off[a]; p + 1 < off[a + 1]; ++p) {
      segments.push_back({static_cast<int>(p), static_cast<int>(p + 1)});
      arc_id.push_back(static_cast<std::int32_t>(a));
      arc_desc.push_back(desc[a]);
    }
  Eigen::MatrixXi E(static_cast<Eigen::Index>(segments.size()), 2);
  for (std::size_t k = 0; k < segments.size(); ++k) E.row(k) << segments[k][0], segments[k][1];
  store::write_vtu(
      file, P, E, {},
      {{"arc", store::vector_to_npy(arc_id)}, {"arc_descending", store::vector_to_npy(arc_desc)}});
}

}  // namespace

bool export_msc_extras(const store::StateReader& s, const std::filesystem::path& out) {
  if (!s.has_output("node_position") || !s.has_output("arc_points")) return false;
  write_nodes(s, sibling(out, "nodes"));
  write_arcs(s, sibling(out, "arcs"));
  log_info("qstate: wrote " + sibling(out, "nodes").string() + " and " +
           sibling(out, "arcs").string() + " (the complex's nodes and arcs)");
  return true;
}

}  // namespace specquad::qstate
