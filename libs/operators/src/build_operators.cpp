#include "specquad/operators/build_operators.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "specquad/core/errors.hpp"

namespace specquad::operators {
namespace {

void check_sizes(const OperatorInput& in) {
  const auto n = in.V.rows();
  if (in.V.cols() != 3 || in.F.cols() != 3 || in.r.size() != n)
    throw InvalidInput("build-operators: inconsistent prep arrays (V " + std::to_string(n) + "x" +
                       std::to_string(in.V.cols()) + ", F x" + std::to_string(in.F.cols()) +
                       ", r " + std::to_string(in.r.size()) + ")");
  if (in.F.size() && (in.F.minCoeff() < 0 || in.F.maxCoeff() >= n))
    throw InvalidInput("build-operators: a face index is out of range");
}

}  // namespace

std::vector<VertexRole> vertex_roles(const std::vector<VertexFan>& fans, const CurveInput& curves,
                                     double lambda, const Eigen::VectorXd& r) {
  const int n = static_cast<int>(r.size());
  std::vector<VertexRole> roles(static_cast<std::size_t>(n));
  for (int v = 0; v < n; ++v) roles[v].wave_number = std::sqrt(std::max(0.0, -lambda * r(v)));
  for (Eigen::Index e = 0; e < curves.curve_edges.rows(); ++e)
    for (int k = 0; k < 2; ++k) roles[curves.curve_edges(e, k)].on_curve = true;
  std::vector<char> corner(static_cast<std::size_t>(n), 0);
  for (int c : curves.corners) corner[c] = 1, roles[c].on_curve = true;
  for (int v = 0; v < n; ++v) {
    if (!fans[v].boundary)
      roles[v].scaling = AngleScaling::FullTurn;
    else
      roles[v].scaling = corner[v] ? AngleScaling::None : AngleScaling::HalfTurn;
  }
  return roles;
}

Operators build_operators(const OperatorInput& in, const OperatorOptions& o, PhaseTimer* timer) {
  check_sizes(in);
  const int n = static_cast<int>(in.V.rows());
  Operators out;
  if (timer) timer->start("cotangent Laplacian");
  out.cot = cotangent_laplacian(in.V, in.F, o.mass);
  out.mass = density_mass(out.cot, in.r);
  out.L = density_laplacian(out.cot, in.r);

  if (timer) timer->start("local charts and stencils");
  const std::vector<VertexFan> fans = vertex_fans(in.V, in.F);
  out.frames = vertex_frames(in.V, in.F, fans);
  out.stencils = derivative_stencils(in.V, in.F, fans,
                                     vertex_roles(fans, in.curves, in.lambda, in.r), o.stencil);
  out.angle_scale.resize(n);
  out.stencil_rings.resize(n);
  for (int v = 0; v < n; ++v) {
    out.angle_scale(v) = out.stencils.charts[v].angle_scale;
    out.stencil_rings(v) = out.stencils.charts[v].rings;
  }

  if (timer) timer->start("curve constraints");
  out.constraints = curve_constraints(out.stencils, in.curves, n, o.constraints);
  if (timer) timer->stop();
  return out;
}

}  // namespace specquad::operators
