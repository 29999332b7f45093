#include "specquad/report/hausdorff_distance.hpp"

#include <algorithm>
#include <cmath>

#include "specquad/report/surface_reference.hpp"

namespace specquad::report {
namespace {

constexpr int kMaxSubdivision = 32;

/// Max and weighted sum of distances of a sample set, and the first sample at the max.
struct OneSided {
  double max = 0, weighted_sum = 0, weight = 0;
  Eigen::Vector3d farthest = Eigen::Vector3d::Zero();
  long n = 0;
  int hint = -1;
  void add(const TriangleQuery& target, const Eigen::Vector3d& p, double w) {
    const SurfaceHit hit = target.closest(p, hint);
    hint = hit.face;
    if (n == 0 || hit.distance > max) farthest = p;
    max = std::max(max, hit.distance);
    weighted_sum += w * hit.distance;
    weight += w;
    ++n;
  }
  double mean() const { return weight > 0 ? weighted_sum / weight : 0.0; }
};

Eigen::Vector3d corner(const TriangleQuery& s, int f, int k) {
  return s.V().row(s.F()(f, k));
}

double triangle_area(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
  return 0.5 * (b - a).cross(c - a).norm();
}

/// Samples every triangle of `source` on a barycentric grid and measures against `target`.
OneSided sample_triangles(const TriangleQuery& source, const TriangleQuery& target,
                          double spacing) {
  OneSided d;
  for (Eigen::Index f = 0; f < source.F().rows(); ++f) {
    const Eigen::Vector3d a = corner(source, f, 0), b = corner(source, f, 1),
                          c = corner(source, f, 2);
    const double longest = std::max({(b - a).norm(), (c - b).norm(), (a - c).norm()});
    const int m =
        spacing > 0 ? std::clamp(static_cast<int>(std::ceil(longest / spacing)), 1, kMaxSubdivision)
                    : 1;
    const double w = triangle_area(a, b, c) / ((m + 1) * (m + 2) / 2);
    for (int i = 0; i <= m; ++i)
      for (int j = 0; i + j <= m; ++j) {
        const double u = double(i) / m, v = double(j) / m;
        d.add(target, (1 - u - v) * a + u * b + v * c, w);
      }
  }
  return d;
}

/// Samples the vertices and triangle centroids of `source` (area-weighted: A/2 at the centroid,
/// A/6 at each corner) and measures against `target`.
OneSided sample_vertices_and_centroids(const TriangleQuery& source, const TriangleQuery& target) {
  const Eigen::MatrixXd& V = source.V();
  const Eigen::MatrixXi& F = source.F();
  Eigen::VectorXd vertex_weight = Eigen::VectorXd::Zero(V.rows());
  std::vector<char> used(V.rows(), 0);
  OneSided d;
  for (Eigen::Index f = 0; f < F.rows(); ++f) {
    const Eigen::Vector3d a = corner(source, f, 0), b = corner(source, f, 1),
                          c = corner(source, f, 2);
    const double area = triangle_area(a, b, c);
    for (int k = 0; k < 3; ++k) vertex_weight[F(f, k)] += area / 6, used[F(f, k)] = 1;
    d.add(target, (a + b + c) / 3.0, area / 2);
  }
  for (Eigen::Index v = 0; v < V.rows(); ++v)
    if (used[v]) d.add(target, V.row(v).transpose(), vertex_weight[v]);
  return d;
}

}  // namespace

void face_fan_triangles(const Eigen::MatrixXd& V, const Polygons& faces, Eigen::MatrixXd& TV,
                        Eigen::MatrixXi& TF) {
  Eigen::Index n_tri = 0;
  for (const auto& f : faces) n_tri += static_cast<Eigen::Index>(f.size());
  TV.resize(V.rows() + static_cast<Eigen::Index>(faces.size()), 3);
  TV.topRows(V.rows()) = V;
  TF.resize(n_tri, 3);
  Eigen::Index t = 0;
  for (std::size_t i = 0; i < faces.size(); ++i) {
    const auto& f = faces[i];
    const int centre = static_cast<int>(V.rows() + i);
    Eigen::RowVector3d c = Eigen::RowVector3d::Zero();
    for (int v : f) c += V.row(v);
    TV.row(centre) = c / static_cast<double>(f.size());
    for (std::size_t k = 0; k < f.size(); ++k) TF.row(t++) << f[k], f[(k + 1) % f.size()], centre;
  }
}

DistanceFigures distance_figures(const TriangleQuery& quad_surface, const TriangleQuery& input,
                                 double spacing) {
  DistanceFigures out;
  out.diagonal = bounding_box_diagonal(input.V());
  out.sample_spacing = spacing;
  const OneSided q2i = sample_triangles(quad_surface, input, spacing);
  const OneSided i2q = sample_vertices_and_centroids(input, quad_surface);
  out.hausdorff_quad_to_input = q2i.max;
  out.hausdorff_input_to_quad = i2q.max;
  out.hausdorff = std::max(q2i.max, i2q.max);
  out.farthest_quad_sample = q2i.farthest;
  out.farthest_input_sample = i2q.farthest;
  out.mean_distance = 0.5 * (q2i.mean() + i2q.mean());
  out.n_quad_samples = q2i.n;
  out.n_input_samples = i2q.n;
  return out;
}

}  // namespace specquad::report
