#pragma once
// A vertical colour bar with its labels (value at the top, the bottom and the middle), drawn onto
// the final picture.

#include <functional>
#include <string>

#include "specquad/render/color.hpp"
#include "specquad/render/image.hpp"

namespace specquad::render {

/// A colour bar: `map` takes t in [0, 1] (0 at the bottom); labels at t = 0, 0.5, 1.
struct ColorBar {
  std::function<Rgb(double)> map;
  std::string title;  ///< above the bar, e.g. "r" or "f"
  std::string low_label, mid_label, high_label;
};

/// Width in pixels that draw_colorbar needs at font `scale` (bar, ticks and the longest label).
int colorbar_width(const ColorBar& bar, int scale);
/// Draws the bar with its top-left corner at (x, y), `height` pixels tall including the title.
void draw_colorbar(Image& image, int x, int y, int height, const ColorBar& bar, int scale);

}  // namespace specquad::render
