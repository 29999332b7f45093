#include "specquad/prep/small_parts.hpp"

#include <algorithm>
#include <map>
#include <numbers>
#include <utility>

#include <Eigen/Geometry>

#include "specquad/core/disjoint_sets.hpp"

namespace specquad::prep {
std::vector<MeshPart> mesh_parts(const Eigen::MatrixXd& V, const Eigen::MatrixXi& F,
                                 const Eigen::VectorXd& r, double lambda) {
  const int nv = static_cast<int>(V.rows());
  DisjointSets sets(nv);
  for (Eigen::Index f = 0; f < F.rows(); ++f)
    for (int k = 1; k < 3; ++k) sets.unite(F(f, 0), F(f, k));
  std::vector<int> part_of_root(static_cast<std::size_t>(nv), -1);
  std::vector<MeshPart> parts;
  std::vector<double> weighted;  // integral of r over each part
  std::vector<std::map<std::pair<int, int>, int>> edges;
  double total_area = 0.0;
  for (Eigen::Index f = 0; f < F.rows(); ++f) {
    const int root = sets.find(F(f, 0));
    if (part_of_root[root] < 0) {
      part_of_root[root] = static_cast<int>(parts.size());
      parts.emplace_back();
      parts.back().index = static_cast<int>(parts.size()) - 1;
      weighted.push_back(0.0);
      edges.emplace_back();
    }
    const int p = part_of_root[root];
    const Eigen::Vector3d a = V.row(F(f, 0)), b = V.row(F(f, 1)), c = V.row(F(f, 2));
    const double area = 0.5 * (b - a).cross(c - a).norm();
    total_area += area;
    parts[p].area_fraction += area;
    weighted[p] += area * (r[F(f, 0)] + r[F(f, 1)] + r[F(f, 2)]) / 3.0;
    ++parts[p].n_faces;
    for (int k = 0; k < 3; ++k) {
      const int u = F(f, k), w = F(f, (k + 1) % 3);
      ++edges[p][std::minmax(u, w)];
    }
  }
  for (int v = 0; v < nv; ++v) {
    const int p = part_of_root[sets.find(v)];
    if (p >= 0) parts[p].vertices.push_back(v);
  }
  for (std::size_t p = 0; p < parts.size(); ++p) {
    MeshPart& part = parts[p];
    part.n_vertices = static_cast<int>(part.vertices.size());
    part.closed =
        std::all_of(edges[p].begin(), edges[p].end(), [](const auto& e) { return e.second == 2; });
    part.quads = -lambda * weighted[p] / (std::numbers::pi * std::numbers::pi);
    part.area_fraction = total_area > 0 ? part.area_fraction / total_area : 0.0;
  }
  return parts;
}

double fewest_quads(const MeshPart& part) {
  return part.closed ? 6.0 : 1.0;
}

}  // namespace specquad::prep
