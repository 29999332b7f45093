#include "specquad/render/image.hpp"

#include <algorithm>

namespace specquad::render {

Image::Image(int w, int h, const Rgb& fill)
    : width(w), height(h), rgb(static_cast<std::size_t>(w) * h * 3) {
  fill_rect(0, 0, w, h, fill);
}

Rgb Image::at(int x, int y) const {
  const std::size_t i = (static_cast<std::size_t>(y) * width + x) * 3;
  return rgb8(rgb[i], rgb[i + 1], rgb[i + 2]);
}

void Image::set(int x, int y, const Rgb& c) {
  if (!contains(x, y)) return;
  const std::size_t i = (static_cast<std::size_t>(y) * width + x) * 3;
  rgb[i] = to_byte(c.r);
  rgb[i + 1] = to_byte(c.g);
  rgb[i + 2] = to_byte(c.b);
}

void Image::fill_rect(int x0, int y0, int x1, int y1, const Rgb& c) {
  for (int y = std::max(y0, 0); y < std::min(y1, height); ++y)
    for (int x = std::max(x0, 0); x < std::min(x1, width); ++x) set(x, y, c);
}

void Image::outline_rect(int x0, int y0, int x1, int y1, const Rgb& c) {
  fill_rect(x0, y0, x1, y0 + 1, c);
  fill_rect(x0, y1 - 1, x1, y1, c);
  fill_rect(x0, y0, x0 + 1, y1, c);
  fill_rect(x1 - 1, y0, x1, y1, c);
}

void Image::blend_rect(int x0, int y0, int x1, int y1, const Rgb& c, float alpha) {
  for (int y = std::max(y0, 0); y < std::min(y1, height); ++y)
    for (int x = std::max(x0, 0); x < std::min(x1, width); ++x) set(x, y, mix(at(x, y), c, alpha));
}

}  // namespace specquad::render
