#pragma once
// Colours and the colour maps of the pictures.
//
// * diverging_map(t), t in [-1, 1]: a cool-warm map for a function symmetric around 0 (the QE):
//   saturated blue at -1, a light neutral grey-white at 0, saturated red at +1. Piecewise linear
//   through five control colours chosen here; the luminance rises monotonically from each end
//   to the middle, so the sign and |t| are both readable, also in greyscale.
// * sequential_map(t), t in [0, 1]: for a positive field (the density r): dark blue-violet at 0
//   through teal and green to light yellow at 1, luminance monotonically increasing.
// * pastel(i): the i-th of twelve light, well separated hues for categorical colouring (MSC
//   cells); light enough that black arcs and coloured node markers stay readable on top.

#include <cstdint>

namespace specquad::render {

/// A linear-ish RGB colour with components in [0, 1].
struct Rgb {
  float r = 0, g = 0, b = 0;
  friend bool operator==(const Rgb&, const Rgb&) = default;
};

/// The colour from 8-bit components.
constexpr Rgb rgb8(int r, int g, int b) {
  return {r / 255.f, g / 255.f, b / 255.f};
}

/// a + (b - a) * t, per component.
Rgb mix(const Rgb& a, const Rgb& b, float t);
/// The colour scaled by `s` (components clamped to [0, 1]).
Rgb scaled(const Rgb& c, float s);
/// A component in [0, 1] as a byte (rounded, clamped).
std::uint8_t to_byte(float v);

/// Diverging cool-warm map, t in [-1, 1] (clamped). See the file comment.
Rgb diverging_map(double t);
/// Sequential map, t in [0, 1] (clamped). See the file comment.
Rgb sequential_map(double t);
/// Number of colours of pastel().
inline constexpr int kPastelCount = 12;
/// The i-th categorical pastel colour (i taken modulo kPastelCount).
Rgb pastel(int i);

}  // namespace specquad::render
