#pragma once
// Small quad meshes for the exporter tests.

#include <array>
#include <sstream>
#include <string>
#include <vector>

#include "specquad/quadmesh/quad_mesh.hpp"

namespace specquad::quadmesh::test {

/// A grid of nx x ny quads over [0,1] x [0,1.4] with a small z bump (coordinates that need all 17
/// digits). Vertex (i, j) is j * (nx + 1) + i. Boundary curves 0 bottom, 1 right, 2 top, 3 left;
/// the four corners.
inline QuadMesh grid_mesh(int nx = 3, int ny = 2) {
  QuadMesh m;
  const int row = nx + 1;
  m.V.resize(row * (ny + 1), 3);
  for (int j = 0; j <= ny; ++j)
    for (int i = 0; i <= nx; ++i)
      m.V.row(j * row + i) << i / double(nx), j * 1.4 / ny, 1e-3 * i * j / 3.0;
  m.Q.resize(nx * ny, 4);
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i)
      m.Q.row(j * nx + i) << j * row + i, j * row + i + 1, (j + 1) * row + i + 1, (j + 1) * row + i;
  std::vector<std::array<int, 3>> edges;  // a, b, curve
  for (int i = 0; i < nx; ++i) edges.push_back({i, i + 1, 0});
  for (int j = 0; j < ny; ++j) edges.push_back({j * row + nx, (j + 1) * row + nx, 1});
  for (int i = nx; i > 0; --i) edges.push_back({ny * row + i, ny * row + i - 1, 2});
  for (int j = ny; j > 0; --j) edges.push_back({j * row, (j - 1) * row, 3});
  m.curve_edges.resize(static_cast<Eigen::Index>(edges.size()), 2);
  m.curve_edge_curve.resize(static_cast<Eigen::Index>(edges.size()));
  m.vertex_curve = Eigen::VectorXi::Constant(m.V.rows(), -1);
  for (std::size_t e = 0; e < edges.size(); ++e) {
    m.curve_edges.row(e) << edges[e][0], edges[e][1];
    m.curve_edge_curve(e) = edges[e][2];
    m.vertex_curve(edges[e][0]) = edges[e][2];
  }
  m.curve_kind.assign(4, CurveKind::Boundary);
  m.corners.resize(4);
  m.corners << 0, nx, ny * row + nx, ny * row;
  return m;
}

/// grid_mesh() plus a feature curve 4 up the grid line x = 1/3 (vertices 1, 5, 9).
inline QuadMesh grid_with_feature() {
  QuadMesh m = grid_mesh();
  const Eigen::Index n = m.curve_edges.rows();
  m.curve_edges.conservativeResize(n + 2, 2);
  m.curve_edges.row(n) << 1, 5;
  m.curve_edges.row(n + 1) << 5, 9;
  m.curve_edge_curve.conservativeResize(n + 2);
  m.curve_edge_curve.tail(2).setConstant(4);
  m.curve_kind.push_back(CurveKind::Feature);
  m.vertex_curve(5) = 4;
  return m;
}

/// grid_mesh() with no curves and no corners.
inline QuadMesh grid_without_curves() {
  QuadMesh m = grid_mesh();
  m.curve_edges.resize(0, 2);
  m.curve_edge_curve.resize(0);
  m.curve_kind.clear();
  m.corners.resize(0);
  m.vertex_curve.setConstant(-1);
  return m;
}

/// The lines of `text`, without their newlines.
inline std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

/// The whitespace-separated words of `line`.
inline std::vector<std::string> words_of(const std::string& line) {
  std::vector<std::string> words;
  std::istringstream in(line);
  for (std::string w; in >> w;) words.push_back(w);
  return words;
}

}  // namespace specquad::quadmesh::test
