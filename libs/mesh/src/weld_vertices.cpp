// Welding of exactly coincident vertices (clean_mesh with repair), without creating non-manifold
// edges or vertices: all groups are merged tentatively, groups that take part in a new defect are
// left apart, and this repeats until the merged mesh has no defect a merge is to blame for.

#include <algorithm>
#include <map>
#include <numeric>
#include <string>
#include <tuple>

#include "clean_mesh_parts.hpp"

namespace specquad::mesh::detail {

namespace {

constexpr int kMaxWeldRounds = 32;  // each round keeps at least one more group apart

/// Groups (size >= 2, ascending, ordered by their lowest index) of referenced vertices with
/// identical coordinates.
std::vector<std::vector<int>> coincident_groups(const std::vector<Eigen::Vector3d>& points,
                                                const Triangles& faces) {
  std::vector<char> referenced(points.size(), 0);
  for (const Triangle& t : faces.tri)
    for (int v : t) referenced[v] = 1;
  std::vector<int> order;
  for (int v = 0; v < static_cast<int>(points.size()); ++v)
    if (referenced[v]) order.push_back(v);
  auto key = [&](int v) { return std::make_tuple(points[v].x(), points[v].y(), points[v].z(), v); };
  std::sort(order.begin(), order.end(), [&](int a, int b) { return key(a) < key(b); });
  std::vector<std::vector<int>> groups;
  for (std::size_t i = 0; i < order.size();) {
    std::size_t j = i + 1;
    while (j < order.size() && points[order[j]] == points[order[i]]) ++j;
    if (j - i > 1) groups.emplace_back(order.begin() + i, order.begin() + j);
    i = j;
  }
  std::sort(groups.begin(), groups.end());
  return groups;
}

Triangles apply_representatives(const Triangles& faces, const std::vector<int>& rep) {
  Triangles out = faces;
  for (Triangle& t : out.tri)
    for (int& v : t) v = rep[v];
  return out;
}

/// Groups (indices into `groups`, active only) that a defect of `merged` involves, with the kind
/// of defect: a merged vertex on a non-manifold edge, a merged non-manifold vertex, or a merged
/// vertex in a face around a non-manifold vertex.
std::map<int, std::string> groups_to_blame(const ManifoldDefects& defects, const Triangles& merged,
                                           const std::vector<int>& group_of,
                                           const std::vector<char>& active) {
  std::map<int, std::string> blame;
  auto add = [&](int v, const char* defect) {
    if (group_of[v] >= 0 && active[group_of[v]]) blame.emplace(group_of[v], defect);
  };
  for (const NonManifoldEdge& e : defects.edges) add(e.a, "edge"), add(e.b, "edge");
  std::vector<char> defect_vertex(group_of.size(), 0);
  for (const NonManifoldVertex& v : defects.vertices) defect_vertex[v.vertex] = 1;
  for (const NonManifoldVertex& v : defects.vertices) add(v.vertex, "vertex");
  for (const Triangle& t : merged.tri)
    if (defect_vertex[t[0]] || defect_vertex[t[1]] || defect_vertex[t[2]])
      for (int v : t) add(v, "vertex");
  return blame;
}

std::string kept_apart_warning(const std::vector<int>& group, const std::string& defect) {
  std::string list;
  for (std::size_t i = 0; i < group.size(); ++i)
    list += (i == 0 ? "" : i + 1 == group.size() ? " and " : ", ") + std::to_string(group[i]);
  return "kept coincident vertices " + list + " apart: merging them would create a non-manifold " +
         defect;
}

}  // namespace

void drop_degenerate_and_duplicates(Triangles& faces, std::int64_t& degenerate,
                                    std::int64_t& duplicates) {
  std::vector<std::pair<Triangle, int>> keyed;  // sorted vertex set, face
  std::vector<char> keep(faces.tri.size(), 1);
  for (int f = 0; f < static_cast<int>(faces.tri.size()); ++f) {
    Triangle k = faces.tri[f];
    std::sort(k.begin(), k.end());
    if (k[0] == k[1] || k[1] == k[2]) {
      keep[f] = 0;
      ++degenerate;
    } else {
      keyed.emplace_back(k, f);
    }
  }
  std::sort(keyed.begin(), keyed.end());
  for (std::size_t i = 1; i < keyed.size(); ++i)
    if (keyed[i].first == keyed[i - 1].first) keep[keyed[i].second] = 0, ++duplicates;
  Triangles kept;
  for (std::size_t f = 0; f < faces.tri.size(); ++f)
    if (keep[f]) kept.tri.push_back(faces.tri[f]), kept.source.push_back(faces.source[f]);
  faces = std::move(kept);
}

Weld weld_coincident_vertices(const std::vector<Eigen::Vector3d>& points, const Triangles& faces) {
  const int n = static_cast<int>(points.size());
  const std::vector<std::vector<int>> groups = coincident_groups(points, faces);
  std::vector<int> group_of(n, -1);
  for (int g = 0; g < static_cast<int>(groups.size()); ++g)
    for (int v : groups[g]) group_of[v] = g;
  std::vector<char> active(groups.size(), 1);
  std::vector<std::string> defect(groups.size());

  Weld weld;
  for (int round = 0;; ++round) {
    weld.representative.resize(n);
    std::iota(weld.representative.begin(), weld.representative.end(), 0);
    for (std::size_t g = 0; g < groups.size(); ++g)
      if (active[g])
        for (int v : groups[g]) weld.representative[v] = groups[g][0];
    weld.faces = apply_representatives(faces, weld.representative);
    weld.degenerate_faces = weld.duplicate_faces = 0;
    drop_degenerate_and_duplicates(weld.faces, weld.degenerate_faces, weld.duplicate_faces);
    if (groups.empty()) break;
    const ManifoldDefects defects = find_manifold_defects(weld.faces.tri, n);
    std::map<int, std::string> blame = groups_to_blame(defects, weld.faces, group_of, active);
    if (blame.empty()) break;
    if (round + 1 == kMaxWeldRounds)  // give up on the rest rather than iterate for long
      for (std::size_t g = 0; g < groups.size(); ++g)
        if (active[g])
          blame.emplace(static_cast<int>(g), "edge or vertex (gave up after many rounds)");
    for (const auto& [g, kind] : blame) active[g] = 0, defect[g] = kind;
  }
  for (std::size_t g = 0; g < groups.size(); ++g)
    if (!active[g]) weld.warnings.push_back(kept_apart_warning(groups[g], defect[g]));
  return weld;
}

}  // namespace specquad::mesh::detail
