#pragma once
// The input's boundary and feature curves as arc-length parameterised polylines, for the steps
// that slide curve vertices along their curves (balance_curve_chords, align_curve_vertices).

#include <array>
#include <vector>

#include <Eigen/Core>

#include "specquad/subdivide/catmull_clark.hpp"

namespace specquad::subdivide::detail {

/// One input curve as an ordered polyline with cumulative arc length s (s[0] = 0), in the
/// target's coordinates. A closed curve repeats its first point at the end.
struct Polyline {
  std::vector<Eigen::Vector3d> p;
  std::vector<double> s;
  bool closed = false;
  bool usable = false;
  double length() const { return s.empty() ? 0.0 : s.back(); }
};

/// The polylines of every curve id in `target` (index = curve id; unusable where the curve's
/// edges do not form one simple path or loop).
std::vector<Polyline> curve_polylines(const ProjectionTarget& target);

/// Arc-length parameter of the point of `pl` closest to x.
double parameter_of(const Polyline& pl, const Eigen::Vector3d& x);

/// The point of `pl` at arc length t (wrapped on a closed curve, clamped on an open one).
Eigen::Vector3d point_at(const Polyline& pl, double t);

/// Largest distance from the curve between arc lengths t0 < t1 (t1 may pass the end of a closed
/// curve) to the chord joining its ends: reached at a polyline vertex, since the distance to a
/// segment is convex along each straight piece.
double chord_gap(const Polyline& pl, double t0, double t1);

/// Per vertex of `m`: its two neighbours along curve edges of its own curve (-1, -1 if it has
/// not exactly two).
std::vector<std::array<int, 2>> curve_neighbours(const quadmesh::QuadMesh& m);

}  // namespace specquad::subdivide::detail
