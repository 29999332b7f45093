#pragma once
// Validation (and, on request, repair) of a polygon soup into a manifold, consistently oriented
// triangle mesh. Every rejected input is one InvalidInput/TopologyError line naming the element.

#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "specquad/mesh/mesh_io.hpp"

namespace specquad::mesh {

struct CleanMeshOptions {
  /// Fix what can be fixed without guessing: merge exactly coincident vertices, drop degenerate
  /// faces (repeated index, zero area), orient consistently. Without it those are errors.
  bool repair = false;
  /// Faces with area below this fraction of the squared bounding-box diagonal count as zero-area.
  double zero_area_relative = 1e-12;
};

/// What clean_mesh changed. Counts are exact; `changes` has one human line per kind of change.
struct CleanMeshReport {
  std::int64_t input_vertices = 0;
  std::int64_t input_polygons = 0;
  std::int64_t dropped_unreferenced_vertices = 0;  ///< always done (a warning without --repair)
  std::int64_t merged_coincident_vertices = 0;     ///< repair only
  std::int64_t dropped_degenerate_faces = 0;       ///< repair only (repeated index or zero area)
  std::int64_t dropped_duplicate_faces = 0;        ///< repair only (same vertex set as another)
  std::int64_t flipped_faces = 0;                  ///< repair only (consistent orientation)
  std::int64_t triangulated_polygons = 0;          ///< polygons with more than 3 vertices
  std::int64_t triangles_from_polygons = 0;        ///< triangles those polygons became
  /// repair only: connected parts too small for the element size (prep-features, small_parts.hpp;
  /// their vertices are counted as unreferenced too)
  std::int64_t dropped_small_parts = 0;
  std::vector<std::string> changes;   ///< e.g. "dropped 1113 unreferenced vertices"
  std::vector<std::string> warnings;  ///< printed by the app as warnings
};

/// A clean triangle mesh and its relation to the input file's vertex numbering.
struct CleanMesh {
  Eigen::MatrixXd V;                ///< #V x 3 positions, input coordinates
  Eigen::MatrixXi F;                ///< #F x 3 vertex indices, consistently oriented
  Eigen::VectorXi input_vertex;     ///< #V: index of each vertex in the input file
  Eigen::VectorXi vertex_of_input;  ///< #input vertices: index in V, or -1 if dropped
  CleanMeshReport report;
};

/// Validates `soup` (from `label`, used in messages) and returns a clean triangle mesh.
/// Polygons with more than 3 vertices are triangulated (ear clipping in the polygon's best-fit
/// plane, so non-convex planar polygons give valid triangles; reported). Messages number vertices
/// as in the input (0-based) and faces by input polygon.
/// Throws InvalidInput for: no vertices or no faces, NaN/Inf coordinates, face index out of range,
/// faces with fewer than 3 vertices or (without repair) repeated indices or zero area;
/// TopologyError for non-manifold edges or vertices and (without repair) inconsistent
/// orientation or non-orientable surfaces.
CleanMesh clean_mesh(const PolygonSoup& soup, const CleanMeshOptions& options,
                     const std::string& label);

}  // namespace specquad::mesh
