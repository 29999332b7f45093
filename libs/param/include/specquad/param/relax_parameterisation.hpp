#pragma once
// The whole of param-relax on arrays: per-cell maps, seamless relaxation, relabelling, the
// relaxed node positions and the figures the manifest reports. Also the reading of what it needs
// from an msc state (and the prep state upstream of it), shared with subdivide.

#include <vector>

#include <Eigen/Core>

#include "specquad/core/phase_timer.hpp"
#include "specquad/param/param_locator.hpp"
#include "specquad/param/seamless_relaxation.hpp"
#include "specquad/store/state.hpp"

namespace specquad::param {

/// The surface and layout param-relax works on, rebuilt from an msc state and its prep state.
struct LayoutContext {
  Eigen::MatrixXd V;  ///< prep V (normalised coordinates)
  Eigen::MatrixXi F;
  mesh::EdgeTopology topo;
  std::vector<char> curve_edge;          ///< #E
  std::vector<int> edge_curve;           ///< #E: curve id of a curve edge, -1 elsewhere
  std::vector<std::uint8_t> curve_kind;  ///< per curve id: 0 boundary, 1 feature
  std::vector<int> arc_curve;            ///< #A: the curve an arc runs along, -1 for interior arcs
  std::vector<char> corner;              ///< #V: prep corner
  Eigen::VectorXi node_type, node_cell, node_curve;
  Eigen::MatrixXd node_position;  ///< as extract-msc placed them
  Eigen::MatrixXi cell_arcs;      ///< #C x 4
  Eigen::MatrixXi arc_nodes;      ///< #A x 2 (saddle, extremum)
  Eigen::Matrix4d to_input;       ///< normalised -> input coordinates (prep transform inverted)
  BarycentricSubdivision bs;
  QuadLayout layout;
  CellPatches patches;
  std::vector<std::vector<std::pair<int, int>>> node_cells;  ///< per node: (cell, corner k)
  std::vector<int> point_triangle;       ///< per subdivision point: a small triangle at it
  int n_tails_unzipped = 0;              ///< merged arc pairs separated (merged_arcs.hpp)
  std::vector<int> moved_corner_points;  ///< corners moved to merge points (held fixed)
};

/// Reads the msc state's layout and the prep state's mesh and curves, and builds the patches.
/// Throws InvalidInput if `msc` is not an extract-msc state, has no prep state upstream, or its
/// layout is not pure quad.
LayoutContext read_layout_context(const store::StateReader& msc);

struct RelaxedParameterisation {
  CellParameterisation param;     ///< relabelled, relaxed
  Eigen::MatrixXd node_position;  ///< #nodes x 3, normalised coordinates, on the surface
  Eigen::VectorXi node_face;      ///< #nodes: face of the input mesh holding the node
  Eigen::MatrixXd node_bary;      ///< #nodes x 3: barycentric coordinates in it
  Eigen::VectorXd node_move;      ///< #nodes: distance from extract-msc's position
  Eigen::VectorXd distortion_initial, distortion_final;  ///< per cell
  int n_flipped_initial = 0, n_flipped_final = 0;
  /// Nodes left where extract-msc put them: the cells around them disagree about where their
  /// corner lies (or one is not parameterised).
  int n_nodes_kept = 0;
  RelaxationResult relaxation;
};

/// Options of param-relax.
struct RelaxOptions {
  /// Relax (default) or keep the independent per-cell maps (--no-relax).
  bool relax = true;
};

/// Runs both steps on the context; `timer` (may be null) gets one phase per step.
RelaxedParameterisation relax_parameterisation(const LayoutContext& ctx, const RelaxOptions& o,
                                               PhaseTimer* timer = nullptr);

/// Mean distance between the two nodes of an arc (normalised units).
double mean_arc_chord(const LayoutContext& ctx);

/// A hit exactly on subdivision point x (any small triangle with that corner).
ParamLocator::Hit at_point(const LayoutContext& ctx, int x);

}  // namespace specquad::param
