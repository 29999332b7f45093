#include "specquad/operators/derivative_stencils.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <exception>
#include <string>

#include "specquad/core/errors.hpp"

namespace specquad::operators {
namespace {

/// One vertex's fit: its chart and the five derivative rows as (column, values) sorted by column.
struct VertexStencil {
  LocalChart chart;
  std::vector<std::pair<int, std::array<double, 5>>> entries;
  double condition = 0.0;
  bool enlarged = false;
};

/// `chart` cut to its first `keep` vertices after sorting those beyond the first `head` by
/// distance from the centre (ties by vertex index, so the result is deterministic).
LocalChart nearest_points(const LocalChart& chart, std::size_t head, std::size_t keep) {
  std::vector<std::size_t> order(chart.vertices.size());
  for (std::size_t j = 0; j < order.size(); ++j) order[j] = j;
  std::sort(order.begin() + static_cast<std::ptrdiff_t>(head), order.end(),
            [&](std::size_t a, std::size_t b) {
              const double da = chart.uv[a].squaredNorm(), db = chart.uv[b].squaredNorm();
              return da != db ? da < db : chart.vertices[a] < chart.vertices[b];
            });
  LocalChart out;
  out.rings = chart.rings;
  out.angle_scale = chart.angle_scale;
  for (std::size_t j = 0; j < std::min(keep, order.size()); ++j) {
    out.vertices.push_back(chart.vertices[order[j]]);
    out.uv.push_back(chart.uv[order[j]]);
  }
  return out;
}

/// An interior vertex whose one-ring does not give a well-conditioned quadratic (valence below
/// 5, or nearly collinear neighbours): the one-ring plus the nearest second-ring points, added one
/// at a time from `min_points` on until the fit is well conditioned. A compact stencil instead of
/// the whole second ring keeps J^T J of the vibration enhancement (whose amplitude rows span these
/// stencils) about as sparse as (L - lambda I)^2. Returns false if even the whole second ring
/// fails.
bool compact_interior_fit(const ChartMesh& mesh, int v, const VertexRole& role,
                          const StencilOptions& o, LocalChart& chart, QuadraticFit& fit) {
  const LocalChart two = local_chart(mesh, v, 2, role.scaling);
  const std::size_t head = 1 + (*mesh.fans)[v].ring.size();
  for (std::size_t keep = std::max<std::size_t>(head, o.compact_fit_points);
       keep <= two.vertices.size(); ++keep) {
    LocalChart candidate = nearest_points(two, head, keep);
    QuadraticFit f = fit_polynomial(candidate, 2);
    if (f.condition <= o.max_condition) {
      chart = std::move(candidate);
      fit = std::move(f);
      return true;
    }
  }
  return false;
}

/// The largest distance of a chart's points from its centre.
double chart_radius(const LocalChart& chart) {
  double r2 = 0.0;
  for (const Eigen::Vector2d& p : chart.uv) r2 = std::max(r2, p.squaredNorm());
  return std::sqrt(r2);
}

/// Whether a curve vertex's fit on `chart` may take the chart `next` grown from it by one ring:
/// always without a wave-number-scaled radius or below its floor of points, else only while
/// next's radius R keeps k R <= c (k the vertex's local wave number).
bool within_wave_radius(const LocalChart& chart, const LocalChart& next, double wave_number,
                        const StencilOptions& o) {
  if (!(o.curve_fit_radius > 0.0) || chart.vertices.size() < o.curve_fit_min_points) return true;
  return wave_number * chart_radius(next) <= o.curve_fit_radius;
}

/// A curve vertex's neighbourhood for a fit of degree > 2: from two rings, grown by whole rings
/// up to o.curve_fit_points points (and max_rings), within the wave-number-scaled radius if set.
LocalChart curve_fit_chart(const ChartMesh& mesh, int v, const VertexRole& role,
                           const StencilOptions& o, int max_rings) {
  LocalChart chart = local_chart(mesh, v, 2, role.scaling);
  while (static_cast<int>(chart.vertices.size()) < o.curve_fit_points && chart.rings < max_rings) {
    LocalChart next = grown_chart(mesh, chart);
    if (!within_wave_radius(chart, next, role.wave_number, o)) break;
    chart = std::move(next);
  }
  return chart;
}

/// The smallest neighbourhood (starting at the vertex's role's depth) whose fit is well
/// conditioned: one ring for interior vertices with at least 5 neighbours, two rings on curves
/// (the paper's "diameter-2" neighbourhoods), more where the fit is ill-conditioned. An interior
/// vertex whose one-ring is not enough first tries the nearest second-ring points only.
VertexStencil fit_vertex(const ChartMesh& mesh, int v, const VertexRole& role,
                         const StencilOptions& o) {
  const int ring_points = static_cast<int>((*mesh.fans)[v].ring.size());
  const int degree = role.on_curve ? o.curve_fit_degree : 2;
  const int max_rings = degree > 2 ? o.max_rings + 2 : o.max_rings;
  int rings = role.on_curve ? 2 : 1;
  VertexStencil out;
  QuadraticFit fit;
  bool done = false;
  if (!role.on_curve) {
    if (ring_points >= 5) {
      out.chart = local_chart(mesh, v, 1, role.scaling);
      fit = fit_polynomial(out.chart, 2);
      done = fit.condition <= o.max_condition;
    }
    if (!done) {
      out.enlarged = true;
      rings = 2;
      done = compact_interior_fit(mesh, v, role, o, out.chart, fit);
    }
  }
  if (!done) {
    out.chart = degree > 2 ? curve_fit_chart(mesh, v, role, o, max_rings)
                           : local_chart(mesh, v, rings, role.scaling);
    rings = out.chart.rings;
    fit = fit_polynomial(out.chart, degree);
    while (!(fit.condition <= o.max_condition) && rings < max_rings) {
      ++rings;
      out.enlarged = true;
      out.chart = grown_chart(mesh, out.chart);  // out.chart has rings - 1 whole rings
      fit = fit_polynomial(out.chart, degree);
    }
  }
  if (!std::isfinite(fit.condition))
    throw SolverError("derivative stencil at vertex " + std::to_string(v) + ": " +
                      std::to_string(out.chart.vertices.size()) + " points within " +
                      std::to_string(rings) +
                      " rings do not determine a quadratic; the mesh is too sparse or its "
                      "triangles too thin there: rerun prep-features with --refine remesh "
                      "(make variable REFINE=remesh), or check for an isolated vertex");
  out.condition = fit.condition;
  const int terms[5] = {kU, kV, kUU, kUV, kVV};
  out.entries.resize(out.chart.vertices.size());
  for (std::size_t j = 0; j < out.chart.vertices.size(); ++j) {
    out.entries[j].first = out.chart.vertices[j];
    for (int k = 0; k < 5; ++k) out.entries[j].second[k] = fit.coefficients(terms[k], j);
  }
  std::sort(out.entries.begin(), out.entries.end(),
            [](const auto& a, const auto& b) { return a.first < b.first; });
  return out;
}

/// Min, mean and max neighbourhood size of the curve vertices' fits into `out`.
void count_curve_fit_points(const std::vector<VertexStencil>& rows,
                            const std::vector<VertexRole>& roles, DerivativeStencils& out) {
  long total = 0, count = 0;
  for (std::size_t v = 0; v < rows.size(); ++v) {
    if (!roles[v].on_curve || rows[v].chart.vertices.empty()) continue;
    const int points = static_cast<int>(rows[v].chart.vertices.size());
    out.curve_fit_points_min = count ? std::min(out.curve_fit_points_min, points) : points;
    out.curve_fit_points_max = std::max(out.curve_fit_points_max, points);
    total += points;
    ++count;
  }
  out.curve_fit_points_mean = count ? static_cast<double>(total) / count : 0.0;
}

/// The five CSR matrices from the per-vertex rows (all share one sparsity pattern).
void assemble(std::vector<VertexStencil>& rows, DerivativeStencils& out) {
  const auto n = static_cast<Eigen::Index>(rows.size());
  std::vector<std::int64_t> indptr(rows.size() + 1, 0);
  for (std::size_t v = 0; v < rows.size(); ++v) indptr[v + 1] = indptr[v] + rows[v].entries.size();
  SparseMatrix* D[5] = {&out.Du, &out.Dv, &out.Duu, &out.Duv, &out.Dvv};
  for (SparseMatrix* m : D) {
    m->resize(n, n);
    m->resizeNonZeros(indptr.back());
    std::copy(indptr.begin(), indptr.end(), m->outerIndexPtr());
  }
  for (std::size_t v = 0; v < rows.size(); ++v)
    for (std::size_t j = 0; j < rows[v].entries.size(); ++j) {
      const std::int64_t at = indptr[v] + static_cast<std::int64_t>(j);
      for (int k = 0; k < 5; ++k) {
        D[k]->innerIndexPtr()[at] = rows[v].entries[j].first;
        D[k]->valuePtr()[at] = rows[v].entries[j].second[k];
      }
    }
}

}  // namespace

DerivativeStencils derivative_stencils(const Eigen::MatrixXd& V, const Eigen::MatrixXi& F,
                                       const std::vector<VertexFan>& fans,
                                       const std::vector<VertexRole>& roles,
                                       const StencilOptions& o) {
  const int n = static_cast<int>(V.rows());
  const RowPositions row_V = V;
  const RowFaces row_F = F;
  const ChartMesh mesh{&row_V, &row_F, &fans};
  std::vector<VertexStencil> rows(static_cast<std::size_t>(n));
  std::vector<std::exception_ptr> errors(static_cast<std::size_t>(n));
  // Vertices are independent: fit them in parallel; results do not depend on the thread count.
#pragma omp parallel for schedule(dynamic, 512)
  for (int v = 0; v < n; ++v) {
    if (fans[v].faces.empty()) continue;
    try {
      rows[v] = fit_vertex(mesh, v, roles[v], o);
    } catch (...) {
      errors[v] = std::current_exception();
    }
  }
  for (const auto& e : errors)
    if (e) std::rethrow_exception(e);  // the lowest-numbered vertex's error, deterministically

  DerivativeStencils out;
  for (const auto& r : rows) {
    out.n_enlarged += r.enlarged;
    out.n_ill_conditioned += r.condition > o.max_condition;
    out.max_condition = std::max(out.max_condition, r.condition);
  }
  count_curve_fit_points(rows, roles, out);
  assemble(rows, out);
  out.charts.resize(rows.size());
  for (std::size_t v = 0; v < rows.size(); ++v) out.charts[v] = std::move(rows[v].chart);
  return out;
}

}  // namespace specquad::operators
