#include "specquad/render/framebuffer.hpp"

namespace specquad::render {

Framebuffer::Framebuffer(int width, int height, const Rgb& background)
    : width_(width),
      height_(height),
      color_(static_cast<std::size_t>(width) * height, background),
      depth_(color_.size(), kFarDepth),
      slope_(color_.size(), 0.f) {}

void Framebuffer::paint(int x, int y, const Rgb& c) {
  if (contains(x, y)) color_[index(x, y)] = c;
}

Image Framebuffer::downsample(int factor) const {
  Image out(width_ / factor, height_ / factor, Rgb{});
  const float w = 1.f / (factor * factor);
  for (int y = 0; y < out.height; ++y)
    for (int x = 0; x < out.width; ++x) {
      Rgb sum;
      for (int dy = 0; dy < factor; ++dy)
        for (int dx = 0; dx < factor; ++dx) {
          const Rgb& c = color(x * factor + dx, y * factor + dy);
          sum.r += c.r;
          sum.g += c.g;
          sum.b += c.b;
        }
      out.set(x, y, {sum.r * w, sum.g * w, sum.b * w});
    }
  return out;
}

}  // namespace specquad::render
