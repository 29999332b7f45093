#include "model_problems.hpp"

#include <array>
#include <map>

#include <Eigen/Geometry>

namespace specquad::qe::test {

TriangleMesh icosphere(int levels, double jitter) {
  const double t = (1.0 + std::sqrt(5.0)) / 2.0;
  std::vector<Eigen::Vector3d> v = {{-1, t, 0}, {1, t, 0}, {-1, -t, 0}, {1, -t, 0},
                                    {0, -1, t}, {0, 1, t}, {0, -1, -t}, {0, 1, -t},
                                    {t, 0, -1}, {t, 0, 1}, {-t, 0, -1}, {-t, 0, 1}};
  std::vector<std::array<int, 3>> f = {{0, 11, 5}, {0, 5, 1},  {0, 1, 7},   {0, 7, 10}, {0, 10, 11},
                                       {1, 5, 9},  {5, 11, 4}, {11, 10, 2}, {10, 7, 6}, {7, 1, 8},
                                       {3, 9, 4},  {3, 4, 2},  {3, 2, 6},   {3, 6, 8},  {3, 8, 9},
                                       {4, 9, 5},  {2, 4, 11}, {6, 2, 10},  {8, 6, 7},  {9, 8, 1}};
  for (auto& p : v) p.normalize();
  for (int level = 0; level < levels; ++level) {
    std::map<std::pair<int, int>, int> midpoint;
    const auto mid = [&](int a, int b) {
      const auto key = std::minmax(a, b);
      auto it = midpoint.find(key);
      if (it != midpoint.end()) return it->second;
      v.push_back((v[a] + v[b]).normalized());
      return midpoint[key] = static_cast<int>(v.size()) - 1;
    };
    std::vector<std::array<int, 3>> next;
    for (const auto& [a, b, c] : f) {
      const int ab = mid(a, b), bc = mid(b, c), ca = mid(c, a);
      next.push_back({a, ab, ca});
      next.push_back({b, bc, ab});
      next.push_back({c, ca, bc});
      next.push_back({ab, bc, ca});
    }
    f = std::move(next);
  }
  const double edge = (v[f[0][0]] - v[f[0][1]]).norm();
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> offset(-1.0, 1.0);
  for (auto& p : v) {
    const Eigen::Vector3d move(offset(rng), offset(rng), offset(rng));
    p = (p + jitter * edge * move).normalized();
  }
  TriangleMesh mesh;
  mesh.V.resize(static_cast<Eigen::Index>(v.size()), 3);
  for (std::size_t i = 0; i < v.size(); ++i) mesh.V.row(static_cast<Eigen::Index>(i)) = v[i];
  mesh.F.resize(static_cast<Eigen::Index>(f.size()), 3);
  for (std::size_t i = 0; i < f.size(); ++i)
    mesh.F.row(static_cast<Eigen::Index>(i)) << f[i][0], f[i][1], f[i][2];
  return mesh;
}

std::pair<SparseMatrix, Eigen::VectorXd> cot_laplacian(const TriangleMesh& mesh) {
  const Eigen::Index n = mesh.V.rows();
  Triplets w;
  Eigen::VectorXd area = Eigen::VectorXd::Zero(n);
  for (Eigen::Index t = 0; t < mesh.F.rows(); ++t) {
    for (int corner = 0; corner < 3; ++corner) {
      const int o = mesh.F(t, corner), i = mesh.F(t, (corner + 1) % 3),
                j = mesh.F(t, (corner + 2) % 3);
      const Eigen::Vector3d a = mesh.V.row(i) - mesh.V.row(o), b = mesh.V.row(j) - mesh.V.row(o);
      const double half_cot = 0.5 * a.dot(b) / a.cross(b).norm();
      w.emplace_back(i, j, half_cot);
      w.emplace_back(j, i, half_cot);
      w.emplace_back(i, i, -half_cot);
      w.emplace_back(j, j, -half_cot);
    }
    const Eigen::Vector3d e1 = mesh.V.row(mesh.F(t, 1)) - mesh.V.row(mesh.F(t, 0));
    const Eigen::Vector3d e2 = mesh.V.row(mesh.F(t, 2)) - mesh.V.row(mesh.F(t, 0));
    const double third = e1.cross(e2).norm() / 6.0;
    for (int corner = 0; corner < 3; ++corner) area[mesh.F(t, corner)] += third;
  }
  return {from_triplets(n, n, w), area};
}

}  // namespace specquad::qe::test
