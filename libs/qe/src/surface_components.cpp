// The connected pieces of a QE problem, and a problem restricted to one of them.

#include <algorithm>
#include <string>

#include "qe_detail.hpp"
#include "specquad/core/disjoint_sets.hpp"
#include "specquad/core/errors.hpp"

namespace specquad::qe::detail {
namespace {

/// The rows of `m` whose columns all lie in one piece, renumbered by `local` (-1 off the piece);
/// throws SolverError naming a row that reaches two pieces.
SparseMatrix rows_within(const SparseMatrix& m, const std::vector<int>& row_ids,
                         const std::vector<int>& local, Eigen::Index n_local,
                         const std::string& what) {
  std::vector<Eigen::Triplet<double, std::int64_t>> t;
  for (std::size_t k = 0; k < row_ids.size(); ++k)
    for (SparseMatrix::InnerIterator it(m, row_ids[k]); it; ++it) {
      const int c = local[static_cast<std::size_t>(it.col())];
      if (c < 0)
        throw SolverError("solve-qe: row " + std::to_string(row_ids[k]) + " of " + what +
                          " reaches two connected pieces of the surface (column " +
                          std::to_string(it.col()) + ")");
      t.emplace_back(static_cast<std::int64_t>(k), c, it.value());
    }
  SparseMatrix out(static_cast<Eigen::Index>(row_ids.size()), n_local);
  out.setFromTriplets(t.begin(), t.end());
  out.makeCompressed();
  return out;
}

}  // namespace

std::vector<std::vector<int>> connected_pieces(const SparseMatrix& L) {
  const int n = static_cast<int>(L.rows());
  DisjointSets sets(n);
  for (Eigen::Index r = 0; r < L.outerSize(); ++r)
    for (SparseMatrix::InnerIterator it(L, r); it; ++it)
      sets.unite(static_cast<int>(it.row()), static_cast<int>(it.col()));
  std::vector<int> piece_of_root(static_cast<std::size_t>(n), -1);
  std::vector<std::vector<int>> pieces;
  for (int v = 0; v < n; ++v) {
    const int root = sets.find(v);
    if (piece_of_root[root] < 0) {
      piece_of_root[root] = static_cast<int>(pieces.size());
      pieces.emplace_back();
    }
    pieces[piece_of_root[root]].push_back(v);
  }
  return pieces;
}

PieceProblem restrict_to_piece(const QeProblem& p, const std::vector<int>& vertices) {
  const Eigen::Index n = static_cast<Eigen::Index>(vertices.size());
  std::vector<int> local(static_cast<std::size_t>(p.L.rows()), -1);
  for (std::size_t i = 0; i < vertices.size(); ++i) local[vertices[i]] = static_cast<int>(i);
  PieceProblem out;
  out.vertices = vertices;
  out.problem.lambda = p.lambda;
  out.problem.L = rows_within(p.L, vertices, local, n, "L");
  if (p.W.rows() == p.L.rows()) out.problem.W = rows_within(p.W, vertices, local, n, "W");
  if (p.mass.size() == p.L.rows()) {
    out.problem.mass.resize(n);
    for (Eigen::Index i = 0; i < n; ++i) out.problem.mass[i] = p.mass[vertices[i]];
  }
  // A constraint row belongs to the piece of its first column.
  for (Eigen::Index r = 0; r < p.B.outerSize(); ++r) {
    SparseMatrix::InnerIterator it(p.B, r);
    if (it && local[static_cast<std::size_t>(it.col())] >= 0)
      out.constraint_rows.push_back(static_cast<int>(r));
  }
  out.problem.B = rows_within(p.B, out.constraint_rows, local, n, "B");
  out.problem.C.resize(static_cast<Eigen::Index>(out.constraint_rows.size()));
  for (std::size_t k = 0; k < out.constraint_rows.size(); ++k)
    out.problem.C[static_cast<Eigen::Index>(k)] = p.C[out.constraint_rows[k]];
  return out;
}

}  // namespace specquad::qe::detail
