#include "specquad/render/color.hpp"

#include <algorithm>
#include <array>
#include <cmath>

namespace specquad::render {
namespace {

/// Piecewise linear interpolation through evenly spaced control colours, t in [0, 1].
template <std::size_t N>
Rgb ramp(const std::array<Rgb, N>& stops, double t) {
  t = std::clamp(t, 0.0, 1.0) * (N - 1);
  const std::size_t i = std::min<std::size_t>(static_cast<std::size_t>(t), N - 2);
  return mix(stops[i], stops[i + 1], static_cast<float>(t - i));
}

constexpr std::array<Rgb, 5> kDiverging = {rgb8(40, 70, 190), rgb8(125, 160, 235),
                                           rgb8(236, 236, 232), rgb8(240, 150, 120),
                                           rgb8(185, 25, 40)};
constexpr std::array<Rgb, 6> kSequential = {rgb8(45, 20, 95),   rgb8(50, 75, 150),
                                            rgb8(35, 130, 150), rgb8(60, 175, 115),
                                            rgb8(170, 210, 70), rgb8(250, 235, 120)};
constexpr std::array<Rgb, kPastelCount> kPastel = {
    rgb8(246, 178, 170), rgb8(168, 206, 240), rgb8(190, 230, 170), rgb8(250, 220, 150),
    rgb8(210, 185, 235), rgb8(160, 225, 215), rgb8(245, 195, 225), rgb8(215, 215, 160),
    rgb8(185, 190, 240), rgb8(250, 200, 160), rgb8(175, 220, 235), rgb8(225, 240, 185)};

}  // namespace

Rgb mix(const Rgb& a, const Rgb& b, float t) {
  return {a.r + (b.r - a.r) * t, a.g + (b.g - a.g) * t, a.b + (b.b - a.b) * t};
}

Rgb scaled(const Rgb& c, float s) {
  return {std::clamp(c.r * s, 0.f, 1.f), std::clamp(c.g * s, 0.f, 1.f),
          std::clamp(c.b * s, 0.f, 1.f)};
}

std::uint8_t to_byte(float v) {
  return static_cast<std::uint8_t>(std::lround(std::clamp(v, 0.f, 1.f) * 255.f));
}

Rgb diverging_map(double t) {
  return ramp(kDiverging, (std::clamp(t, -1.0, 1.0) + 1) / 2);
}

Rgb sequential_map(double t) {
  return ramp(kSequential, t);
}

Rgb pastel(int i) {
  return kPastel[((i % kPastelCount) + kPastelCount) % kPastelCount];
}

}  // namespace specquad::render
