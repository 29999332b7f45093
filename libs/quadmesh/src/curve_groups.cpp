#include "curve_groups.hpp"

#include <algorithm>
#include <map>

namespace specquad::quadmesh::detail {
namespace {

void sort_unique(std::vector<int>& v) {
  std::sort(v.begin(), v.end());
  v.erase(std::unique(v.begin(), v.end()), v.end());
}

}  // namespace

std::vector<CurveGroup> curve_groups(const QuadMesh& mesh) {
  std::map<int, CurveGroup> by_id;
  for (Eigen::Index e = 0; e < mesh.curve_edges.rows(); ++e) {
    const int id = mesh.curve_edge_curve(e);
    CurveGroup& g = by_id[id];
    g.id = id;
    g.kind = mesh.curve_kind[static_cast<std::size_t>(id)];
    g.edges.push_back(static_cast<int>(e));
    g.vertices.push_back(mesh.curve_edges(e, 0));
    g.vertices.push_back(mesh.curve_edges(e, 1));
  }
  std::vector<CurveGroup> groups;
  for (auto& [id, g] : by_id) {
    sort_unique(g.vertices);
    groups.push_back(std::move(g));
  }
  return groups;
}

std::string curve_name(const CurveGroup& group) {
  return (group.kind == CurveKind::Feature ? "feature_" : "boundary_") + std::to_string(group.id);
}

std::vector<int> sorted_corners(const QuadMesh& mesh) {
  std::vector<int> corners(mesh.corners.data(), mesh.corners.data() + mesh.corners.size());
  sort_unique(corners);
  return corners;
}

}  // namespace specquad::quadmesh::detail
