#pragma once
// The orthographic camera: a view direction (a named preset or azimuth/elevation), the automatic
// choice of view, and the framing of a set of points into a pixel rectangle.
//
// Conventions (z is up, the front view looks along +y):
// * azimuth, elevation in degrees; the camera sits in the direction
//   (sin az cos el, -cos az cos el, sin el) from the scene, so 0,0 is the front view, 90,0 the
//   right view and elevation 90 the top view.
// * presets: top (0,90) bottom (0,-90) front (0,0) back (180,0) left (-90,0) right (90,0) and
//   iso = three-quarter (35,30): front-right, from above.
// * screen "up" is world +z projected into the image plane; for top and bottom views (where z is
//   the view axis) it is +y.
// * a model whose up axis is y (common for scans and graphics models) or x is seen the same way
//   with View::up = 'y' or 'x': the axes above are then read in a right-handed frame with that
//   axis up (up 'y': the front view looks along -z, x stays to the right).

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace specquad::render {

/// A view direction as azimuth and elevation in degrees (see the file comment).
struct View {
  double azimuth_deg = 35, elevation_deg = 30;
  char up = 'z';  ///< the world axis that is "up": 'x', 'y' or 'z'
};

/// A direction given in the z-up frame of the conventions above, in world coordinates for a
/// model whose up axis is `up` ('x', 'y' or 'z').
Eigen::Vector3d from_up_frame(char up, const Eigen::Vector3d& d);

/// Parses "top|bottom|front|back|left|right|iso|three-quarter" or "AZ,EL" (degrees, elevation in
/// [-90, 90]). Returns nullopt for anything else.
std::optional<View> parse_view(const std::string& text);

/// The automatic view for points spanning `extent` (the bounding box's side lengths): planar
/// inputs (one side below 1e-3 of the largest) are seen along their normal axis (top for a z-flat
/// domain, front for y-flat, right for x-flat), everything else from the three-quarter view.
/// `up` is the model's up axis; the result has it too.
View auto_view(const Eigen::Vector3d& extent, char up = 'z');

/// A pixel rectangle [x0, x1) x [y0, y1).
struct PixelRect {
  double x0 = 0, y0 = 0, x1 = 0, y1 = 0;
};

/// An orthographic camera mapping scene points to pixel coordinates plus depth.
class Camera {
 public:
  /// Looks along `view`; the points are centred in `target` with `margin` (a fraction of the
  /// rectangle's smaller side) left free on every side and the largest scale that fits.
  Camera(const View& view, const std::vector<Eigen::Vector3d>& points, const PixelRect& target,
         double margin);

  /// (pixel x, pixel y, depth): x to the right, y down, depth along the view direction in scene
  /// units (smaller is nearer).
  Eigen::Vector3d project(const Eigen::Vector3d& p) const;
  /// Unit vector from the scene towards the camera.
  const Eigen::Vector3d& towards_camera() const { return back_; }
  /// Screen right and up as world unit vectors.
  const Eigen::Vector3d& right() const { return right_; }
  const Eigen::Vector3d& up() const { return up_; }
  /// Pixels per scene unit.
  double scale() const { return scale_; }

 private:
  Eigen::Vector3d back_, right_, up_;
  double scale_ = 1, cx_ = 0, cy_ = 0, px_ = 0, py_ = 0;
};

}  // namespace specquad::render
