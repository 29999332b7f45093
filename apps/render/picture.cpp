#include "picture.hpp"

#include <algorithm>

#include "specquad/render/labels.hpp"

namespace specquad::render_app {

render::Image compose(const Picture& p, render::RenderOptions o) {
  const int scale = render::font_scale(o.width, o.height);
  const std::vector<std::string> labels = render::wrap_labels(p.labels, o.width - 8 * scale, scale);
  const int top = render::label_block_height(labels, scale);
  const int bar_w = p.bar ? render::colorbar_width(*p.bar, scale) + 12 * scale : 0;
  o.frame = render::PixelRect{0, double(top), double(o.width - bar_w), double(o.height)};
  render::Image image = render::render_scene(p.scene, o);
  render::draw_labels(image, labels, scale);
  if (p.bar) {
    const int y0 = std::max(top, o.height / 8);
    const int height = std::max(o.height * 3 / 4 - y0 + o.height / 8, 40 * scale);
    render::draw_colorbar(image, o.width - bar_w + 4 * scale, y0, std::min(height, o.height - y0),
                          *p.bar, scale);
  }
  return image;
}

}  // namespace specquad::render_app
