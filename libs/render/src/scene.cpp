#include "specquad/render/scene.hpp"

#include <algorithm>
#include <cmath>

#include "specquad/render/framebuffer.hpp"
#include "specquad/render/raster.hpp"

namespace specquad::render {
namespace {

/// Framebuffer pixels above which supersampling is reduced (about 320 MB).
constexpr double kMaxSamples = 16e6;

Eigen::Vector3d extent_of(const std::vector<Eigen::Vector3d>& points) {
  if (points.empty()) return Eigen::Vector3d::Zero();
  Eigen::Vector3d lo = points[0], hi = points[0];
  for (const auto& p : points) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
  return hi - lo;
}

/// The camera for a framebuffer `ss` times the picture's size.
Camera make_camera(const Scene& scene, const RenderOptions& o,
                   const std::vector<Eigen::Vector3d>& points) {
  const PixelRect f = o.frame.value_or(PixelRect{0, 0, double(o.width), double(o.height)});
  const double s = o.supersample;
  return Camera(chosen_view(scene, o), points, {f.x0 * s, f.y0 * s, f.x1 * s, f.y1 * s}, o.margin);
}

void draw_triangles(Framebuffer& fb, const Scene& scene, const Camera& cam) {
  std::vector<ScreenPoint> screen(scene.vertices.size());
  for (std::size_t i = 0; i < screen.size(); ++i) screen[i] = cam.project(scene.vertices[i]);
  for (std::size_t t = 0; t < scene.triangles.size(); ++t) {
    const auto& tri = scene.triangles[t];
    const bool given =
        t < scene.triangle_normals.size() && scene.triangle_normals[t] != Eigen::Vector3d::Zero();
    const Eigen::Vector3d n = given ? scene.triangle_normals[t]
                                    : (scene.vertices[tri[1]] - scene.vertices[tri[0]])
                                          .cross(scene.vertices[tri[2]] - scene.vertices[tri[0]]);
    const bool smooth = t < scene.corner_normals.size();
    float shade[3];
    for (int k = 0; k < 3; ++k) shade[k] = lambert(smooth ? scene.corner_normals[t][k] : n, cam);
    const ScreenPoint p[3] = {screen[tri[0]], screen[tri[1]], screen[tri[2]]};
    const Rgb c[3] = {scaled(scene.vertex_colors[tri[0]], shade[0]),
                      scaled(scene.vertex_colors[tri[1]], shade[1]),
                      scaled(scene.vertex_colors[tri[2]], shade[2])};
    draw_triangle(fb, p, c);
  }
}

void draw_overlays(Framebuffer& fb, const Scene& scene, const Camera& cam, double ss, double bias) {
  for (const Polyline& line : scene.lines) {
    const OverlayStyle style{line.color, line.width_px * ss, bias};
    for (std::size_t i = 0; i + 1 < line.points.size(); ++i)
      draw_line(fb, cam.project(line.points[i]), cam.project(line.points[i + 1]), style);
    if (line.points.size() == 1)
      draw_line(fb, cam.project(line.points[0]), cam.project(line.points[0]), style);
  }
  for (const Marker& m : scene.markers)
    draw_disc(fb, cam.project(m.position), {m.color, m.diameter_px * ss, bias}, 1.2 * ss);
}

}  // namespace

void Scene::add_flat_triangle(const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                              const Eigen::Vector3d& c, const Rgb& color,
                              const std::optional<Eigen::Vector3d>& normal) {
  const int base = static_cast<int>(vertices.size());
  vertices.insert(vertices.end(), {a, b, c});
  vertex_colors.insert(vertex_colors.end(), {color, color, color});
  triangles.push_back({base, base + 1, base + 2});
  if (normal) {
    triangle_normals.resize(triangles.size() - 1, Eigen::Vector3d::Zero());
    triangle_normals.push_back(*normal);
  }
}

std::vector<Eigen::Vector3d> Scene::all_points() const {
  std::vector<Eigen::Vector3d> points = vertices;
  for (const Polyline& l : lines) points.insert(points.end(), l.points.begin(), l.points.end());
  for (const Marker& m : markers) points.push_back(m.position);
  return points;
}

std::vector<std::array<Eigen::Vector3d, 3>> crease_normals(
    const std::vector<Eigen::Vector3d>& vertices, const std::vector<std::array<int, 3>>& triangles,
    double crease_deg) {
  std::vector<Eigen::Vector3d> face(triangles.size());
  std::vector<std::vector<int>> at_vertex(vertices.size());
  for (std::size_t t = 0; t < triangles.size(); ++t) {
    const auto& f = triangles[t];
    face[t] = (vertices[f[1]] - vertices[f[0]]).cross(vertices[f[2]] - vertices[f[0]]);
    for (int v : f) at_vertex[v].push_back(static_cast<int>(t));
  }
  const double cos_crease = std::cos(crease_deg * 3.14159265358979323846 / 180);
  std::vector<std::array<Eigen::Vector3d, 3>> out(triangles.size());
  for (std::size_t t = 0; t < triangles.size(); ++t) {
    const Eigen::Vector3d own = face[t].normalized();
    for (int k = 0; k < 3; ++k) {
      Eigen::Vector3d sum = Eigen::Vector3d::Zero();
      for (int u : at_vertex[triangles[t][k]])
        if (face[u].normalized().dot(own) >= cos_crease) sum += face[u];
      out[t][k] = sum.squaredNorm() > 0 ? sum : face[t];
    }
  }
  return out;
}

float lambert(const Eigen::Vector3d& n, const Camera& camera) {
  const Eigen::Vector3d light =
      (0.9 * camera.towards_camera() + 0.4 * camera.up() - 0.1 * camera.right()).normalized();
  const double len = n.norm();
  const double cosine = len > 0 ? std::abs(n.dot(light)) / len : 1.0;
  return static_cast<float>(std::min(1.0, 0.6 + 0.45 * cosine));
}

View chosen_view(const Scene& scene, const RenderOptions& options) {
  View v = options.view.value_or(auto_view(extent_of(scene.all_points()), options.up));
  v.up = options.up;
  return v;
}

Image render_scene(const Scene& scene, const RenderOptions& o) {
  // Memory guard: at most kMaxSamples framebuffer pixels (20 bytes each) unless ss is already 1.
  int ss = std::max(1, o.supersample);
  while (ss > 1 && double(o.width) * o.height * ss * ss > kMaxSamples) --ss;
  const std::vector<Eigen::Vector3d> points = scene.all_points();
  const Camera cam = make_camera(scene, o, points);
  Framebuffer fb(o.width * ss, o.height * ss, o.background);
  draw_triangles(fb, scene, cam);
  draw_overlays(fb, scene, cam, ss, o.depth_bias * extent_of(points).norm());
  return fb.downsample(ss);
}

}  // namespace specquad::render
