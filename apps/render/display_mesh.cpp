#include "display_mesh.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "specquad/core/errors.hpp"

namespace specquad::render_app {
namespace {

/// An OBJ's feature edges: faces meeting at more than this angle (degrees), as prep-features.
constexpr double kObjFeatureAngleDeg = 30;

/// Number of faces on each undirected edge.
std::map<std::array<int, 2>, int> edge_face_counts(const DisplayMesh& m) {
  std::map<std::array<int, 2>, int> count;
  for (const auto& f : m.faces)
    for (std::size_t k = 0; k < f.size(); ++k) {
      const int a = f[k], b = f[(k + 1) % f.size()];
      ++count[{std::min(a, b), std::max(a, b)}];
    }
  return count;
}

std::vector<std::array<int, 2>> boundary_edges(const DisplayMesh& m) {
  std::vector<std::array<int, 2>> out;
  for (const auto& [e, n] : edge_face_counts(m))
    if (n == 1) out.push_back(e);
  return out;
}

/// Newell's normal of a polygon (length twice its area for a planar one).
Eigen::Vector3d polygon_normal(const DisplayMesh& m, const std::vector<int>& f) {
  Eigen::Vector3d n = Eigen::Vector3d::Zero();
  for (std::size_t i = 0; i < f.size(); ++i)
    n += Eigen::Vector3d(m.V.row(f[i]).transpose())
             .cross(Eigen::Vector3d(m.V.row(f[(i + 1) % f.size()]).transpose()));
  return n;
}

/// Edges between two faces whose normals differ by more than `angle_deg`.
std::vector<std::array<int, 2>> sharp_edges(const DisplayMesh& m, double angle_deg) {
  std::map<std::array<int, 2>, std::vector<int>> faces_at;
  for (std::size_t t = 0; t < m.faces.size(); ++t)
    for (std::size_t k = 0; k < m.faces[t].size(); ++k) {
      const int a = m.faces[t][k], b = m.faces[t][(k + 1) % m.faces[t].size()];
      faces_at[{std::min(a, b), std::max(a, b)}].push_back(static_cast<int>(t));
    }
  const double cos_max = std::cos(angle_deg * 3.14159265358979323846 / 180);
  std::vector<std::array<int, 2>> out;
  for (const auto& [e, f] : faces_at)
    if (f.size() == 2 && polygon_normal(m, m.faces[f[0]])
                                 .normalized()
                                 .dot(polygon_normal(m, m.faces[f[1]]).normalized()) < cos_max)
      out.push_back(e);
  return out;
}

/// One OBJ face index ("7", "7/1", "7//3", "-1") as a 0-based vertex id.
int obj_index(const std::string& token, int n_vertices, const std::string& where) {
  std::size_t used = 0;
  int i = 0;
  try {
    i = std::stoi(token, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used == 0 || (used < token.size() && token[used] != '/') || i == 0)
    throw InvalidInput(where + ": bad face index '" + token + "'");
  const int v = i > 0 ? i - 1 : n_vertices + i;
  if (v < 0 || v >= n_vertices)
    throw InvalidInput(where + ": face index " + token + " is out of range");
  return v;
}

}  // namespace

DisplayMesh from_quad_mesh(const quadmesh::QuadMesh& mesh) {
  DisplayMesh d;
  d.V = mesh.V;
  for (Eigen::Index q = 0; q < mesh.Q.rows(); ++q)
    d.faces.push_back({mesh.Q(q, 0), mesh.Q(q, 1), mesh.Q(q, 2), mesh.Q(q, 3)});
  for (Eigen::Index e = 0; e < mesh.curve_edges.rows(); ++e)
    d.curve_edges.push_back({mesh.curve_edges(e, 0), mesh.curve_edges(e, 1)});
  d.corners.assign(mesh.corners.data(), mesh.corners.data() + mesh.corners.size());
  return d;
}

DisplayMesh read_obj(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw InvalidInput(file.string() + ": cannot open");
  DisplayMesh d;
  std::vector<Eigen::Vector3d> V;
  std::string line;
  for (int number = 1; std::getline(in, line); ++number) {
    std::istringstream s(line);
    std::string tag;
    s >> tag;
    const std::string where = file.string() + ":" + std::to_string(number);
    if (tag == "v") {
      Eigen::Vector3d p;
      if (!(s >> p.x() >> p.y() >> p.z()) || !p.allFinite())
        throw InvalidInput(where + ": a vertex needs three finite coordinates");
      V.push_back(p);
    } else if (tag == "f") {
      std::vector<int> face;
      for (std::string token; s >> token;)
        face.push_back(obj_index(token, static_cast<int>(V.size()), where));
      if (face.size() < 3) throw InvalidInput(where + ": a face needs at least three vertices");
      d.faces.push_back(face);
    }
  }
  if (d.faces.empty()) throw InvalidInput(file.string() + ": no faces");
  d.V.resize(static_cast<Eigen::Index>(V.size()), 3);
  for (std::size_t i = 0; i < V.size(); ++i) d.V.row(static_cast<Eigen::Index>(i)) = V[i];
  d.curve_edges = boundary_edges(d);
  const auto sharp = sharp_edges(d, kObjFeatureAngleDeg);
  d.curve_edges.insert(d.curve_edges.end(), sharp.begin(), sharp.end());
  std::vector<int> valence(V.size(), 0), curve_degree(V.size(), 0);
  for (const auto& e : unique_edges(d)) ++valence[e[0]], ++valence[e[1]];
  for (const auto& e : d.curve_edges) ++curve_degree[e[0]], ++curve_degree[e[1]];
  std::set<int> boundary;
  for (const auto& e : boundary_edges(d)) boundary.insert(e.begin(), e.end());
  for (std::size_t v = 0; v < V.size(); ++v)
    if ((boundary.count(static_cast<int>(v)) && valence[v] == 2) || curve_degree[v] >= 3)
      d.corners.push_back(static_cast<int>(v));
  return d;
}

std::vector<std::array<int, 2>> unique_edges(const DisplayMesh& mesh) {
  std::set<std::array<int, 2>> seen;
  std::vector<std::array<int, 2>> out;
  for (const auto& f : mesh.faces)
    for (std::size_t k = 0; k < f.size(); ++k) {
      const int a = f[k], b = f[(k + 1) % f.size()];
      const std::array<int, 2> e{std::min(a, b), std::max(a, b)};
      if (seen.insert(e).second) out.push_back(e);
    }
  return out;
}

Irregular irregular_vertices(const DisplayMesh& mesh) {
  const auto n = static_cast<std::size_t>(mesh.V.rows());
  std::vector<int> valence(n, 0);
  std::vector<bool> on_boundary(n, false), corner(n, false), used(n, false);
  for (const auto& e : unique_edges(mesh)) ++valence[e[0]], ++valence[e[1]];
  for (const auto& e : boundary_edges(mesh)) on_boundary[e[0]] = on_boundary[e[1]] = true;
  for (int c : mesh.corners) corner[c] = true;
  for (const auto& f : mesh.faces)
    for (int v : f) used[v] = true;
  Irregular out;
  for (std::size_t v = 0; v < n; ++v) {
    if (!used[v] || corner[v]) continue;
    const int regular = on_boundary[v] ? 3 : 4;
    if (valence[v] < regular) out.deficit.push_back(static_cast<int>(v));
    if (valence[v] > regular) out.excess.push_back(static_cast<int>(v));
  }
  return out;
}

}  // namespace specquad::render_app
