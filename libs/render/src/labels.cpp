#include "specquad/render/labels.hpp"

#include <algorithm>

#include "specquad/render/font.hpp"

namespace specquad::render {

int font_scale(int width, int height) {
  return 1 + std::max(0, std::min(width, height) - 200) / 400;
}

std::vector<std::string> wrap_labels(const std::vector<std::string>& lines, int width_px,
                                     int scale) {
  std::vector<std::string> out;
  for (const std::string& line : lines) {
    std::string current;
    std::size_t pos = 0;
    while (pos <= line.size()) {
      const std::size_t space = std::min(line.find(' ', pos), line.size());
      const std::string word = line.substr(pos, space - pos);
      const std::string joined = current.empty() ? word : current + " " + word;
      if (!current.empty() && text_width(joined, scale) > width_px) {
        out.push_back(current);
        current = "  " + word;
      } else {
        current = joined;
      }
      pos = space + 1;
    }
    out.push_back(current);
  }
  return out;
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
