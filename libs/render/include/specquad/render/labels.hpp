#pragma once
// The text block in the picture's top-left corner (model, lambda, counts) and the font scale that
// suits a picture size.

#include <string>
#include <vector>

#include "specquad/render/image.hpp"

namespace specquad::render {

/// Font scale for a width x height picture: 1 up to 599 pixels on the smaller side, then one more
/// per 400 pixels (2 at 1000 x 800).
int font_scale(int width, int height);
/// The lines broken at spaces so that none is wider than `width_px` at `scale` (a word longer
/// than that stays whole); continuation lines are indented by two characters.
std::vector<std::string> wrap_labels(const std::vector<std::string>& lines, int width_px,
                                     int scale);
/// Pixels the label block of `lines` occupies below the top edge (0 if there are none).
int label_block_height(const std::vector<std::string>& lines, int scale);
/// Draws `lines` in the top-left corner, dark grey on the picture.
void draw_labels(Image& image, const std::vector<std::string>& lines, int scale);

}  // namespace specquad::render
