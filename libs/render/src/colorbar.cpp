#include "specquad/render/colorbar.hpp"

#include <algorithm>

#include "specquad/render/font.hpp"

namespace specquad::render {
namespace {

constexpr Rgb kInk = rgb8(30, 30, 30);

int bar_width(int scale) {
  return 8 * scale;
}

}  // namespace

int colorbar_width(const ColorBar& bar, int scale) {
  const int labels = std::max({text_width(bar.low_label, scale), text_width(bar.mid_label, scale),
                               text_width(bar.high_label, scale)});
  return std::max(bar_width(scale) + 4 * scale + labels, text_width(bar.title, scale));
}

void draw_colorbar(Image& image, int x, int y, int height, const ColorBar& bar, int scale) {
  draw_text(image, x, y, bar.title, scale, kInk);
  const int top = y + line_height(scale) + 3 * scale, bottom = y + height - 4 * scale;
  const int w = bar_width(scale);
  for (int row = top; row < bottom; ++row) {
    const double t =
        bottom - 1 > top ? static_cast<double>(bottom - 1 - row) / (bottom - 1 - top) : 0;
    image.fill_rect(x, row, x + w, row + 1, bar.map(t));
  }
  image.outline_rect(x - 1, top - 1, x + w + 1, bottom + 1, kInk);
  const int glyph_half = 7 * scale / 2;
  const std::string* labels[3] = {&bar.high_label, &bar.mid_label, &bar.low_label};
  for (int i = 0; i < 3; ++i) {
    const int row = top + (bottom - 1 - top) * i / 2;
    image.fill_rect(x + w, row, x + w + 2 * scale, row + std::max(1, scale / 2), kInk);
    draw_text(image, x + w + 4 * scale, row - glyph_half, *labels[i], scale, kInk);
  }
}

}  // namespace specquad::render
