#pragma once
// Where the complex lies on the surface, and the figures extract-msc reports about it.

#include <map>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "specquad/msc/morse_smale_complex.hpp"

namespace specquad::msc {

/// Node positions: a minimum at its vertex, a saddle at its edge's midpoint, a maximum at its
/// face's barycentre; also as (face, barycentric coordinates) on the mesh.
struct NodeGeometry {
  Eigen::MatrixXd position;  ///< #nodes x 3, in V's coordinates
  Eigen::VectorXi face;      ///< #nodes
  Eigen::MatrixXd bary;      ///< #nodes x 3, weights of the face's vertices F(face, 0..2)
};
NodeGeometry node_geometry(const MeshComplex& c, const Eigen::MatrixXd& V,
                           const MorseSmaleComplex& msc);

/// Each arc as a polyline from its saddle to its extremum: descending arcs through vertices,
/// ascending arcs through edge midpoints and face barycentres. Ragged: offsets (#arcs + 1).
struct ArcPolylines {
  std::vector<std::int64_t> offsets;
  Eigen::MatrixXd points;  ///< #points x 3
  /// #points: each point as a point of the barycentric subdivision: a vertex v, an edge
  /// midpoint #V + e, a face barycentre #V + #E + t.
  std::vector<int> point_ids;
};
ArcPolylines arc_polylines(const MeshComplex& c, const Eigen::MatrixXd& V,
                           const MorseSmaleComplex& msc);

/// The manifest's figures (names as in the MSC issue).
struct MscMetrics {
  int n_minima = 0, n_saddles = 0, n_maxima = 0, n_nodes_on_curves = 0;
  int n_arcs = 0, n_cells = 0, n_quad_cells = 0;
  std::map<std::string, int> cells_by_kind;
  int euler_characteristic = 0;        ///< of the surface
  int euler_msc = 0;                   ///< nodes - arcs + cells
  double feature_coverage = 1.0;       ///< curve edge length on descending arcs / all curve length
  double corners_as_nodes = 1.0;       ///< corners that are nodes / corners
  int n_irregular_interior_nodes = 0;  ///< off-curve nodes whose valence is not 4
  std::vector<int> valence;            ///< #nodes: arcs incident to each node
};
MscMetrics msc_metrics(const MeshComplex& c, const Eigen::MatrixXd& V,
                       const MorseSmaleComplex& msc);

/// The coarse quad layout as OBJ text: nodes as vertices, each cell as a face over its corners.
std::string layout_obj(const NodeGeometry& geometry, const MorseSmaleComplex& msc);

}  // namespace specquad::msc
