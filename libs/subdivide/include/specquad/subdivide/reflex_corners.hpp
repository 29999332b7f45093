#pragma once
// Corners that one layout cell cannot cover well: a cell whose corner sits on a corner of the
// input and fills, alone, the whole sector between the two curves there. A quad's corner can open
// to less than 180 degrees only, so where that sector is wider (a re-entrant corner, or the far
// side of two curves meeting at a small angle) the quad is inverted or flat, whatever its other
// vertices do. subdivide pillows such quads (resample_layout's `pillow_cells`): two quads share
// the sector at the corner instead of one.

#include <vector>

#include <Eigen/Core>

#include "specquad/param/relax_parameterisation.hpp"

namespace specquad::subdivide {

/// The angle (radians) that the triangles around vertex p sweep counter-clockwise (seen from the
/// side the faces' orientation makes outside) from edge (p, from) to edge (p, to): the sum of
/// their angles at p. `faces_at_p` lists the faces of F that contain p (any order). NaN if from
/// == to or the walk reaches the surface boundary before `to`.
double surface_sector_angle(const Eigen::MatrixXd& V, const Eigen::MatrixXi& F,
                            const std::vector<int>& faces_at_p, int p, int from, int to);

/// A layout cell alone in a wide sector at a corner.
struct ReflexCorner {
  int cell = -1;       ///< the cell; its corner 0 (its minimum) is the corner
  int vertex = -1;     ///< the corner's prep vertex
  double angle = 0.0;  ///< the sector the cell fills there, radians on the input surface
};

/// The cells whose corner 0 is a minimum on a prep corner vertex that the cell reaches (not a
/// merged-arc corner), whose two sides at it (sides 0 and 3) run along curves, and for which the
/// sector between those curves' first edges at the corner (surface_sector_angle, from the side-0
/// curve to the side-3 curve) exceeds `min_angle` radians. Each side's first edge is the curve
/// edge at the corner with the arc's curve id, the one pointing most nearly at the arc's other
/// node when there are two. Sorted by cell.
std::vector<ReflexCorner> reflex_corner_cells(const param::LayoutContext& ctx, double min_angle);

}  // namespace specquad::subdivide
