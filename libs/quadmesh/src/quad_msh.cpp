// Gmsh MSH 4.1 ASCII output of the quad mesh: one surface, one curve per curve id, one point per
// corner, with physical groups and nodes classified on the entity they lie on.

#include <algorithm>
#include <map>
#include <sstream>

#include "curve_groups.hpp"
#include "export_check.hpp"
#include "number_text.hpp"
#include "specquad/quadmesh/quad_export.hpp"

namespace specquad::quadmesh {
namespace {

using detail::CurveGroup;
using detail::g17;

constexpr int kLine = 1, kQuad = 3, kPoint = 15;  // MSH element types

/// The geometric entities of the file: groups[i] is curve tag i + 1, corners[i] point tag i + 1.
struct Model {
  const QuadMesh& mesh;
  std::vector<CurveGroup> groups;
  std::vector<int> corners;
};

/// The entity a node is listed in.
struct Where {
  int dim = 2;
  int tag = 1;
};

std::vector<Where> classify_nodes(const Model& m) {
  std::vector<Where> where(static_cast<std::size_t>(m.mesh.V.rows()));
  for (std::size_t g = m.groups.size(); g-- > 0;)  // lowest curve id wins
    for (const int v : m.groups[g].vertices) where[v] = {1, static_cast<int>(g) + 1};
  for (std::size_t c = 0; c < m.corners.size(); ++c)
    where[m.corners[c]] = {0, static_cast<int>(c) + 1};
  return where;
}

/// "minX minY minZ maxX maxY maxZ" of the vertices `ids` (all zero for none).
template <class Ids>
std::string box_text(const Eigen::MatrixXd& V, const Ids& ids) {
  Eigen::RowVector3d lo = Eigen::RowVector3d::Zero(), hi = Eigen::RowVector3d::Zero();
  bool first = true;
  for (const auto v : ids) {
    const Eigen::RowVector3d p = V.row(v);
    lo = first ? p : Eigen::RowVector3d(lo.cwiseMin(p));
    hi = first ? p : Eigen::RowVector3d(hi.cwiseMax(p));
    first = false;
  }
  std::ostringstream out;
  out << g17(lo(0)) << ' ' << g17(lo(1)) << ' ' << g17(lo(2)) << ' ' << g17(hi(0)) << ' '
      << g17(hi(1)) << ' ' << g17(hi(2));
  return out.str();
}

std::string point_text(const Eigen::MatrixXd& V, int v) {
  return g17(V(v, 0)) + ' ' + g17(V(v, 1)) + ' ' + g17(V(v, 2));
}

void write_physical_names(std::ostream& out, const Model& m) {
  const bool has_corners = !m.corners.empty();
  out << "$PhysicalNames\n" << m.groups.size() + 1 + (has_corners ? 1 : 0) << '\n';
  if (has_corners) out << "0 1 \"corners\"\n";
  for (std::size_t g = 0; g < m.groups.size(); ++g)
    out << "1 " << g + 1 << " \"" << detail::curve_name(m.groups[g]) << "\"\n";
  out << "2 1 \"surface\"\n$EndPhysicalNames\n";
}

/// The curve's end points that are corners as signed point tags: the start (a corner that only
/// begins an edge of the curve) first and positive, then the end, negative. Gmsh takes the first
/// as the curve's begin point and the second as its end point.
std::vector<int> bounding_points(const Model& m, const CurveGroup& g) {
  std::map<int, int> degree, starts;
  for (const int e : g.edges) {
    ++degree[m.mesh.curve_edges(e, 0)];
    ++degree[m.mesh.curve_edges(e, 1)];
    ++starts[m.mesh.curve_edges(e, 0)];
  }
  std::vector<int> begin, end;
  for (std::size_t c = 0; c < m.corners.size(); ++c) {
    const auto d = degree.find(m.corners[c]);
    if (d == degree.end() || d->second != 1) continue;
    const int tag = static_cast<int>(c) + 1;
    if (starts.count(m.corners[c]) > 0)
      begin.push_back(tag);
    else
      end.push_back(-tag);
  }
  begin.insert(begin.end(), end.begin(), end.end());
  return begin;
}

void write_entities(std::ostream& out, const Model& m) {
  const Eigen::MatrixXd& V = m.mesh.V;
  out << "$Entities\n" << m.corners.size() << ' ' << m.groups.size() << " 1 0\n";
  for (std::size_t c = 0; c < m.corners.size(); ++c)
    out << c + 1 << ' ' << point_text(V, m.corners[c]) << " 1 1\n";
  std::vector<int> boundary;
  for (std::size_t g = 0; g < m.groups.size(); ++g) {
    const std::vector<int> ends = bounding_points(m, m.groups[g]);
    out << g + 1 << ' ' << box_text(V, m.groups[g].vertices) << " 1 " << g + 1 << ' '
        << ends.size();
    for (const int t : ends) out << ' ' << t;
    out << '\n';
    if (m.groups[g].kind == CurveKind::Boundary) boundary.push_back(static_cast<int>(g) + 1);
  }
  std::vector<Eigen::Index> all(static_cast<std::size_t>(V.rows()));
  for (Eigen::Index v = 0; v < V.rows(); ++v) all[v] = v;
  out << "1 " << box_text(V, all) << " 1 1 " << boundary.size();
  for (const int t : boundary) out << ' ' << t;
  out << "\n$EndEntities\n";
}

void write_node_block(std::ostream& out, const Eigen::MatrixXd& V, Where entity,
                      const std::vector<int>& nodes) {
  out << entity.dim << ' ' << entity.tag << " 0 " << nodes.size() << '\n';
  for (const int v : nodes) out << v + 1 << '\n';
  for (const int v : nodes) out << point_text(V, v) << '\n';
}

void write_nodes(std::ostream& out, const Model& m) {
  const std::vector<Where> where = classify_nodes(m);
  std::map<std::pair<int, int>, std::vector<int>> blocks;  // (dim, tag) -> nodes, increasing
  for (std::size_t v = 0; v < where.size(); ++v)
    blocks[{where[v].dim, where[v].tag}].push_back(static_cast<int>(v));
  const auto n = m.mesh.V.rows();
  out << "$Nodes\n" << blocks.size() << ' ' << n << ' ' << (n > 0 ? 1 : 0) << ' ' << n << '\n';
  for (const auto& [entity, nodes] : blocks)
    write_node_block(out, m.mesh.V, {entity.first, entity.second}, nodes);
  out << "$EndNodes\n";
}

void write_elements(std::ostream& out, const Model& m) {
  const QuadMesh& mesh = m.mesh;
  const std::size_t blocks = (mesh.Q.rows() > 0 ? 1 : 0) + m.groups.size() + m.corners.size();
  const auto total =
      static_cast<std::size_t>(mesh.Q.rows() + mesh.curve_edges.rows()) + m.corners.size();
  out << "$Elements\n"
      << blocks << ' ' << total << ' ' << (total > 0 ? 1 : 0) << ' ' << total << '\n';
  std::size_t tag = 1;
  if (mesh.Q.rows() > 0) out << "2 1 " << kQuad << ' ' << mesh.Q.rows() << '\n';
  for (Eigen::Index q = 0; q < mesh.Q.rows(); ++q, ++tag)
    out << tag << ' ' << mesh.Q(q, 0) + 1 << ' ' << mesh.Q(q, 1) + 1 << ' ' << mesh.Q(q, 2) + 1
        << ' ' << mesh.Q(q, 3) + 1 << '\n';
  for (std::size_t g = 0; g < m.groups.size(); ++g) {
    out << "1 " << g + 1 << ' ' << kLine << ' ' << m.groups[g].edges.size() << '\n';
    for (const int e : m.groups[g].edges)
      out << tag++ << ' ' << mesh.curve_edges(e, 0) + 1 << ' ' << mesh.curve_edges(e, 1) + 1
          << '\n';
  }
  for (std::size_t c = 0; c < m.corners.size(); ++c)
    out << "0 " << c + 1 << ' ' << kPoint << " 1\n" << tag++ << ' ' << m.corners[c] + 1 << '\n';
  out << "$EndElements\n";
}

}  // namespace

std::string quad_msh(const QuadMesh& mesh) {
  detail::validate_for_export(mesh);
  const Model m{mesh, detail::curve_groups(mesh), detail::sorted_corners(mesh)};
  std::ostringstream out;
  out << "$MeshFormat\n4.1 0 8\n$EndMeshFormat\n";
  write_physical_names(out, m);
  write_entities(out, m);
  write_nodes(out, m);
  write_elements(out, m);
  return out.str();
}

}  // namespace specquad::quadmesh
