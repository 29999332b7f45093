#pragma once
// Catmull-Clark subdivision of a pure quad mesh with creases on its boundary and feature curves,
// each new vertex projected back onto the input surface (curve vertices onto their curve).

#include "specquad/quadmesh/quad_mesh.hpp"
#include "specquad/spatial/closest_point.hpp"

namespace specquad::subdivide {

/// One level without projection. Face points at face centroids; edge points at midpoints on
/// curve edges and the usual (ends + adjacent face points) / 4 elsewhere; vertex points by the
/// smooth rule (Q + 2R + (n - 3)P) / n, the crease rule (e1 + 6P + e2) / 8 on vertices with two
/// curve edges, fixed at corners and where three or more curve edges meet. Vertex ids of the
/// old vertices are kept; curve edges are split, corners kept. Throws InvalidInput on a
/// non-manifold edge.
quadmesh::QuadMesh catmull_clark(const quadmesh::QuadMesh& mesh);

/// The input surface to project onto: its triangles and its curves (curve edges with ids).
struct ProjectionTarget {
  const spatial::TriangleQuery* surface = nullptr;
  Eigen::MatrixXi curve_edges;       ///< #C x 2, vertices of surface->V()
  Eigen::VectorXi curve_edge_curve;  ///< #C
};

/// Moves every vertex that is not a corner to the closest point of the surface, or of its own
/// curve when it has one (vertex_curve >= 0). Returns the largest distance moved.
double project_onto_input(const ProjectionTarget& target, quadmesh::QuadMesh& mesh);

}  // namespace specquad::subdivide
