#include "specquad/subdivide/resample_layout.hpp"

#include <algorithm>
#include <array>
#include <map>

#include "specquad/core/errors.hpp"
#include "specquad/param/square_map.hpp"

namespace specquad::subdivide {
namespace {

struct Builder {
  const param::LayoutContext& ctx;
  const param::ParamLocator locator;
  int n;
  std::vector<Eigen::Vector3d> position;
  std::vector<int> face;
  std::vector<Eigen::Vector3d> bary;
  std::vector<int> vertex_curve;
  int n_missed = 0;
  double worst_miss = 0.0;
  std::vector<int> node_vertex;                   ///< #nodes
  std::map<std::pair<int, int>, int> arc_vertex;  ///< (arc, index from its saddle) -> vertex

  int add(const Eigen::Vector3d& x, int f, const Eigen::Vector3d& b, int curve) {
    position.push_back(x);
    face.push_back(f);
    bary.push_back(b);
    vertex_curve.push_back(curve);
    return static_cast<int>(position.size()) - 1;
  }

  int n_interpolated = 0;

  /// A vertex at (u, v) of cell c; in a cell left out of the parameterisation, the Coons patch
  /// of its (already sampled) sides.
  int sample(int c, const Eigen::Vector2d& uv, int curve) {
    if (!ctx.patches.cells[c].valid) return add_interpolated(c, uv, curve);
    const param::ParamLocator::Hit h = locator.locate(c, uv);
    if (h.triangle < 0)
      throw SolverError("subdivide: cell " + std::to_string(c) + " has no point at (" +
                        std::to_string(uv.x()) + ", " + std::to_string(uv.y()) + ")");
    if (h.inside < -1e-6) {
      ++n_missed;
      worst_miss = std::min(worst_miss, h.inside);
    }
    const Eigen::Vector3d w = h.weights.cwiseMax(0.0) / h.weights.cwiseMax(0.0).sum();
    return add(locator.position(h), h.triangle / 6, ctx.bs.face_coordinates(h.triangle, w), curve);
  }

  /// Position along side k of cell c at t in [0, 1] from corner k: the samples already taken
  /// on the arc, else the chord between the nodes.
  Eigen::Vector3d side_point(int c, int k, double t) {
    const double x = t * n;
    const int i = std::min(n - 1, static_cast<int>(x));
    const Eigen::Vector3d a = position[side_vertex_or_chord(c, k, i)];
    const Eigen::Vector3d b = position[side_vertex_or_chord(c, k, i + 1)];
    return a + (x - i) * (b - a);
  }
  int side_vertex_or_chord(int c, int k, int i) {
    const int a = ctx.cell_arcs(c, k);
    const int from = ctx.layout.cell_nodes(c, k), to = ctx.layout.cell_nodes(c, (k + 1) % 4);
    if (i == 0) return node_vertex[from];
    if (i == n) return node_vertex[to];
    const bool forward = ctx.arc_nodes(a, 0) == from;
    const auto it = arc_vertex.find({a, forward ? i : n - i});
    if (it != arc_vertex.end()) return it->second;
    const double t = static_cast<double>(i) / n;
    const int v = add((1 - t) * position[node_vertex[from]] + t * position[node_vertex[to]], -1,
                      Eigen::Vector3d::Zero(), ctx.arc_curve[a]);
    ++n_interpolated;
    arc_vertex.emplace(std::make_pair(a, forward ? i : n - i), v);
    return v;
  }
  int add_interpolated(int c, const Eigen::Vector2d& uv, int curve) {
    const double u = uv.x(), v = uv.y();
    const bool on_side = u <= 0 || u >= 1 || v <= 0 || v >= 1;
    Eigen::Vector3d x;
    if (on_side) {
      const int k = v <= 0 ? 0 : u >= 1 ? 1 : v >= 1 ? 2 : 3;
      const double t = k == 0 ? u : k == 1 ? v : k == 2 ? 1 - u : 1 - v;
      x = side_point(c, k, t);
    } else {  // Coons: sides blended, corners subtracted
      const Eigen::Vector3d p00 = position[node_vertex[ctx.layout.cell_nodes(c, 0)]];
      const Eigen::Vector3d p10 = position[node_vertex[ctx.layout.cell_nodes(c, 1)]];
      const Eigen::Vector3d p11 = position[node_vertex[ctx.layout.cell_nodes(c, 2)]];
      const Eigen::Vector3d p01 = position[node_vertex[ctx.layout.cell_nodes(c, 3)]];
      x = (1 - v) * side_point(c, 0, u) + v * side_point(c, 2, 1 - u) +
          (1 - u) * side_point(c, 3, 1 - v) + u * side_point(c, 1, v) -
          ((1 - u) * (1 - v) * p00 + u * (1 - v) * p10 + u * v * p11 + (1 - u) * v * p01);
    }
    ++n_interpolated;
    return add(x, -1, Eigen::Vector3d::Zero(), curve);
  }

