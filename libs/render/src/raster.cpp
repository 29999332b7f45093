#include "specquad/render/raster.hpp"

#include <algorithm>
#include <cmath>

namespace specquad::render {
namespace {

/// Twice the signed area of (a, b, p) in screen coordinates.
double edge(const ScreenPoint& a, const ScreenPoint& b, double px, double py) {
  return (b.x() - a.x()) * (py - a.y()) - (b.y() - a.y()) * (px - a.x());
}

/// edge(a, b, p) as the linear function A px + B py + C, with the coefficients computed from the
/// endpoints in a canonical order and negated for the other direction: the two triangles sharing
/// an edge evaluate exactly opposite values, so rounding cannot make both miss a pixel on it.
struct EdgeFunction {
  double A, B, C;
  EdgeFunction(const ScreenPoint& a, const ScreenPoint& b) {
    const bool ordered = a.x() < b.x() || (a.x() == b.x() && a.y() < b.y());
    const ScreenPoint& p = ordered ? a : b;
    const ScreenPoint& q = ordered ? b : a;
    const double sign = ordered ? 1 : -1;
    A = -sign * (q.y() - p.y());
    B = sign * (q.x() - p.x());
    C = sign * ((q.y() - p.y()) * p.x() - (q.x() - p.x()) * p.y());
  }
  double operator()(double px, double py) const { return A * px + B * py + C; }
};

/// Top-left rule for a triangle with positive area in these coordinates (y down, so positive
/// area is clockwise on screen): an edge owns the pixels exactly on it if it is a top edge
/// (horizontal, the other vertex below) or a left edge (going up).
bool owns_boundary(const ScreenPoint& a, const ScreenPoint& b) {
  const double dx = b.x() - a.x(), dy = b.y() - a.y();
  return (dy == 0 && dx > 0) || dy < 0;
}

/// Paints the disc of radius r around (cx, cy) with `c` (colour only).
void stamp(Framebuffer& fb, double cx, double cy, double r, const Rgb& c) {
  const int x0 = static_cast<int>(std::floor(cx - r)), x1 = static_cast<int>(std::ceil(cx + r));
  const int y0 = static_cast<int>(std::floor(cy - r)), y1 = static_cast<int>(std::ceil(cy + r));
  for (int y = y0; y <= y1; ++y)
    for (int x = x0; x <= x1; ++x) {
      const double dx = x + 0.5 - cx, dy = y + 0.5 - cy;
      if (dx * dx + dy * dy <= r * r) fb.paint(x, y, c);
    }
}

}  // namespace

void draw_triangle(Framebuffer& fb, const ScreenPoint (&p)[3], const Rgb (&c)[3]) {
  double area = edge(p[0], p[1], p[2].x(), p[2].y());
  if (area == 0 || !std::isfinite(area)) return;
  // Orient so that area > 0 (clockwise on screen); carry the colours along.
  const int i1 = area > 0 ? 1 : 2, i2 = area > 0 ? 2 : 1;
  const ScreenPoint& a = p[0];
  const ScreenPoint& b = p[i1];
  const ScreenPoint& d = p[i2];
  area = std::abs(area);
  const int x0 = std::max(0, static_cast<int>(std::floor(std::min({a.x(), b.x(), d.x()}))));
  const int x1 =
      std::min(fb.width() - 1, static_cast<int>(std::ceil(std::max({a.x(), b.x(), d.x()}))));
  const int y0 = std::max(0, static_cast<int>(std::floor(std::min({a.y(), b.y(), d.y()}))));
  const int y1 =
      std::min(fb.height() - 1, static_cast<int>(std::ceil(std::max({a.y(), b.y(), d.y()}))));
  // Depth gradient per pixel: the slope that overlays may use as their tolerance.
  const double dzdx =
      ((b.z() - a.z()) * (d.y() - a.y()) - (d.z() - a.z()) * (b.y() - a.y())) / area;
  const double dzdy =
      ((d.z() - a.z()) * (b.x() - a.x()) - (b.z() - a.z()) * (d.x() - a.x())) / area;
  const float slope = static_cast<float>(std::abs(dzdx) + std::abs(dzdy));
  const bool own0 = owns_boundary(b, d), own1 = owns_boundary(d, a), own2 = owns_boundary(a, b);
  const EdgeFunction e0(b, d), e1(d, a), e2(a, b);
  const Rgb &ca = c[0], &cb = c[i1], &cd = c[i2];
  for (int y = y0; y <= y1; ++y) {
    const double py = y + 0.5;
    for (int x = x0; x <= x1; ++x) {
      const double px = x + 0.5;
      const double w0 = e0(px, py), w1 = e1(px, py), w2 = e2(px, py);
      if (w0 < 0 || w1 < 0 || w2 < 0) continue;
      if ((w0 == 0 && !own0) || (w1 == 0 && !own1) || (w2 == 0 && !own2)) continue;
      const double l0 = w0 / area, l1 = w1 / area, l2 = w2 / area;
      const float z = static_cast<float>(l0 * a.z() + l1 * b.z() + l2 * d.z());
      if (!(z < fb.depth(x, y))) continue;  // hidden: skip the colour
      const Rgb col{static_cast<float>(l0 * ca.r + l1 * cb.r + l2 * cd.r),
                    static_cast<float>(l0 * ca.g + l1 * cb.g + l2 * cd.g),
                    static_cast<float>(l0 * ca.b + l1 * cb.b + l2 * cd.b)};
      fb.test_and_set(x, y, z, slope, col);
    }
  }
}

bool overlay_visible(const Framebuffer& fb, int x, int y, double z, double bias) {
  if (!fb.contains(x, y)) return false;
  const float surface = fb.depth(x, y);
  if (surface == kFarDepth) return true;
  // The slope term is capped so a pixel next to a silhouette cannot reveal what is far behind.
  return z <= surface + bias + std::min(2.0 * fb.slope(x, y), 8.0 * bias);
}

void draw_line(Framebuffer& fb, const ScreenPoint& a, const ScreenPoint& b,
               const OverlayStyle& style) {
  const double length = std::hypot(b.x() - a.x(), b.y() - a.y());
  const int steps = std::max(1, static_cast<int>(std::ceil(length / 0.5)));
  const double r = std::max(style.width_px / 2, 0.5);
  for (int s = 0; s <= steps; ++s) {
    const ScreenPoint q = a + (b - a) * (static_cast<double>(s) / steps);
    const int x = static_cast<int>(std::floor(q.x())), y = static_cast<int>(std::floor(q.y()));
    if (overlay_visible(fb, x, y, q.z(), style.bias)) stamp(fb, q.x(), q.y(), r, style.color);
  }
}

void draw_disc(Framebuffer& fb, const ScreenPoint& centre, const OverlayStyle& style,
               double outline_px) {
  const int x = static_cast<int>(std::floor(centre.x())),
            y = static_cast<int>(std::floor(centre.y()));
  if (!overlay_visible(fb, x, y, centre.z(), style.bias)) return;
  const double r = style.width_px / 2;
  stamp(fb, centre.x(), centre.y(), r, rgb8(20, 20, 20));
  stamp(fb, centre.x(), centre.y(), std::max(r - outline_px, 0.5), style.color);
}

}  // namespace specquad::render
