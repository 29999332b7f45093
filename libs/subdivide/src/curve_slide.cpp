#include "curve_slide.hpp"

#include <algorithm>

#include "specquad/subdivide/untangle.hpp"

namespace specquad::subdivide::detail {
namespace {

/// The scaled Jacobians of the quads in `quads`.
std::vector<double> quality_of(const quadmesh::QuadMesh& m, const std::vector<int>& quads) {
  std::vector<double> s;
  s.reserve(quads.size());
  for (int q : quads) s.push_back(scaled_jacobian(m, q));
  return s;
}

void sort_unique(std::vector<int>& x) {
  std::sort(x.begin(), x.end());
  x.erase(std::unique(x.begin(), x.end()), x.end());
}

}  // namespace

VertexNeighbourhoods vertex_neighbourhoods(const quadmesh::QuadMesh& m) {
  VertexNeighbourhoods n{std::vector<char>(m.V.rows(), 0),
                         std::vector<std::vector<int>>(m.V.rows())};
  for (int c : m.corners) n.corner[c] = 1;
  for (Eigen::Index q = 0; q < m.Q.rows(); ++q)
    for (int k = 0; k < 4; ++k) n.quads[m.Q(q, k)].push_back(static_cast<int>(q));
  return n;
}

CurveSlide::CurveSlide(const ProjectionTarget& target, quadmesh::QuadMesh& m,
                       const VertexNeighbourhoods& around, int v, double min_quality)
    : target_(target), m_(m), v_(v), min_quality_(min_quality), judged_(around.quads[v]) {
  const std::vector<std::vector<int>>& vertex_quads = around.quads;
  const std::vector<char>& corner = around.corner;
  for (int q : vertex_quads[v])
    for (int k = 0; k < 4; ++k) {
      const int w = m.Q(q, k);
      const bool edge_neighbour = m.Q(q, (k + 1) % 4) == v || m.Q(q, (k + 3) % 4) == v;
      if (edge_neighbour && m.vertex_curve(w) < 0 && !corner[w]) followers_.push_back(w);
    }
  sort_unique(followers_);
  for (int w : followers_)
    judged_.insert(judged_.end(), vertex_quads[w].begin(), vertex_quads[w].end());
  sort_unique(judged_);
  before_ = quality_of(m, judged_);
  start_ = kept_ = m.V.row(v).transpose();
  for (int w : followers_) follower_start_.emplace_back(m.V.row(w).transpose());
  follower_kept_ = follower_start_;
}

bool CurveSlide::place(const Eigen::Vector3d& x, double drag) {
  m_.V.row(v_) = x.transpose();
  for (std::size_t i = 0; i < followers_.size(); ++i)
    m_.V.row(followers_[i]) =
        drag == 0.0
            ? follower_start_[i].transpose()
            : target_.surface->closest(follower_start_[i] + drag * (x - start_)).point.transpose();
  const std::vector<double> after = quality_of(m_, judged_);
  for (std::size_t i = 0; i < before_.size(); ++i) {
    if (after[i] <= 0 && before_[i] > 0) return false;
    if (after[i] < std::min(before_[i], min_quality_) - 1e-12) return false;
  }
  return true;
}

void CurveSlide::keep() {
  kept_ = m_.V.row(v_).transpose();
  for (std::size_t i = 0; i < followers_.size(); ++i)
    follower_kept_[i] = m_.V.row(followers_[i]).transpose();
}

void CurveSlide::restore_kept() {
  m_.V.row(v_) = kept_.transpose();
  for (std::size_t i = 0; i < followers_.size(); ++i)
    m_.V.row(followers_[i]) = follower_kept_[i].transpose();
}

}  // namespace specquad::subdivide::detail
