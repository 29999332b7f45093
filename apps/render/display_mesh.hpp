#pragma once
// A polygon mesh as the quad picture shows it: faces, the edges to draw red (boundary and feature
// curves), corners, and the irregular vertices.
//
// Irregular: an interior vertex whose valence (number of edge neighbours) is not 4, a boundary
// vertex whose valence is not 3, except corners. "Deficit" (interior valence < 4, boundary < 3)
// and "excess" (interior > 4, boundary > 3) get different marker colours; in a quad mesh they are
// the valence-3 and valence-5+ vertices.

#include <array>
#include <filesystem>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "specquad/quadmesh/quad_mesh.hpp"

namespace specquad::render_app {

struct DisplayMesh {
  Eigen::MatrixXd V;                    ///< #V x 3
  std::vector<std::vector<int>> faces;  ///< polygons, counter-clockwise
  std::vector<std::array<int, 2>> curve_edges;
  std::vector<int> corners;
};

/// Valence classes of irregular vertices.
struct Irregular {
  std::vector<int> deficit, excess;  ///< vertex ids
};

/// The QuadMesh's faces, curve edges and corners.
DisplayMesh from_quad_mesh(const quadmesh::QuadMesh& mesh);
/// Reads the v and f lines of an OBJ file (other lines ignored; v/vt/vn and negative indices
/// accepted). Curve edges: the boundary edges and the sharp edges (faces meeting at more than 30
/// degrees, prep-features' default); corners: boundary vertices of valence 2 and vertices where
/// three or more curve edges meet.
/// Throws InvalidInput naming the file and line on malformed input.
DisplayMesh read_obj(const std::filesystem::path& file);
/// Every undirected edge once (a < b), in first-seen order.
std::vector<std::array<int, 2>> unique_edges(const DisplayMesh& mesh);
/// The irregular vertices (see the file comment).
Irregular irregular_vertices(const DisplayMesh& mesh);

}  // namespace specquad::render_app
