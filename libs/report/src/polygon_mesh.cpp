#include "specquad/report/polygon_mesh.hpp"

#include <algorithm>

namespace specquad::report {

Polygons all_faces(const Eigen::MatrixXi& Q, const Polygons& others) {
  Polygons faces;
  faces.reserve(Q.rows() + others.size());
  for (Eigen::Index q = 0; q < Q.rows(); ++q) faces.push_back({Q(q, 0), Q(q, 1), Q(q, 2), Q(q, 3)});
  faces.insert(faces.end(), others.begin(), others.end());
  return faces;
}

EdgeList mesh_edges(const Polygons& faces) {
  std::vector<std::array<int, 2>> all;
  for (const auto& f : faces)
    for (std::size_t k = 0; k < f.size(); ++k) {
      const int a = f[k], b = f[(k + 1) % f.size()];
      all.push_back({std::min(a, b), std::max(a, b)});
    }
  std::sort(all.begin(), all.end());
  EdgeList out;
  for (std::size_t i = 0; i < all.size();) {
    std::size_t j = i;
    while (j < all.size() && all[j] == all[i]) ++j;
    out.edges.push_back(all[i]);
    out.face_count.push_back(static_cast<int>(j - i));
    i = j;
  }
  return out;
}

}  // namespace specquad::report
