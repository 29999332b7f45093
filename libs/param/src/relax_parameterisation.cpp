#include "specquad/param/relax_parameterisation.hpp"

#include <algorithm>

#include <Eigen/LU>

#include "specquad/core/errors.hpp"
#include "specquad/param/merged_arcs.hpp"
#include "specquad/param/square_map.hpp"

namespace specquad::param {
namespace {

Eigen::MatrixXi int_matrix(const store::StateReader& s, const std::string& name,
                           Eigen::Index cols) {
  const store::NpyArray a = s.read_array(name);
  if (a.size() == 0) return Eigen::MatrixXi(0, cols);
  return store::npy_to_matrix<std::int32_t>(a);
}

Eigen::VectorXi int_vector(const store::StateReader& s, const std::string& name) {
  return int_matrix(s, name, 1).reshaped();
}

/// The curve each arc runs along: every subdivision edge of its path halves a curve edge of one
/// curve (descending arcs on curves, by the stratified gradient); -1 otherwise.
std::vector<int> arc_curves(const LayoutContext& ctx, const std::vector<std::vector<int>>& paths) {
  const int nv = static_cast<int>(ctx.V.rows());
  std::vector<int> out(paths.size(), -1);
  for (std::size_t a = 0; a < paths.size(); ++a) {
    int curve = -2;
    for (std::size_t i = 0; i + 1 < paths[a].size() && curve != -1; ++i) {
      const int x = std::min(paths[a][i], paths[a][i + 1]),
                y = std::max(paths[a][i], paths[a][i + 1]);
      // A half curve edge joins a vertex x < nV to the midpoint y = nV + e of an edge at x.
      const int e = y - nv;
      const bool half = x < nv && e >= 0 && e < ctx.topo.E.rows() &&
                        (ctx.topo.E(e, 0) == x || ctx.topo.E(e, 1) == x) && ctx.curve_edge[e];
      if (!half || (curve >= 0 && ctx.edge_curve[e] != curve))
        curve = -1;
      else
        curve = ctx.edge_curve[e];
    }
    out[a] = curve >= 0 ? curve : -1;
  }
  return out;
}

/// The relaxed position of a node: its corner located in every cell around it. Accepted only
/// where the cells agree (within `tolerance`), all of them are parameterised, and each finds
/// the corner inside its triangles; otherwise no hit (the node keeps its place).
ParamLocator::Hit relaxed_node(const ParamLocator& locator, const LayoutContext& ctx, int node,
                               double tolerance) {
  ParamLocator::Hit first;
  Eigen::Vector3d x0 = Eigen::Vector3d::Zero();
  for (const auto& [c, k] : ctx.node_cells[node]) {
    if (!ctx.patches.cells[c].valid || ctx.layout.corner(c, k) != ctx.layout.node_point[node])
      return {};
    const ParamLocator::Hit h = locator.locate(c, square_corner(k));
    if (h.triangle < 0 || h.inside < -1e-6) return {};
    const Eigen::Vector3d x = locator.position(h);
    if (first.triangle < 0)
      first = h, x0 = x;
    else if ((x - x0).norm() > tolerance)
      return {};
  }
  return first;
}

/// What to tell the user about the first non-quad cell of the layout.
InvalidInput not_quad_layout(const LayoutContext& ctx, std::int64_t c, int kind) {
  std::string what = "param-relax: cell " + std::to_string(c) + " of the msc state is not a quad";
  if (kind == 1) {  // repeated node: find it
    for (int a = 0; a < 4; ++a)
      for (int b = a + 1; b < 4; ++b)
        if (ctx.layout.cell_nodes(c, a) == ctx.layout.cell_nodes(c, b)) {
          const int n = ctx.layout.cell_nodes(c, a);
          what += " (node " + std::to_string(n) + " twice";
          if (ctx.node_curve(n) >= 0)
            what += ", on curve " + std::to_string(ctx.node_curve(n)) +
                    ": a curve that ends inside the surface leaves a cell on both sides of its "
                    "last arc";
          what += ")";
          a = b = 4;
        }
  }
  return InvalidInput(what +
                      "; param-relax needs a pure-quad layout: raise FEATURE_ANGLE or "
                      "MIN_FRAGMENT so no feature curve ends in a smooth region, change "
                      "QUADS, or rerun extract-msc with a larger --persistence");
}

}  // namespace

double mean_arc_chord(const LayoutContext& ctx) {
  double sum = 0.0;
  for (Eigen::Index a = 0; a < ctx.arc_nodes.rows(); ++a)
    sum += (ctx.node_position.row(ctx.arc_nodes(a, 0)) - ctx.node_position.row(ctx.arc_nodes(a, 1)))
               .norm();
  return ctx.arc_nodes.rows() > 0 ? sum / static_cast<double>(ctx.arc_nodes.rows()) : 1.0;
}

LayoutContext read_layout_context(const store::StateReader& msc) {
  if (msc.stage() != "extract-msc")
    throw InvalidInput(msc.dir().string() + ": is a " + msc.stage() +
                       " state, expected extract-msc");
  const auto prep = msc.find_upstream("prep-features");
  if (!prep) throw InvalidInput(msc.dir().string() + ": no prep-features state upstream of it");
  LayoutContext ctx;
  ctx.V = store::npy_to_matrix<double>(prep->read_array("V"));
  ctx.F = int_matrix(*prep, "F", 3);
  ctx.topo = mesh::edge_topology(ctx.F, static_cast<int>(ctx.V.rows()));
  ctx.curve_edge.assign(ctx.topo.E.rows(), 0);
  ctx.edge_curve.assign(ctx.topo.E.rows(), -1);
  const Eigen::MatrixXi ce = int_matrix(*prep, "curve_edges", 2);
  const Eigen::VectorXi ce_curve = int_vector(*prep, "curve_edge_curve");
  for (Eigen::Index i = 0; i < ce.rows(); ++i) {
    const int e = ctx.topo.find(ce(i, 0), ce(i, 1));
    if (e < 0)
      throw InvalidInput("prep state: curve edge " + std::to_string(i) + " is not an edge");
    ctx.curve_edge[e] = 1;
    ctx.edge_curve[e] = i < ce_curve.size() ? ce_curve(i) : -1;
  }
  const store::NpyArray kind_array = prep->read_array("curve_kind");
  ctx.curve_kind.assign(kind_array.as<std::uint8_t>(),
                        kind_array.as<std::uint8_t>() + kind_array.size());
  const Eigen::Matrix4d to_normalised = store::npy_to_matrix<double>(prep->read_array("transform"));
  ctx.to_input = to_normalised.inverse();
  ctx.corner.assign(ctx.V.rows(), 0);
  for (int v : int_vector(*prep, "corners")) ctx.corner[v] = 1;
  const store::NpyArray type = msc.read_array("node_type");
  ctx.node_type.resize(type.size());
  for (std::int64_t i = 0; i < type.size(); ++i) ctx.node_type(i) = type.as<std::uint8_t>()[i];
  ctx.node_cell = int_vector(msc, "node_cell");
  ctx.node_curve = int_vector(msc, "node_curve");
  ctx.node_position = store::npy_to_matrix<double>(msc.read_array("node_position"));
  ctx.cell_arcs = int_matrix(msc, "cell_arcs", 4);
  ctx.arc_nodes = int_matrix(msc, "arc_nodes", 2);
  ctx.bs = barycentric_subdivision(ctx.V, ctx.F, ctx.topo);
  ctx.layout.cell_nodes = int_matrix(msc, "cell_nodes", 4);
  for (Eigen::Index n = 0; n < ctx.node_type.size(); ++n)
    ctx.layout.node_point.push_back(node_point(ctx.bs, ctx.node_type(n), ctx.node_cell(n)));
  const Eigen::VectorXi sector = int_vector(msc, "sector_cell");
  ctx.layout.sector_cell.assign(sector.data(), sector.data() + sector.size());
  const store::NpyArray kind = msc.read_array("cell_kind");
  for (std::int64_t c = 0; c < kind.size(); ++c)
    if (kind.as<std::uint8_t>()[c] != 0) throw not_quad_layout(ctx, c, kind.as<std::uint8_t>()[c]);
  const store::NpyArray offsets = msc.read_array("arc_offsets");
  const Eigen::VectorXi ids = int_vector(msc, "arc_point_ids");
  const std::vector<std::int64_t> off(offsets.as<std::int64_t>(),
                                      offsets.as<std::int64_t>() + offsets.size());
  const auto paths = arc_paths(ctx.topo, static_cast<int>(ctx.V.rows()), off,
                               std::vector<int>(ids.data(), ids.data() + ids.size()));
  const UnzipResult unzip =
      unzip_merged_arcs(ctx.bs, ctx.cell_arcs, paths, ctx.curve_edge, ctx.layout);
  ctx.n_tails_unzipped = unzip.n_unzipped;
  ctx.moved_corner_points = unzip.moved_corner_points;
  ctx.arc_curve = arc_curves(ctx, paths);
  ctx.patches = cell_patches(ctx.bs, ctx.layout);
  ctx.node_cells.resize(ctx.node_type.size());
  for (Eigen::Index c = 0; c < ctx.layout.cell_nodes.rows(); ++c)
    for (int k = 0; k < 4; ++k)
      ctx.node_cells[ctx.layout.cell_nodes(c, k)].emplace_back(static_cast<int>(c), k);
  ctx.point_triangle.assign(ctx.bs.n_points(), 0);
  for (int s = ctx.bs.n_triangles() - 1; s >= 0; --s)
    for (int i = 0; i < 3; ++i) ctx.point_triangle[ctx.bs.T(s, i)] = s;
  return ctx;
}

ParamLocator::Hit at_point(const LayoutContext& ctx, int x) {
  const int s = ctx.point_triangle[x];
  ParamLocator::Hit h{s, Eigen::Vector3d::Zero(), 0.0};
  for (int i = 0; i < 3; ++i)
    if (ctx.bs.T(s, i) == x) h.weights(i) = 1.0;
  return h;
}

RelaxedParameterisation relax_parameterisation(const LayoutContext& ctx, const RelaxOptions& o,
                                               PhaseTimer* timer) {
  auto phase = [&](const char* name) {
    if (timer) timer->start(name);
  };
  RelaxedParameterisation out;
  phase("per-cell harmonic maps");
  const Eigen::MatrixXd w = harmonic_weights(ctx.bs);
  const CornerUV initial = cell_parameterisation(ctx.bs, ctx.patches, w);
  std::vector<char> valid;
  for (const auto& c : ctx.patches.cells) valid.push_back(c.valid);
  const Distortion d0 =
      parametric_distortion(ctx.bs, CellParameterisation{ctx.layout.sector_cell, initial}, valid);
  out.distortion_initial = d0.per_cell;
  out.n_flipped_initial = d0.n_flipped;

  phase("seamless relaxation");
  RelaxationInput in{&ctx.bs, &ctx.patches, &w, &initial, ctx.curve_edge, {}};
  for (Eigen::Index n = 0; n < ctx.node_type.size(); ++n)
    if (ctx.node_type(n) == 0 && ctx.corner[ctx.node_cell(n)])
      in.fixed_points.push_back(ctx.layout.node_point[n]);
  in.fixed_points.insert(in.fixed_points.end(), ctx.moved_corner_points.begin(),
                         ctx.moved_corner_points.end());
  if (o.relax) {
    out.relaxation = seamless_relaxation(in);
  } else {
    out.relaxation.uv = initial;
    out.relaxation.energy_initial = out.relaxation.energy_final =
        dirichlet_energy(ctx.bs, w, initial);
  }
  phase("relabel, distortion and nodes");
  out.param = relabel(ctx.patches, ctx.layout.sector_cell, out.relaxation.uv);
  const Distortion d1 = parametric_distortion(ctx.bs, out.param, valid);
  out.distortion_final = d1.per_cell;
  out.n_flipped_final = d1.n_flipped;

  const ParamLocator locator(ctx.bs, ctx.patches, out.param);
  const auto n_nodes = ctx.node_type.size();
  out.node_position.resize(n_nodes, 3);
  out.node_face.resize(n_nodes);
  out.node_bary.resize(n_nodes, 3);
  out.node_move.resize(n_nodes);
  const double tolerance = 0.05 * mean_arc_chord(ctx);
  for (Eigen::Index n = 0; n < n_nodes; ++n) {
    ParamLocator::Hit h = relaxed_node(locator, ctx, static_cast<int>(n), tolerance);
    // A corner is a fixed point of the relaxation, but where the relaxed map folds near it the
    // square's corner can be located elsewhere on the boundary: a corner stays where it is.
    const bool corner = ctx.node_type(n) == 0 && ctx.corner[ctx.node_cell(n)];
    if (corner && h.triangle >= 0 &&
        (locator.position(h) - ctx.node_position.row(n).transpose()).norm() > 1e-12)
      h = ParamLocator::Hit{};
    if (h.triangle < 0) {
      h = at_point(ctx, ctx.layout.node_point[n]);
      ++out.n_nodes_kept;
    }
    out.node_position.row(n) = locator.position(h).transpose();
    out.node_face(n) = h.triangle / 6;
    out.node_bary.row(n) =
        ctx.bs.face_coordinates(h.triangle, h.weights.cwiseMax(0.0) / h.weights.cwiseMax(0.0).sum())
            .transpose();
    out.node_move(n) = (out.node_position.row(n) - ctx.node_position.row(n)).norm();
  }
  return out;
}

}  // namespace specquad::param
