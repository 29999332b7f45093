#pragma once
// A built-in 5x7 bitmap font for ASCII 32..126 (glyphs drawn for this project, see font.cpp),
// scaled by an integer factor: each glyph cell is 6 x 11 units (one column of spacing; g j p q y
// hang up to two rows below the baseline, then two rows of spacing). Characters outside 32..126 are
// drawn as '?'.

#include <string>

#include "specquad/render/color.hpp"
#include "specquad/render/image.hpp"

namespace specquad::render {

/// Width in pixels of `text` drawn at `scale` (6 * scale per character, no trailing space).
int text_width(const std::string& text, int scale);
/// Height in pixels of one line at `scale` (11 * scale, descenders and spacing included).
int line_height(int scale);
/// True if the glyph of `c` has its pixel (column, row) set, 0 <= column < 5, 0 <= row < 7.
bool glyph_pixel(char c, int column, int row);
/// Draws `text` with its top-left corner at (x, y); each font pixel is a scale x scale block.
void draw_text(Image& image, int x, int y, const std::string& text, int scale, const Rgb& color);

}  // namespace specquad::render
