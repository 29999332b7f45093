#pragma once
// Rasterisation into a Framebuffer, in pixel coordinates (x right, y down, pixel (i, j) covers
// [i, i+1) x [j, j+1), sampled at its centre) with depth in scene units.
//
// Lines and discs are drawn on top of the triangles: each sample along a line is tested against the
// z-buffer at its own pixel with a tolerance of `bias + min(2 slope, 8 bias)` (slope: the depth
// change per pixel of the triangle that owns the pixel), so a polyline lying on the surface is
// never hidden by the surface it lies on (at any viewing angle), while a line behind the surface
// (further than the bias) is. Lines never write depth, so lines and markers do not hide each other.

#include <Eigen/Core>

#include "specquad/render/color.hpp"
#include "specquad/render/framebuffer.hpp"

namespace specquad::render {

/// A projected vertex: pixel position and depth.
using ScreenPoint = Eigen::Vector3d;

/// Fills the triangle (any orientation) with colours interpolated from its vertices, z-buffered.
/// Uses the top-left fill rule, so triangles sharing an edge cover each pixel exactly once.
void draw_triangle(Framebuffer& fb, const ScreenPoint (&p)[3], const Rgb (&c)[3]);

/// Depth-tested overlay parameters: `bias` is the constant depth tolerance in scene units.
struct OverlayStyle {
  Rgb color;
  double width_px = 1;  ///< line width or disc diameter, in framebuffer pixels
  double bias = 0;      ///< depth tolerance in scene units
};

/// True if a point at depth `z` over pixel (x, y) is visible: nothing drawn there, or not further
/// than the surface by more than the tolerance.
bool overlay_visible(const Framebuffer& fb, int x, int y, double z, double bias);

/// Draws the segment a-b with round caps, `style.width_px` wide, depth-tested per sample.
void draw_line(Framebuffer& fb, const ScreenPoint& a, const ScreenPoint& b,
               const OverlayStyle& style);

/// Draws a filled disc of diameter `style.width_px` with a dark outline `outline_px` wide, if its
/// centre passes the depth test.
void draw_disc(Framebuffer& fb, const ScreenPoint& centre, const OverlayStyle& style,
               double outline_px);

}  // namespace specquad::render
