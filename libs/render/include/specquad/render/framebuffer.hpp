#pragma once
// The render target: colour plus depth (a z-buffer) at supersampled resolution, and the box-filter
// downsampling to the final 8-bit picture.
//
// Depth is the distance along the view direction in scene units (smaller is nearer); a pixel no
// triangle covered has depth +infinity. Next to the depth every pixel keeps the depth slope of
// the triangle that won it (scene units per pixel), which lets lines lying on the surface pass
// the depth test with a tolerance that grows where the surface is seen at a grazing angle.

#include <limits>
#include <vector>

#include "specquad/render/color.hpp"
#include "specquad/render/image.hpp"

namespace specquad::render {

class Framebuffer {
 public:
  /// A width x height buffer cleared to `background` and depth +infinity.
  Framebuffer(int width, int height, const Rgb& background);

  int width() const { return width_; }
  int height() const { return height_; }
  /// True if (x, y) is inside.
  bool contains(int x, int y) const { return x >= 0 && y >= 0 && x < width_ && y < height_; }
  /// Depth at (x, y) (must be inside); +infinity where nothing was drawn.
  float depth(int x, int y) const { return depth_[index(x, y)]; }
  /// Depth slope (scene units per pixel) of the surface at (x, y); 0 where nothing was drawn.
  float slope(int x, int y) const { return slope_[index(x, y)]; }
  /// Colour at (x, y) (must be inside).
  const Rgb& color(int x, int y) const { return color_[index(x, y)]; }

  /// Writes colour, depth and slope at (x, y) if `z` is nearer than the stored depth; returns
  /// whether it did. (x, y) must be inside.
  bool test_and_set(int x, int y, float z, float slope, const Rgb& c) {
    const std::size_t i = index(x, y);
    if (!(z < depth_[i])) return false;
    depth_[i] = z;
    slope_[i] = slope;
    color_[i] = c;
    return true;
  }
  /// Writes the colour only (overlays that passed their own visibility test); ignored outside.
  void paint(int x, int y, const Rgb& c);

  /// The picture averaged over factor x factor blocks (width and height must be multiples).
  Image downsample(int factor) const;

 private:
  std::size_t index(int x, int y) const { return static_cast<std::size_t>(y) * width_ + x; }

  int width_, height_;
  std::vector<Rgb> color_;
  std::vector<float> depth_;
  std::vector<float> slope_;
};

/// The depth of an empty pixel.
inline constexpr float kFarDepth = std::numeric_limits<float>::infinity();

}  // namespace specquad::render
