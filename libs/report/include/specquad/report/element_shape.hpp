#pragma once
// Shape of single quads: element normal, scaled Jacobian, corner angles, aspect ratio
// (docs/QUALITY.md, "Element shape"), and their statistics over a mesh.

#include <array>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace specquad::report {

/// A quad's corners p[0..3], counter-clockwise.
using QuadCorners = std::array<Eigen::Vector3d, 4>;

/// The quad's corners from V (#V x 3) and row q of Q.
QuadCorners quad_corners(const Eigen::MatrixXd& V, const Eigen::MatrixXi& Q, int q);

/// The element normal: the unit vector along (p2 - p0) x (p3 - p1), the direction of the quad's
/// vector area (for a planar quad its plane's normal; for a non-planar one the mean normal of its
/// bilinear patch). Zero if the diagonals are parallel or degenerate.
Eigen::Vector3d quad_normal(const QuadCorners& p);

/// Scaled Jacobian of corner i: n . (e1 x e2) / (|e1| |e2|) with e1 = p[i+1] - p[i],
/// e2 = p[i-1] - p[i] and n = quad_normal(p); 0 if an edge or the normal is degenerate.
/// In [-1, 1]; 1 for a right angle, sin(angle) for a planar convex corner.
double corner_scaled_jacobian(const QuadCorners& p, int i);

/// The quad's scaled Jacobian: the minimum over its four corners.
double scaled_jacobian(const QuadCorners& p);

/// Corner angles in degrees, in [0, 360): the angle between e1 and e2 (as above), replaced by
/// 360 minus it where the corner turns against the element normal (a reflex or inverted corner).
std::array<double, 4> corner_angles_deg(const QuadCorners& p);

/// Aspect ratio: longest edge / shortest edge (>= 1); +infinity if an edge has zero length.
double aspect_ratio(const QuadCorners& p);

/// One of a mesh's worst-shaped quads, for finding it: its row in Q (0-based; the (quad+1)-th face
/// of quad.obj), its scaled Jacobian, and its centroid (mean of the four corners, V's coordinates).
struct WorstQuad {
  int quad = -1;
  double scaled_jacobian = 0;
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
};

/// How many quads shape_figures lists in ShapeFigures::worst.
constexpr int kWorstQuadsListed = 10;

/// Shape statistics over all quads of a mesh. Angles in degrees. NaN where there are no quads.
struct ShapeFigures {
  double min_scaled_jacobian = 0;
  double p01_scaled_jacobian = 0;  ///< 1st percentile (nearest rank: ceil(0.01 n)-th smallest)
  double mean_scaled_jacobian = 0;
  double fraction_scaled_jacobian_below_half = 0;
  int n_inverted = 0;  ///< quads with scaled Jacobian <= 0
  double fraction_inverted = 0;
  double min_angle_deg = 0;
  double max_angle_deg = 0;
  double mean_angle_deviation_deg = 0;  ///< mean over all corners of |angle - 90|
  double max_aspect_ratio = 0;
  double mean_aspect_ratio = 0;
  /// The kWorstQuadsListed quads of lowest scaled Jacobian (fewer if the mesh has fewer), lowest
  /// first, ties by quad index.
  std::vector<WorstQuad> worst;
};

/// The statistics over the quads Q (#Q x 4) of V.
ShapeFigures shape_figures(const Eigen::MatrixXd& V, const Eigen::MatrixXi& Q);

}  // namespace specquad::report