  /// Vertex i (0..n) along side k of cell c, counted from corner k.
  int side_vertex(int c, int k, int i) {
    const int a = ctx.cell_arcs(c, k);
    const int from = ctx.layout.cell_nodes(c, k), to = ctx.layout.cell_nodes(c, (k + 1) % 4);
    if (i == 0) return node_vertex[from];
    if (i == n) return node_vertex[to];
    const bool forward = ctx.arc_nodes(a, 0) == from;
    const std::pair<int, int> key{a, forward ? i : n - i};
    const auto it = arc_vertex.find(key);
    if (it != arc_vertex.end()) return it->second;
    const Eigen::Vector2d c0 = param::square_corner(k), c1 = param::square_corner(k + 1);
    const double t = static_cast<double>(i) / n;
    const int v = sample(c, (1 - t) * c0 + t * c1, ctx.arc_curve[a]);
    arc_vertex.emplace(key, v);
    return v;
  }
};

/// Grid vertex (i, j) of cell c: corner (0,0) is the cell's corner 0, u along side 0.
int grid_vertex(Builder& b, int c, int i, int j) {
  const int n = b.n;
  if (j == 0) return b.side_vertex(c, 0, i);
  if (i == n) return b.side_vertex(c, 1, j);
  if (j == n) return b.side_vertex(c, 2, n - i);
  if (i == 0) return b.side_vertex(c, 3, n - j);
  return b.sample(c, Eigen::Vector2d(static_cast<double>(i) / n, static_cast<double>(j) / n), -1);
}

void add_nodes(Builder& b, const LayoutNodes& nodes) {
  for (Eigen::Index node = 0; node < nodes.position.rows(); ++node)
    b.node_vertex.push_back(b.add(nodes.position.row(node).transpose(), nodes.face(node),
                                  nodes.bary.row(node).transpose(), b.ctx.node_curve(node)));
}

/// The corner quad of cell c at its corner 0, (0,0)-(1/n,1/n) in the cell's square, pillowed:
/// four vertices sampled inside it (a fraction `kPillowInset` of its side in from each corner)
/// make an inner quad, joined to each side of the original by one quad. Replaces the quad at
/// `slot` by the inner one and appends the four others to `more`, all counter-clockwise.
constexpr double kPillowInset = 0.3;
void pillow_corner_quad(Builder& b, int c, std::array<int, 4>& slot,
                        std::vector<std::array<int, 4>>& more) {
  const std::array<int, 4> outer = slot;
  const double h = 1.0 / b.n, in = kPillowInset * h;
  const std::array<Eigen::Vector2d, 4> uv{Eigen::Vector2d(in, in), Eigen::Vector2d(h - in, in),
                                          Eigen::Vector2d(h - in, h - in),
                                          Eigen::Vector2d(in, h - in)};
  std::array<int, 4> inner{};
  for (int k = 0; k < 4; ++k) inner[k] = b.sample(c, uv[k], -1);
  slot = inner;
  for (int k = 0; k < 4; ++k)
    more.push_back({outer[k], outer[(k + 1) % 4], inner[(k + 1) % 4], inner[k]});
}

void add_curve_edges(const Builder& b, const std::vector<std::array<int, 3>>& edges,
                     quadmesh::QuadMesh& m) {
  m.curve_edges.resize(static_cast<Eigen::Index>(edges.size()), 2);
  m.curve_edge_curve.resize(static_cast<Eigen::Index>(edges.size()));
  for (std::size_t i = 0; i < edges.size(); ++i) {
    m.curve_edges.row(i) << edges[i][0], edges[i][1];
    m.curve_edge_curve(i) = edges[i][2];
  }
  for (std::uint8_t k : b.ctx.curve_kind)
    m.curve_kind.push_back(static_cast<quadmesh::CurveKind>(k));
}

}  // namespace

quadmesh::QuadMesh resample_layout(const param::LayoutContext& ctx,
                                   const param::CellParameterisation& param,
                                   const LayoutNodes& nodes, int n, SurfacePoints* points,
                                   const std::vector<int>& pillow_cells) {
  if (n < 1) throw InvalidInput("subdivide: --resample must be at least 1");
  Builder b{ctx, param::ParamLocator(ctx.bs, ctx.patches, param), n, {}, {}, {}, {}, 0, 0.0, {}, {},
            0};
  if (nodes.face.size() != nodes.position.rows() || nodes.bary.rows() != nodes.position.rows())
    throw InvalidInput("subdivide: node_face and node_bary must have a row per node");
  add_nodes(b, nodes);
  const auto n_cells = static_cast<int>(ctx.patches.cells.size());
  std::vector<std::array<int, 4>> quads;
  std::vector<std::array<int, 3>> curve_edges;  // (a, b, curve), each once
  // Valid cells first, so that an invalid cell finds the arcs it shares with them sampled.
  std::vector<int> order;
  for (int pass = 0; pass < 2; ++pass)
    for (int c = 0; c < n_cells; ++c)
      if (ctx.patches.cells[c].valid == (pass == 0)) order.push_back(c);
  quads.resize(static_cast<std::size_t>(n_cells) * n * n);
  std::vector<char> pillow(static_cast<std::size_t>(n_cells), 0);
  for (int c : pillow_cells) pillow.at(c) = 1;
  std::vector<std::array<int, 4>> pillow_quads;  // appended after the grid quads, by cell
  for (int c : order) {
    std::vector<int> grid((n + 1) * (n + 1));
    for (int j = 0; j <= n; ++j)
      for (int i = 0; i <= n; ++i) grid[j * (n + 1) + i] = grid_vertex(b, c, i, j);
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i)
        quads[(static_cast<std::size_t>(c) * n + j) * n + i] = {
            grid[j * (n + 1) + i], grid[j * (n + 1) + i + 1], grid[(j + 1) * (n + 1) + i + 1],
            grid[(j + 1) * (n + 1) + i]};
    if (pillow[c])
      pillow_corner_quad(b, c, quads[static_cast<std::size_t>(c) * n * n], pillow_quads);
    for (int k = 0; k < 4; ++k) {
      const int a = ctx.cell_arcs(c, k);
      const param::SideNeighbour nb = ctx.patches.cells[c].neighbour[k];
      // Each curve side once: from the cell with the lower id (or the only cell).
      if (ctx.arc_curve[a] < 0 || (nb.cell >= 0 && nb.cell < c)) continue;
      for (int i = 0; i < n; ++i)
        curve_edges.push_back(
            {b.side_vertex(c, k, i), b.side_vertex(c, k, i + 1), ctx.arc_curve[a]});
    }
  }
  quads.insert(quads.end(), pillow_quads.begin(), pillow_quads.end());
  quadmesh::QuadMesh m;
  m.V.resize(static_cast<Eigen::Index>(b.position.size()), 3);
  for (std::size_t v = 0; v < b.position.size(); ++v) m.V.row(v) = b.position[v].transpose();
  m.Q.resize(static_cast<Eigen::Index>(quads.size()), 4);
  for (std::size_t q = 0; q < quads.size(); ++q)
    m.Q.row(q) << quads[q][0], quads[q][1], quads[q][2], quads[q][3];
  add_curve_edges(b, curve_edges, m);
  m.vertex_curve = Eigen::Map<const Eigen::VectorXi>(
      b.vertex_curve.data(), static_cast<Eigen::Index>(b.vertex_curve.size()));
  std::vector<int> corners;
  for (Eigen::Index node = 0; node < ctx.node_type.size(); ++node)
    if (ctx.node_type(node) == 0 && ctx.corner[ctx.node_cell(node)])
      corners.push_back(b.node_vertex[node]);
  m.corners =
      Eigen::Map<const Eigen::VectorXi>(corners.data(), static_cast<Eigen::Index>(corners.size()));
  if (points) {
    points->face =
        Eigen::Map<const Eigen::VectorXi>(b.face.data(), static_cast<Eigen::Index>(b.face.size()));
    points->bary.resize(static_cast<Eigen::Index>(b.bary.size()), 3);
    for (std::size_t v = 0; v < b.bary.size(); ++v) points->bary.row(v) = b.bary[v].transpose();
    points->n_missed = b.n_missed;
    points->n_interpolated = b.n_interpolated;
    points->worst_miss = b.worst_miss;
  }
  return m;
}

void to_input_coordinates(const Eigen::Matrix4d& to_input, quadmesh::QuadMesh& mesh) {
  for (Eigen::Index v = 0; v < mesh.V.rows(); ++v) {
    const Eigen::Vector4d x(mesh.V(v, 0), mesh.V(v, 1), mesh.V(v, 2), 1.0);
    mesh.V.row(v) = (to_input * x).head<3>().transpose();
  }
}

}  // namespace specquad::subdivide
