#include "specquad/render/camera.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>
#include <sstream>

namespace specquad::render {
namespace {

double radians(double deg) {
  return deg * std::numbers::pi / 180;
}

/// Unit vector from the scene towards a camera at (azimuth, elevation).
Eigen::Vector3d camera_direction(const View& v) {
  const double az = radians(v.azimuth_deg), el = radians(v.elevation_deg);
  return {std::sin(az) * std::cos(el), -std::cos(az) * std::cos(el), std::sin(el)};
}

}  // namespace

Eigen::Vector3d from_up_frame(char up, const Eigen::Vector3d& d) {
  if (up == 'y') return {d.x(), d.z(), -d.y()};
  if (up == 'x') return {d.z(), d.x(), d.y()};
  return d;
}

std::optional<View> parse_view(const std::string& text) {
  static const std::map<std::string, View> presets = {
      {"top", {0, 90}},   {"bottom", {0, -90}}, {"front", {0, 0}}, {"back", {180, 0}},
      {"left", {-90, 0}}, {"right", {90, 0}},   {"iso", {35, 30}}, {"three-quarter", {35, 30}}};
  if (const auto it = presets.find(text); it != presets.end()) return it->second;
  std::istringstream in(text);
  View v;
  char comma = 0;
  if (!(in >> v.azimuth_deg >> comma >> v.elevation_deg) || comma != ',' || !in.eof())
    return std::nullopt;
  if (!std::isfinite(v.azimuth_deg) || !(std::abs(v.elevation_deg) <= 90)) return std::nullopt;
  return v;
}

View auto_view(const Eigen::Vector3d& world_extent, char up) {
  // The extent in the up frame (from_up_frame maps its axes onto the world's, up to sign).
  Eigen::Vector3d extent;
  for (int k = 0; k < 3; ++k)
    extent(k) = from_up_frame(up, Eigen::Vector3d::Unit(k)).cwiseAbs().dot(world_extent);
  const double largest = extent.maxCoeff();
  if (largest > 0) {
    if (extent.z() < 1e-3 * largest) return {0, 90, up};
    if (extent.y() < 1e-3 * largest) return {0, 0, up};
    if (extent.x() < 1e-3 * largest) return {90, 0, up};
  }
  return {35, 30, up};
}

Camera::Camera(const View& view, const std::vector<Eigen::Vector3d>& points,
               const PixelRect& target, double margin) {
  back_ = from_up_frame(view.up, camera_direction(view));
  const Eigen::Vector3d model_up = from_up_frame(view.up, Eigen::Vector3d::UnitZ());
  const Eigen::Vector3d world_up = std::abs(back_.dot(model_up)) > 0.999
                                       ? from_up_frame(view.up, Eigen::Vector3d::UnitY())
                                       : model_up;
  right_ = world_up.cross(back_).normalized();
  up_ = back_.cross(right_);
  double xmin = 0, xmax = 0, ymin = 0, ymax = 0;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const double x = points[i].dot(right_), y = points[i].dot(up_);
    xmin = i ? std::min(xmin, x) : x, xmax = i ? std::max(xmax, x) : x;
    ymin = i ? std::min(ymin, y) : y, ymax = i ? std::max(ymax, y) : y;
  }
  const double m = margin * std::min(target.x1 - target.x0, target.y1 - target.y0);
  const double w = std::max(target.x1 - target.x0 - 2 * m, 1.0);
  const double h = std::max(target.y1 - target.y0 - 2 * m, 1.0);
  const double sx = xmax > xmin ? w / (xmax - xmin) : 1e30,
               sy = ymax > ymin ? h / (ymax - ymin) : 1e30;
  scale_ = std::min(sx, sy) < 1e30 ? std::min(sx, sy) : 1.0;
  cx_ = (xmin + xmax) / 2, cy_ = (ymin + ymax) / 2;
  px_ = (target.x0 + target.x1) / 2, py_ = (target.y0 + target.y1) / 2;
}

Eigen::Vector3d Camera::project(const Eigen::Vector3d& p) const {
  return {px_ + scale_ * (p.dot(right_) - cx_), py_ - scale_ * (p.dot(up_) - cy_), -p.dot(back_)};
}

}  // namespace specquad::render
