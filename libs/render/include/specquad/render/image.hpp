#pragma once
// An 8-bit RGB picture (what gets written to PNG), with the few 2D drawing operations the overlays
// (labels, colour bars) need.

#include <cstdint>
#include <vector>

#include "specquad/render/color.hpp"

namespace specquad::render {

/// Row-major 8-bit RGB pixels, row 0 at the top.
struct Image {
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgb;  ///< 3 * width * height bytes

  /// A width x height image filled with `fill`.
  Image(int w, int h, const Rgb& fill);
  Image() = default;

  /// True if (x, y) is inside the image.
  bool contains(int x, int y) const { return x >= 0 && y >= 0 && x < width && y < height; }
  /// The pixel at (x, y) (must be inside).
  Rgb at(int x, int y) const;
  /// Sets the pixel at (x, y); ignored outside the image.
  void set(int x, int y, const Rgb& c);
  /// Fills the rectangle [x0, x1) x [y0, y1), clipped to the image.
  void fill_rect(int x0, int y0, int x1, int y1, const Rgb& c);
  /// Draws the one-pixel outline of the rectangle [x0, x1) x [y0, y1).
  void outline_rect(int x0, int y0, int x1, int y1, const Rgb& c);
  /// Blends `c` over the rectangle with opacity `alpha` in [0, 1] (a label's backdrop).
  void blend_rect(int x0, int y0, int x1, int y1, const Rgb& c, float alpha);
};

}  // namespace specquad::render
