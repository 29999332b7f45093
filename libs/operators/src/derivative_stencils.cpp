#include "specquad/operators/derivative_stencils.hpp"

#include <string>

#include "specquad/core/errors.hpp"

namespace specquad::operators {
namespace {

using Triplets = std::vector<Eigen::Triplet<double, std::int64_t>>;

/// The smallest neighbourhood (starting at the vertex's role's depth) whose fit is well conditioned.
std::pair<LocalChart, QuadraticFit> best_fit(const ChartMesh& mesh, int v, const VertexRole& role,
                                             const StencilOptions& o, DerivativeStencils& out) {
  int rings = role.on_curve ? 2 : 1;
  LocalChart chart = local_chart(mesh, v, rings, role.scaling);
  QuadraticFit fit = fit_quadratic(chart);
  bool enlarged = false;
  while (!(fit.condition <= o.max_condition) && rings < o.max_rings) {
    ++rings;
    enlarged = true;
    chart = local_chart(mesh, v, rings, role.scaling);
    fit = fit_quadratic(chart);
  }
  out.n_enlarged += enlarged;
  if (!std::isfinite(fit.condition))
    throw SolverError("derivative stencil at vertex " + std::to_string(v) + ": " +
                      std::to_string(chart.vertices.size()) + " points within " +
                      std::to_string(rings) +
                      " rings do not determine a quadratic; the mesh is too sparse there "
                      "(refine it, or check for an isolated vertex)");
  if (fit.condition > o.max_condition) ++out.n_ill_conditioned;
  out.max_condition = std::max(out.max_condition, fit.condition);
  return {std::move(chart), std::move(fit)};
}

SparseMatrix from_triplets(const Triplets& t, Eigen::Index n) {
  SparseMatrix m(n, n);
  m.setFromTriplets(t.begin(), t.end());
  m.makeCompressed();
  return m;
}

}  // namespace

DerivativeStencils derivative_stencils(const Eigen::MatrixXd& V, const Eigen::MatrixXi& F,
                                       const std::vector<VertexFan>& fans,
                                       const std::vector<VertexRole>& roles,
                                       const StencilOptions& o) {
  const Eigen::Index n = V.rows();
  ChartMesh mesh{&V, &F, &fans};
  DerivativeStencils out;
  out.charts.resize(static_cast<std::size_t>(n));
  Triplets t[5];
  for (Eigen::Index v = 0; v < n; ++v) {
    if (fans[v].faces.empty()) continue;
    auto [chart, fit] = best_fit(mesh, static_cast<int>(v), roles[v], o, out);
    const int terms[5] = {kU, kV, kUU, kUV, kVV};
    for (std::size_t j = 0; j < chart.vertices.size(); ++j)
      for (int k = 0; k < 5; ++k)
        t[k].emplace_back(v, chart.vertices[j], fit.coefficients(terms[k], j));
    out.charts[v] = std::move(chart);
  }
  out.Du = from_triplets(t[0], n);
  out.Dv = from_triplets(t[1], n);
  out.Duu = from_triplets(t[2], n);
  out.Duv = from_triplets(t[3], n);
  out.Dvv = from_triplets(t[4], n);
  return out;
}

}  // namespace specquad::operators
