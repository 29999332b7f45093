// Abaqus input (.inp) output of the quad mesh: nodes, S4 shells, and node and element sets per
// curve and for the corners.

#include <algorithm>
#include <cctype>
#include <map>
#include <sstream>

#include "curve_groups.hpp"
#include "export_check.hpp"
#include "number_text.hpp"
#include "specquad/quadmesh/quad_export.hpp"

namespace specquad::quadmesh {
namespace {

constexpr int kIdsPerLine = 16;  // Abaqus' limit for set data lines

using EdgeKey = std::pair<int, int>;

EdgeKey edge_key(int a, int b) {
  return {std::min(a, b), std::max(a, b)};
}

/// Every undirected mesh edge -> the quads that have it.
std::map<EdgeKey, std::vector<int>> edge_quads(const Eigen::MatrixXi& Q) {
  std::map<EdgeKey, std::vector<int>> quads;
  for (Eigen::Index q = 0; q < Q.rows(); ++q)
    for (int k = 0; k < 4; ++k)
      quads[edge_key(Q(q, k), Q(q, (k + 1) % 4))].push_back(static_cast<int>(q));
  return quads;
}

std::string upper(std::string s) {
  for (char& c : s) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return s;
}

/// A set keyword line and its 0-based `ids` written 1-based, kIdsPerLine to a line; nothing for
/// an empty set.
void write_set(std::ostream& out, const std::string& keyword, std::vector<int> ids) {
  if (ids.empty()) return;
  std::sort(ids.begin(), ids.end());
  ids.erase(std::unique(ids.begin(), ids.end()), ids.end());
  out << keyword << '\n';
  for (std::size_t i = 0; i < ids.size(); ++i) {
    out << ids[i] + 1;
    out << (i % kIdsPerLine == kIdsPerLine - 1 || i + 1 == ids.size() ? "\n" : ", ");
  }
}

void write_nodes_and_elements(std::ostream& out, const QuadMesh& mesh) {
  if (mesh.V.rows() > 0) out << "*NODE\n";
  for (Eigen::Index v = 0; v < mesh.V.rows(); ++v)
    out << v + 1 << ", " << detail::g17(mesh.V(v, 0)) << ", " << detail::g17(mesh.V(v, 1)) << ", "
        << detail::g17(mesh.V(v, 2)) << '\n';
  if (mesh.Q.rows() == 0) return;
  out << "*ELEMENT, TYPE=S4, ELSET=SURFACE\n";
  for (Eigen::Index q = 0; q < mesh.Q.rows(); ++q)
    out << q + 1 << ", " << mesh.Q(q, 0) + 1 << ", " << mesh.Q(q, 1) + 1 << ", " << mesh.Q(q, 2) + 1
        << ", " << mesh.Q(q, 3) + 1 << '\n';
}

void write_curve_sets(std::ostream& out, const QuadMesh& mesh) {
  const auto quads = edge_quads(mesh.Q);
  for (const detail::CurveGroup& g : detail::curve_groups(mesh)) {
    const std::string name = upper(detail::curve_name(g));
    write_set(out, "*NSET, NSET=" + name, g.vertices);
    std::vector<int> elements;
    for (const int e : g.edges) {
      const auto it = quads.find(edge_key(mesh.curve_edges(e, 0), mesh.curve_edges(e, 1)));
      if (it != quads.end()) elements.insert(elements.end(), it->second.begin(), it->second.end());
    }
    write_set(out, "*ELSET, ELSET=" + name + "_ELEMENTS", elements);
  }
}

}  // namespace

std::string quad_inp(const QuadMesh& mesh) {
  detail::validate_for_export(mesh);
  std::ostringstream out;
  out << "*HEADING\nspecquad quad mesh: " << mesh.V.rows() << " vertices, " << mesh.Q.rows()
      << " quads\n";
  write_nodes_and_elements(out, mesh);
  write_curve_sets(out, mesh);
  write_set(out, "*NSET, NSET=CORNERS", detail::sorted_corners(mesh));
  return out.str();
}

}  // namespace specquad::quadmesh
