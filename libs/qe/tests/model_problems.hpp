#pragma once
// Model problems for the QE tests, built here so that the tests do not depend on the operators
// library: the 1D and 2D finite-difference versions of paper eqs. 2-3 and 6-7, random well-posed
// QPs, and a cot Laplacian on an icosphere.

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>
#include <random>
#include <utility>
#include <vector>

#include <Eigen/Core>
#include <Eigen/SparseCore>

#include "specquad/qe/quasi_eigenfunction.hpp"

namespace specquad::qe::test {

using Triplets = std::vector<Eigen::Triplet<double, std::int64_t>>;

inline SparseMatrix from_triplets(Eigen::Index rows, Eigen::Index cols, const Triplets& t) {
  SparseMatrix m(rows, cols);
  m.setFromTriplets(t.begin(), t.end());
  m.makeCompressed();
  return m;
}

/// Second-derivative stencil at node i of a uniform grid 0..N with spacing h: central inside,
/// second-order one-sided (2, -5, 4, -1)/h^2 at the two ends. Appends (row, node, weight).
inline void second_derivative_row(int i, int N, double h, Eigen::Index row,
                                  const std::function<Eigen::Index(int)>& node, Triplets& t) {
  const double s = 1.0 / (h * h);
  if (i == 0 || i == N) {
    const int d = i == 0 ? 1 : -1;
    const double w[4] = {2, -5, 4, -1};
    for (int k = 0; k < 4; ++k) t.emplace_back(row, node(i + d * k), w[k] * s);
  } else {
    t.emplace_back(row, node(i - 1), s);
    t.emplace_back(row, node(i), -2 * s);
    t.emplace_back(row, node(i + 1), s);
  }
}

/// Second-order one-sided first derivative along the outward direction at an end node (0 or N).
inline void outward_first_derivative_row(int i, int N, double h, Eigen::Index row,
                                         const std::function<Eigen::Index(int)>& node,
                                         Triplets& t) {
  const int d = i == 0 ? 1 : -1;  // towards the inside
  // f'(end) along -d: -(-3 f0 + 4 f1 - f2) / (2h) * d ... the sign is irrelevant (RHS 0).
  const double w[3] = {-3, 4, -1};
  for (int k = 0; k < 3; ++k) t.emplace_back(row, node(i + d * k), w[k] / (2 * h));
}

/// The 1D model (eqs. 2-3) on [-1, 1] with N+1 nodes u_i = -1 + 2 i / N.
inline QeProblem fd_1d_problem(int N, double lambda) {
  const double h = 2.0 / N;
  const auto node = [](int i) { return Eigen::Index(i); };
  Triplets l, b;
  for (int i = 0; i <= N; ++i) second_derivative_row(i, N, h, i, node, l);
  int row = 0;
  for (int end : {0, N}) {
    outward_first_derivative_row(end, N, h, row++, node, b);
    second_derivative_row(end, N, h, row++, node, b);
  }
  QeProblem p;
  p.L = from_triplets(N + 1, N + 1, l);
  p.B = from_triplets(4, N + 1, b);
  p.C = Eigen::Vector4d(0, 1, 0, 1);
  p.lambda = lambda;
  return p;
}

/// The continuous QE of the 1D model at lambda = -k^2 with k = n pi: -cos(k u) / (k^2 cos k).
inline double exact_1d(double u, double k) {
  return -std::cos(k * u) / (k * k * std::cos(k));
}

/// Removes the rows of p.B (and p.C) that depend linearly on earlier rows (modified Gram-Schmidt,
/// twice, on dense rows; relative tolerance 1e-9). Small problems only.
inline void drop_dependent_rows(QeProblem& p) {
  const Eigen::MatrixXd B = Eigen::MatrixXd(p.B);
  std::vector<Eigen::VectorXd> basis;
  std::vector<Eigen::Index> kept;
  for (Eigen::Index r = 0; r < B.rows(); ++r) {
    Eigen::VectorXd v = B.row(r).transpose();
    const double norm = v.norm();
    for (int pass = 0; pass < 2; ++pass)
      for (const auto& q : basis) v -= q.dot(v) * q;
    if (v.norm() <= 1e-9 * norm) continue;
    basis.push_back(v.normalized());
    kept.push_back(r);
  }
  Triplets t;
  Eigen::VectorXd c(Eigen::Index(kept.size()));
  for (std::size_t k = 0; k < kept.size(); ++k) {
    for (SparseMatrix::InnerIterator it(p.B, kept[k]); it; ++it)
      t.emplace_back(Eigen::Index(k), it.col(), it.value());
    c[Eigen::Index(k)] = p.C[kept[k]];
  }
  p.B = from_triplets(Eigen::Index(kept.size()), p.B.cols(), t);
  p.C = c;
}

/// The 2D model (eqs. 6-7) on [-1, 1]^2, (N+1)^2 nodes, node (i, j) at (u_i, v_j) has index
/// i (N+1) + j. L = D_uu + D_vv; on each side, d/dn = 0 and d2/dn2 = 1 along that side's normal.
/// The tensor-product stencils make some rows dependent (D_u (x) D_vv at a corner is a combination
/// of either side's rows, ...): those are dropped (independent_rows), as build-operators does.
inline QeProblem fd_2d_problem(int N, double lambda) {
  const double h = 2.0 / N;
  const Eigen::Index n = Eigen::Index(N + 1) * (N + 1);
  Triplets l, b;
  for (int i = 0; i <= N; ++i)
    for (int j = 0; j <= N; ++j) {
      const Eigen::Index row = Eigen::Index(i) * (N + 1) + j;
      second_derivative_row(
          i, N, h, row, [&](int k) { return Eigen::Index(k) * (N + 1) + j; }, l);
      second_derivative_row(
          j, N, h, row, [&](int k) { return Eigen::Index(i) * (N + 1) + k; }, l);
    }
  Eigen::Index row = 0;
  std::vector<double> c;
  for (int end : {0, N})
    for (int t = 0; t <= N; ++t) {
      const auto along_u = [&](int k) { return Eigen::Index(k) * (N + 1) + t; };
      const auto along_v = [&](int k) { return Eigen::Index(t) * (N + 1) + k; };
      for (const auto& node :
           {std::function<Eigen::Index(int)>(along_u), std::function<Eigen::Index(int)>(along_v)}) {
        outward_first_derivative_row(end, N, h, row++, node, b);
        second_derivative_row(end, N, h, row++, node, b);
        c.push_back(0.0);
        c.push_back(1.0);
      }
    }
  QeProblem p;
  p.L = from_triplets(n, n, l);
  p.B = from_triplets(row, n, b);
  p.C = Eigen::Map<const Eigen::VectorXd>(c.data(), Eigen::Index(c.size()));
  p.lambda = lambda;
  drop_dependent_rows(p);
  return p;
}

/// A random well-posed problem: L = M^-1 W for a weighted Laplacian W of an N x N grid graph
/// (random positive weights and masses), #B random sparse rows (6 entries each) and random C.
inline QeProblem random_problem(int N, int n_constraints, double lambda, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> weight(0.5, 1.5), value(-1.0, 1.0);
  const Eigen::Index n = Eigen::Index(N) * N;
  std::vector<double> mass(n);
  for (auto& m : mass) m = weight(rng) / (N * N);
  Triplets w;
  const auto edge = [&](Eigen::Index a, Eigen::Index b) {
    const double x = weight(rng);
    w.emplace_back(a, b, x);
    w.emplace_back(b, a, x);
    w.emplace_back(a, a, -x);
    w.emplace_back(b, b, -x);
  };
  for (int i = 0; i < N; ++i)
    for (int j = 0; j < N; ++j) {
      if (i + 1 < N) edge(Eigen::Index(i) * N + j, Eigen::Index(i + 1) * N + j);
      if (j + 1 < N) edge(Eigen::Index(i) * N + j, Eigen::Index(i) * N + j + 1);
    }
  QeProblem p;
  p.W = from_triplets(n, n, w);
  p.mass = Eigen::Map<const Eigen::VectorXd>(mass.data(), n);
  p.L = p.mass.cwiseInverse().asDiagonal() * p.W;
  std::uniform_int_distribution<Eigen::Index> column(0, n - 1);
  Triplets b;
  for (int r = 0; r < n_constraints; ++r) {
    std::vector<Eigen::Index> used;
    while (used.size() < 6) {
      const Eigen::Index c = column(rng);
      if (std::find(used.begin(), used.end(), c) == used.end()) used.push_back(c);
    }
    for (auto c : used) b.emplace_back(r, c, value(rng) * N * N);
  }
  p.B = from_triplets(n_constraints, n, b);
  p.C.resize(n_constraints);
  for (auto& x : p.C) x = value(rng);
  p.lambda = lambda;
  return p;
}

/// A triangle mesh: V #V x 3, F #F x 3.
struct TriangleMesh {
  Eigen::MatrixXd V;
  Eigen::MatrixXi F;
};

/// The icosahedron subdivided `levels` times (each triangle into 4), projected onto the unit
/// sphere; then every vertex moved by up to `jitter` (relative to the edge length) along the
/// sphere (fixed seed) to break the icosahedral symmetry.
TriangleMesh icosphere(int levels, double jitter);

/// W (cot stiffness, W_ij = (cot a_ij + cot b_ij) / 2, W_ii = -sum_j W_ij) and the barycentric
/// lumped areas A_i / 3 of a triangle mesh.
std::pair<SparseMatrix, Eigen::VectorXd> cot_laplacian(const TriangleMesh& mesh);

}  // namespace specquad::qe::test
