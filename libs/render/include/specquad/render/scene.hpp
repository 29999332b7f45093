#pragma once
// What a picture shows, in scene coordinates, and the one call that renders it: coloured triangles
// (z-buffered, Lambert-shaded, two-sided), polylines and point markers on top (depth-tested
// against the surface with a tolerance, raster.hpp), supersampled and box-filtered down.
//
// Light: one directional light fixed to the camera, from the viewer's upper left (direction
// towards the light = 0.9 back + 0.4 up - 0.1 right in camera axes, normalised), intensity
// min(1, 0.6 + 0.45 |n . l|): a face turned to the viewer keeps its colour, faces at different
// angles get different shades (a cube's three visible faces in the three-quarter view: 0.96,
// 0.84, 0.71), never so dark that a colour map becomes unreadable; back faces are lit like front
// faces.

#include <array>
#include <optional>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "specquad/render/camera.hpp"
#include "specquad/render/color.hpp"
#include "specquad/render/image.hpp"

namespace specquad::render {

/// A polyline drawn over the surface.
struct Polyline {
  std::vector<Eigen::Vector3d> points;
  Rgb color;
  double width_px = 1.5;  ///< in final-picture pixels
};

/// A round marker (filled disc with a dark outline) at a scene point.
struct Marker {
  Eigen::Vector3d position;
  Rgb color;
  double diameter_px = 8;  ///< in final-picture pixels
};

/// Everything a picture shows.
struct Scene {
  std::vector<Eigen::Vector3d> vertices;
  std::vector<Rgb> vertex_colors;                 ///< one per vertex
  std::vector<std::array<int, 3>> triangles;      ///< indices into vertices
  std::vector<Eigen::Vector3d> triangle_normals;  ///< optional; missing or zero: from the triangle
  /// Optional shading normals per triangle corner (3 per triangle, smooth shading); missing: flat.
  std::vector<std::array<Eigen::Vector3d, 3>> corner_normals;
  std::vector<Polyline> lines;  ///< drawn in order, after the triangles
  std::vector<Marker> markers;  ///< drawn in order, after the lines

  /// Adds a triangle with one colour (three new vertices), optionally with a shading normal.
  void add_flat_triangle(const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                         const Eigen::Vector3d& c, const Rgb& color,
                         const std::optional<Eigen::Vector3d>& normal = std::nullopt);
  /// Every point the scene draws (vertices, line points, markers): what the camera frames.
  std::vector<Eigen::Vector3d> all_points() const;
};

/// How to render.
struct RenderOptions {
  int width = 1000, height = 800;  ///< final picture, pixels
  std::optional<View> view;        ///< nullopt: auto_view of the scene's bounding box
  char up = 'z';                   ///< the model's up axis ('x', 'y', 'z'); replaces view->up
  int supersample = 2;             ///< samples per pixel per axis (lowered above 16M samples)
  Rgb background = rgb8(255, 255, 255);
  std::optional<PixelRect> frame;  ///< where the scene is fitted (default: everything)
  double margin = 0.04;            ///< free border, fraction of the frame's smaller side
  double depth_bias = 0.004;       ///< overlay depth tolerance, fraction of the diagonal
};

/// Corner normals for smooth shading that keeps creases: each corner averages the (area-weighted)
/// normals of the triangles at its vertex whose normal is within `crease_deg` of its own
/// triangle's.
std::vector<std::array<Eigen::Vector3d, 3>> crease_normals(
    const std::vector<Eigen::Vector3d>& vertices, const std::vector<std::array<int, 3>>& triangles,
    double crease_deg);

/// The shading factor of a face with normal `n` (any length, either side) seen by `camera`.
float lambert(const Eigen::Vector3d& n, const Camera& camera);

/// The view the options ask for, or the automatic one for this scene.
View chosen_view(const Scene& scene, const RenderOptions& options);

/// Renders the scene. Deterministic: the same scene and options give the same bytes.
Image render_scene(const Scene& scene, const RenderOptions& options);

}  // namespace specquad::render
