#pragma once
// The Morse-Smale complex of a quasi-eigenfunction: nodes (minima, saddles, maxima), arcs
// (separatrices, as polylines on the surface) and cells, which are quads min-saddle-max-saddle
// when f behaves. Topology from the stratified discrete gradient (discrete_gradient.hpp), cells
// from cutting the surface along the arcs (a barycentric subdivision of the triangles).

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "specquad/msc/discrete_gradient.hpp"

namespace specquad::msc {

enum class NodeType : std::uint8_t { Minimum = 0, Saddle = 1, Maximum = 2 };

/// A critical cell: a vertex (minimum), an edge (saddle) or a face (maximum).
struct Node {
  NodeType type;
  int cell;  ///< vertex, edge or face index
};

/// A separatrix from a saddle to an extremum.
struct Arc {
  int saddle;       ///< node id
  int extremum;     ///< node id (a minimum for descending arcs, a maximum for ascending ones)
  bool descending;  ///< along vertices and edges (true) or through faces (false)
  std::vector<int> cells;  ///< descending: the vertices from the saddle edge's end to the minimum;
                           ///< ascending: the faces from the saddle's coface to the maximum
};

/// Kinds of cell, as counted in the manifest.
enum class CellKind : std::uint8_t {
  Quad = 0,          ///< min-saddle-max-saddle, four distinct nodes
  RepeatedNode = 1,  ///< four corners but a node appears twice
  Bigon = 2,         ///< two sides: two arcs sharing both ends
  Polygon = 3,       ///< more than four sides
  NoSaddle = 4,      ///< no saddle on its boundary (e.g. the whole surface)
};
std::string cell_kind_name(CellKind k);

/// A cell with its corners in counter-clockwise order (seen from the surface's orientation),
/// starting at its minimum: m, s, M, s', ... and the arc between consecutive corners.
struct Cell {
  CellKind kind = CellKind::Quad;
  std::vector<int> corners;  ///< node ids
  std::vector<int> arcs;     ///< arc ids, arcs[k] joins corners[k] and corners[k+1 mod n]
  int minimum = -1, maximum = -1;
};

/// Options of extract-msc.
struct MscOptions {
  /// Cancel min-saddle and saddle-max pairs whose persistence is below this fraction of the range
  /// of f. --persistence
  double persistence = 0.01;
  /// Remove degenerate cells (a saddle whose two arcs end at one extremum, enclosing an extremum
  /// with a single arc) by cancelling the enclosed extremum with that saddle. --repair /
  /// --no-repair
  bool repair = true;
  /// Persistence relative to the local amplitude of f (a pair's persistence is divided by the
  /// relative local amplitude at its saddle, see local_amplitude.hpp) instead of the global range
  /// alone. --local-persistence / --global-persistence. Takes effect where the caller passes the
  /// amplitude to morse_smale_complex.
  bool local_persistence = true;
};

struct MorseSmaleComplex {
  std::vector<Node> nodes;
  std::vector<Arc> arcs;
  std::vector<Cell> cells;
  std::vector<int> vertex_minimum;  ///< #V: node id of the minimum each vertex flows down to
  std::vector<int> face_maximum;    ///< #F: node id of the maximum each face flows up to
  /// 6 #F: the cell of each small triangle of the barycentric subdivision; small triangle
  /// 6t + 2k + j of face t lies at corner F(t, k) (j = 0) or F(t, k+1) (j = 1) of edge slot k
  /// (the edge from F(t,k) to F(t,k+1)), with that edge's midpoint and t's barycentre.
  std::vector<int> sector_cell;
  int n_pairs_cancelled = 0;
  int n_cells_repaired = 0;  ///< degenerate cells removed by cancelling an enclosed extremum
  /// of which: minima on a curve without a saddle of its own, cancelled with an interior saddle
  int n_curves_without_saddle = 0;
  /// of which: curve minima with a cell whose both sides at the minimum run along the curve (a
  /// 180-degree corner), cancelled with a curve saddle next to them
  int n_flat_curve_minima = 0;
  /// of which: extrema with two arcs (a doublet of cells), cancelled with the nearer saddle
  int n_two_arc_extrema = 0;
  /// of which: saddles whose two descending (ascending) arcs end at one extremum, cancelled with
  /// an extremum of the other kind
  int n_double_arcs = 0;
  double persistence_threshold = 0.0;  ///< absolute, in units of f
  std::vector<std::string> warnings;   ///< curve stretches where f does not behave, etc.
};

/// The end of every warning about a corner next to a saddle on its curve (f decreases from the
/// corner along the curve), so that a caller can tell those from the others.
inline constexpr const char* kCornerNotMinimum = "the corner is not a minimum of f there";

/// Computes the complex of f (#V) on the mesh complex (curves and corners included). `amplitude`
/// (#V, relative_local_amplitude) makes the persistence threshold local when
/// options.local_persistence is set; without it the threshold is global. `V` (#V x 3, the
/// vertex positions) enables the repair of flat corners at curve minima (docs/DESIGN.md, "Flat
/// curve minima"); without it that repair is skipped.
MorseSmaleComplex morse_smale_complex(const MeshComplex& complex, const Eigen::VectorXd& f,
                                      const MscOptions& options,
                                      const Eigen::VectorXd* amplitude = nullptr,
                                      const Eigen::MatrixXd* V = nullptr);

// Steps, exposed for tests.

/// The extremum a separatrix starting at `start` reaches: for a vertex, following vertex->edge
/// pairs down; for a face, following face->edge->other face up. Returns the cells visited.
std::vector<int> descend(const MeshComplex& c, const DiscreteGradient& g, int vertex);
std::vector<int> ascend(const MeshComplex& c, const DiscreteGradient& g, int face);

/// Cancels the saddle edge `saddle` with the extremum its gradient path from `start` (an end vertex
/// if `descending`, else a coface) reaches, by reversing that path. Refuses (returns false) if the
/// pair is not joined by exactly one path, crosses strata, or the extremum is a corner.
/// `across_strata` lets an interior saddle cancel a (non-corner) minimum on a curve: only the
/// repair of a curve that has no saddle of its own uses it (docs/DESIGN.md, "Curves without a
/// saddle").
bool cancel_pair(const MeshComplex& c, DiscreteGradient& g, int saddle, int start, bool descending,
                 bool across_strata = false);

/// Cancels pairs below `threshold` (absolute) in order of persistence, never touching corners and
/// never pairing across strata (curve cells only with curve cells). With `amplitude` (#V, in
/// (0, 1]), a pair's persistence is divided by the larger amplitude at its saddle's two ends.
/// Returns the number cancelled.
int simplify_by_persistence(const MeshComplex& c, const Eigen::VectorXd& f, double threshold,
                            DiscreteGradient& g, const Eigen::VectorXd* amplitude = nullptr);

}  // namespace specquad::msc
