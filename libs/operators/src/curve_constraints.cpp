#include "specquad/operators/curve_constraints.hpp"

#include <algorithm>
#include <string>

#include "specquad/core/errors.hpp"

namespace specquad::operators {
namespace {

using Triplets = std::vector<Eigen::Triplet<double, std::int64_t>>;

struct RowBuilder {
  const DerivativeStencils& s;
  Triplets t;
  std::vector<double> rhs;
  CurveConstraints& out;

  /// Appends sum_k weight_k * D_k(v, :) as a row with right side c.
  void add(int v, const std::vector<std::pair<const SparseMatrix*, double>>& terms, double c,
           ConstraintKind kind, const Eigen::Vector2d& n) {
    const auto row = static_cast<std::int64_t>(rhs.size());
    for (const auto& [D, w] : terms) {
      if (w == 0.0) continue;
      for (SparseMatrix::InnerIterator it(*D, v); it; ++it)
        t.emplace_back(row, it.col(), w * it.value());
    }
    rhs.push_back(c);
    out.vertex.push_back(v);
    out.kind.push_back(kind);
    normals.push_back(n);
  }
  void slope(int v, const Eigen::Vector2d& n) {
    add(v, {{&s.Du, n.x()}, {&s.Dv, n.y()}}, 0.0, ConstraintKind::NormalSlope, n);
  }
  void curvature(int v, const Eigen::Vector2d& n) {
    add(v, {{&s.Duu, n.x() * n.x()}, {&s.Duv, 2 * n.x() * n.y()}, {&s.Dvv, n.y() * n.y()}}, 1.0,
        ConstraintKind::NormalCurvature, n);
  }
  std::vector<Eigen::Vector2d> normals;
};

/// Unit normal (in v's chart) of the curve through v towards/from the given chart points.
Eigen::Vector2d normal_of(const Eigen::Vector2d& tangent) {
  const Eigen::Vector2d t = tangent.normalized();
  return {-t.y(), t.x()};
}

std::vector<std::vector<int>> curve_neighbours(const Eigen::MatrixXi& E, int n) {
  std::vector<std::vector<int>> nb(static_cast<std::size_t>(n));
  for (Eigen::Index e = 0; e < E.rows(); ++e) {
    nb[E(e, 0)].push_back(E(e, 1));
    nb[E(e, 1)].push_back(E(e, 0));
  }
  for (auto& l : nb) std::sort(l.begin(), l.end());
  return nb;
}

SparseMatrix keep_rows(const SparseMatrix& B, const std::vector<int>& rows) {
  Triplets t;
  for (std::size_t r = 0; r < rows.size(); ++r)
    for (SparseMatrix::InnerIterator it(B, rows[r]); it; ++it)
      t.emplace_back(r, it.col(), it.value());
  SparseMatrix out(static_cast<Eigen::Index>(rows.size()), B.cols());
  out.setFromTriplets(t.begin(), t.end());
  out.makeCompressed();
  return out;
}

}  // namespace

CurveConstraints curve_constraints(const DerivativeStencils& s, const CurveInput& curves,
                                   int n_vertices, const ConstraintOptions& o) {
  CurveConstraints out;
  RowBuilder rb{s, {}, {}, out, {}};
  const auto nb = curve_neighbours(curves.curve_edges, n_vertices);
  std::vector<char> is_corner(static_cast<std::size_t>(n_vertices), 0);
  for (int c : curves.corners) is_corner[c] = 1;
  for (int v = 0; v < n_vertices; ++v) {
    if (nb[v].empty() && !is_corner[v]) continue;
    const LocalChart& chart = s.charts[v];
    ++out.n_constrained_vertices;
    if (is_corner[v]) {
      ++out.n_corners;
      rb.add(v, {{&s.Du, 1.0}}, 0.0, ConstraintKind::SlopeU, Eigen::Vector2d::Zero());
      rb.add(v, {{&s.Dv, 1.0}}, 0.0, ConstraintKind::SlopeV, Eigen::Vector2d::Zero());
      for (int p : nb[v]) rb.curvature(v, normal_of(chart.position_of(p)));
      continue;
    }
    if (nb[v].size() != 2)
      throw InvalidInput("build-operators: curve vertex " + std::to_string(v) + " has " +
                         std::to_string(nb[v].size()) +
                         " curve neighbours but is not a corner (inconsistent prep state)");
    const Eigen::Vector2d n = normal_of(chart.position_of(nb[v][1]) - chart.position_of(nb[v][0]));
    rb.slope(v, n);
    rb.curvature(v, n);
  }
  SparseMatrix all(static_cast<Eigen::Index>(rb.rhs.size()), n_vertices);
  all.setFromTriplets(rb.t.begin(), rb.t.end());
  all.makeCompressed();
  out.n_candidate_rows = static_cast<int>(all.rows());
  const std::vector<int> keep = independent_rows(all, o.dependence_tolerance);
  out.n_dropped = out.n_candidate_rows - static_cast<int>(keep.size());
  out.B = keep_rows(all, keep);
  out.C.resize(static_cast<Eigen::Index>(keep.size()));
  out.normal.resize(static_cast<Eigen::Index>(keep.size()), 2);
  std::vector<int> vertex;
  std::vector<ConstraintKind> kind;
  for (std::size_t r = 0; r < keep.size(); ++r) {
    out.C(r) = rb.rhs[keep[r]];
    out.normal.row(r) = rb.normals[keep[r]];
    vertex.push_back(out.vertex[keep[r]]);
    kind.push_back(out.kind[keep[r]]);
  }
  out.vertex = std::move(vertex);
  out.kind = std::move(kind);
  return out;
}

}  // namespace specquad::operators
