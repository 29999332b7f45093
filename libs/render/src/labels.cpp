#include "specquad/render/labels.hpp"

#include <algorithm>

#include "specquad/render/font.hpp"

namespace specquad::render {

int font_scale(int width, int height) {
  return 1 + std::max(0, std::min(width, height) - 200) / 400;
}

int label_block_height(const std::vector<std::string>& lines, int scale) {
  return lines.empty() ? 0 : 4 * scale + static_cast<int>(lines.size()) * line_height(scale);
}

void draw_labels(Image& image, const std::vector<std::string>& lines, int scale) {
  for (std::size_t i = 0; i < lines.size(); ++i)
    draw_text(image, 4 * scale, 4 * scale + static_cast<int>(i) * line_height(scale), lines[i],
              scale, rgb8(30, 30, 30));
}

}  // namespace specquad::render
