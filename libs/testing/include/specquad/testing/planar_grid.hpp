#pragma once
// A procedural planar test mesh: the square [-1,1]^2 as an n x n grid of cells split into
// triangles (alternating diagonals), interior vertices jittered deterministically, CCW from +z.

#include <cmath>

#include <Eigen/Core>

namespace specquad::test {

struct PlanarGrid {
  Eigen::MatrixXd V;
  Eigen::MatrixXi F;
  int n = 0;
  int index(int i, int j) const { return j * (n + 1) + i; }
};

inline PlanarGrid planar_grid(int n, double jitter) {
  PlanarGrid g;
  g.n = n;
  g.V.resize((n + 1) * (n + 1), 3);
  const double h = 2.0 / n;
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) {
      double x = -1 + i * h, y = -1 + j * h;
      if (i > 0 && i < n && j > 0 && j < n) {
        x += jitter * h * std::sin(12.9898 * i + 78.233 * j);
        y += jitter * h * std::cos(39.3468 * i + 11.135 * j);
      }
      g.V.row(g.index(i, j)) << x, y, 0.0;
    }
  g.F.resize(2 * n * n, 3);
  int f = 0;
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const int a = g.index(i, j), b = g.index(i + 1, j), c = g.index(i + 1, j + 1),
                d = g.index(i, j + 1);
      if ((i + j) % 2 == 0) {
        g.F.row(f++) << a, b, c;
        g.F.row(f++) << a, c, d;
      } else {
        g.F.row(f++) << a, b, d;
        g.F.row(f++) << b, c, d;
      }
    }
  return g;
}

/// The boundary edges of the grid and its four corners, as prep-features would find them.
inline void grid_curves(const PlanarGrid& g, Eigen::MatrixXi& edges, std::vector<int>& corners) {
  const int n = g.n;
  edges.resize(4 * n, 2);
  int e = 0;
  for (int i = 0; i < n; ++i) {
    edges.row(e++) << g.index(i, 0), g.index(i + 1, 0);
    edges.row(e++) << g.index(i, n), g.index(i + 1, n);
    edges.row(e++) << g.index(0, i), g.index(0, i + 1);
    edges.row(e++) << g.index(n, i), g.index(n, i + 1);
  }
  corners = {g.index(0, 0), g.index(n, 0), g.index(0, n), g.index(n, n)};
}

}  // namespace specquad::test
