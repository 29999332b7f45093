#include "specquad/param/seamless_relaxation.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <string>

#include <Eigen/CholmodSupport>
#include <Eigen/Sparse>

#include "specquad/core/errors.hpp"
#include "specquad/param/square_map.hpp"

namespace specquad::param {
namespace {

constexpr double kUnset = std::numeric_limits<double>::quiet_NaN();

/// Corners (3 s + i) at each subdivision point, CSR.
struct PointCorners {
  std::vector<int> offsets, corners;
};

PointCorners point_corners(const BarycentricSubdivision& bs) {
  PointCorners pc{std::vector<int>(bs.n_points() + 1, 0), {}};
  for (int s = 0; s < bs.n_triangles(); ++s)
    for (int i = 0; i < 3; ++i) ++pc.offsets[bs.T(s, i) + 1];
  for (int x = 0; x < bs.n_points(); ++x) pc.offsets[x + 1] += pc.offsets[x];
  pc.corners.resize(pc.offsets.back());
  std::vector<int> fill(pc.offsets.begin(), pc.offsets.end() - 1);
  for (int s = 0; s < bs.n_triangles(); ++s)
    for (int i = 0; i < 3; ++i) pc.corners[fill[bs.T(s, i)]++] = 3 * s + i;
  return pc;
}

/// The first corner at x that lies in a valid cell, -1 if none.
int first_valid_corner(const CellPatches& patches, const PointCorners& pc, int x) {
  for (int i = pc.offsets[x]; i < pc.offsets[x + 1]; ++i)
    if (patches.cells[patches.triangle_cell[pc.corners[i] / 3]].valid) return pc.corners[i];
  return -1;
}

/// How each corner's cell frame relates to its point's master frame (the frame of the point's
/// first corner), found by walking around the point across cell sides. A point where two walks
/// disagree is singular: the transitions around it do not close.
struct Gluing {
  std::vector<SquareMap> corner_map;  ///< 3 #triangles
  std::vector<char> singular;         ///< #points
};

Gluing glue(const BarycentricSubdivision& bs, const CellPatches& patches, const PointCorners& pc) {
  Gluing g{std::vector<SquareMap>(3 * bs.n_triangles()), std::vector<char>(bs.n_points(), 0)};
  std::vector<char> seen(3 * bs.n_triangles(), 0);
  std::vector<int> queue;
  auto valid = [&](int s) { return patches.cells[patches.triangle_cell[s]].valid; };
  for (int x = 0; x < bs.n_points(); ++x) {
    const int first = first_valid_corner(patches, pc, x);
    if (first < 0) continue;
    queue.assign(1, first);
    seen[queue[0]] = 1;
    for (std::size_t q = 0; q < queue.size(); ++q) {
      const int s = queue[q] / 3, i = queue[q] % 3;
      for (const int e : {i, (i + 2) % 3}) {  // the two edges of s at x
        const int u = bs.twin_triangle(s, e), ue = bs.twin_edge(s, e);
        if (u < 0 || !valid(u)) continue;
        const int corner = 3 * u + (e == i ? (ue + 1) % 3 : ue);
        const int side = patches.half_edge_side(s, e);
        const SquareMap m =
            side < 0
                ? g.corner_map[queue[q]]
                : g.corner_map[queue[q]].then(side_transition(side, patches.half_edge_side(u, ue)));
        if (!seen[corner]) {
          seen[corner] = 1;
          g.corner_map[corner] = m;
          queue.push_back(corner);
        } else if (!(g.corner_map[corner] == m)) {
          g.singular[x] = 1;
        }
      }
    }
  }
  return g;
}

/// Per point: each master coordinate fixed (a value) or free (NaN); fully fixed points use the
/// initial per-corner values instead.
struct Constraints {
  std::vector<Eigen::Vector2d> value;
  std::vector<char> full;
};

/// Fixes coordinate `comp` (0 u, 1 v) of corner `corner`'s cell frame at `val`, in the master
/// frame of its point; a contradiction fixes the point fully.
void fix_coordinate(const Gluing& g, int corner, int point, int comp, double val, Constraints& c) {
  const SquareMap& m = g.corner_map[corner];
  const Eigen::Matrix2d r = m.rotation();
  const int master = std::abs(r(comp, 0)) > 0.5 ? 0 : 1;
  const double q = (val - m.shift(comp)) / r(comp, master);
  double& slot = c.value[point](master);
  if (std::isnan(slot))
    slot = q;
  else if (std::abs(slot - q) > 1e-9)
    c.full[point] = 1;
}

Constraints constraints(const RelaxationInput& in, const Gluing& g) {
  const BarycentricSubdivision& bs = *in.bs;
  Constraints c{std::vector<Eigen::Vector2d>(bs.n_points(), Eigen::Vector2d(kUnset, kUnset)),
                std::vector<char>(g.singular.begin(), g.singular.end())};
  for (int x : in.fixed_points) c.full[x] = 1;
  for (int s = 0; s < bs.n_triangles(); ++s) {
    const int side = in.patches->half_edge_side(s, 0);
    if (side < 0) continue;
    const bool on_curve = bs.twin_triangle(s, 0) < 0 || in.curve_edge[bs.mesh_edge(s)];
    if (!on_curve) continue;
    // Side k lies on v = 0, u = 1, v = 1, u = 0 for k = 0..3.
    const int comp = side % 2 == 0 ? 1 : 0;
    const double val = (side == 1 || side == 2) ? 1.0 : 0.0;
    for (int i = 0; i < 2; ++i) fix_coordinate(g, 3 * s + i, bs.T(s, i), comp, val, c);
  }
  return c;
}

/// Sparse symmetric 2 #points system on the pattern of the subdivision's point graph.
struct System {
  std::vector<int> row_points_offsets, row_points;  ///< CSR of point neighbours (incl. self)
  Eigen::SparseMatrix<double> H;
  Eigen::VectorXd g;
  int position(int x, int y) const {  // index of y in x's sorted list
    const auto b = row_points.begin() + row_points_offsets[x];
    const auto e = row_points.begin() + row_points_offsets[x + 1];
    return static_cast<int>(std::lower_bound(b, e, y) - b);
  }
  double& at(int x, int a, int y, int b) {  // entry (2x + a, 2y + b)
    const int n = row_points_offsets[x + 1] - row_points_offsets[x];
    const int start = 4 * row_points_offsets[x] + a * 2 * n;  // columns 2x, 2x+1 follow each other
    return H.valuePtr()[start + 2 * position(x, y) + b];
  }
};

System allocate(const BarycentricSubdivision& bs) {
  System sys;
  const int n = bs.n_points();
  std::vector<std::vector<int>> nb(n);
  for (int x = 0; x < n; ++x) nb[x].push_back(x);
  for (int s = 0; s < bs.n_triangles(); ++s)
    for (int i = 0; i < 3; ++i) {
      nb[bs.T(s, i)].push_back(bs.T(s, (i + 1) % 3));
      nb[bs.T(s, (i + 1) % 3)].push_back(bs.T(s, i));
    }
  sys.row_points_offsets.assign(1, 0);
  for (auto& l : nb) {
    std::sort(l.begin(), l.end());
    l.erase(std::unique(l.begin(), l.end()), l.end());
    sys.row_points.insert(sys.row_points.end(), l.begin(), l.end());
    sys.row_points_offsets.push_back(static_cast<int>(sys.row_points.size()));
  }
  // Column-major storage of a symmetric matrix = row-major: column 2x + a lists 2y + b.
  sys.H.resize(2 * n, 2 * n);
  sys.H.resizeNonZeros(4 * static_cast<Eigen::Index>(sys.row_points.size()));
  int* outer = sys.H.outerIndexPtr();
  int* inner = sys.H.innerIndexPtr();
  int k = 0;
  for (int x = 0; x < n; ++x)
    for (int a = 0; a < 2; ++a) {
      outer[2 * x + a] = k;
      for (int p = sys.row_points_offsets[x]; p < sys.row_points_offsets[x + 1]; ++p)
        for (int b = 0; b < 2; ++b) inner[k++] = 2 * sys.row_points[p] + b;
    }
  outer[2 * n] = k;
  std::fill(sys.H.valuePtr(), sys.H.valuePtr() + k, 0.0);
  sys.g = Eigen::VectorXd::Zero(2 * n);
  return sys;
}

/// A corner's uv as an affine function of its point's master coordinates: uv = M q + t
/// (M = 0 for fully fixed points, whose value is their initial one).
void corner_affine(const RelaxationInput& in, const Gluing& g, const Constraints& c, int corner,
                   Eigen::Matrix2d& M, Eigen::Vector2d& t) {
  const int x = in.bs->T(corner / 3, corner % 3);
  if (c.full[x]) {
    M.setZero();
    t = in.initial->block<1, 2>(corner / 3, 2 * (corner % 3)).transpose();
    return;
  }
  M = g.corner_map[corner].rotation();
  t = g.corner_map[corner].shift;
}

void assemble(const RelaxationInput& in, const Gluing& g, const Constraints& c, System& sys) {
  const BarycentricSubdivision& bs = *in.bs;
  Eigen::Matrix2d Ma, Mb;
  Eigen::Vector2d ta, tb;
  for (int s = 0; s < bs.n_triangles(); ++s)
    for (int i = 0; i < 3 && in.patches->cells[in.patches->triangle_cell[s]].valid; ++i) {
      const double w = (*in.weights)(s, i);
      const int j = (i + 1) % 3, a = bs.T(s, i), b = bs.T(s, j);
      corner_affine(in, g, c, 3 * s + i, Ma, ta);
      corner_affine(in, g, c, 3 * s + j, Mb, tb);
      const Eigen::Vector2d d = ta - tb;
      const Eigen::Matrix2d AA = w * Ma.transpose() * Ma, BB = w * Mb.transpose() * Mb;
      const Eigen::Matrix2d AB = -w * Ma.transpose() * Mb;
      const Eigen::Vector2d ga = -w * Ma.transpose() * d, gb = w * Mb.transpose() * d;
      for (int r = 0; r < 2; ++r) {
        for (int q = 0; q < 2; ++q) {
          sys.at(a, r, a, q) += AA(r, q);
          sys.at(b, r, b, q) += BB(r, q);
          sys.at(a, r, b, q) += AB(r, q);
          sys.at(b, r, a, q) += AB(q, r);
        }
        sys.g(2 * a + r) += ga(r);
        sys.g(2 * b + r) += gb(r);
      }
    }
}

/// Master-frame starting values (the first corner's initial uv) and a small pull towards them,
/// which removes the translations a closed or cylindrical layout would leave free.
Eigen::VectorXd regularise(const RelaxationInput& in, const PointCorners& pc, const Gluing& g,
                           System& sys) {
  const int n = in.bs->n_points();
  Eigen::VectorXd q0 = Eigen::VectorXd::Zero(2 * n);
  for (int x = 0; x < n; ++x) {
    const int corner = first_valid_corner(*in.patches, pc, x);
    if (corner < 0) continue;
    const Eigen::Vector2d uv = in.initial->block<1, 2>(corner / 3, 2 * (corner % 3)).transpose();
    q0.segment<2>(2 * x) = g.corner_map[corner].inverse().apply(uv);
  }
  const double eps = 1e-9 * (sys.H.diagonal().sum() / std::max(1, 2 * n));
  for (int x = 0; x < n; ++x)
    for (int a = 0; a < 2; ++a) {
      sys.at(x, a, x, a) += eps;
      sys.g(2 * x + a) += eps * q0(2 * x + a);
    }
  return q0;
}

/// Eliminates fixed coordinates (and fully fixed points) symmetrically.
void eliminate(const Constraints& c, System& sys) {
  const Eigen::Index n2 = sys.H.rows();
  Eigen::VectorXd val = Eigen::VectorXd::Zero(n2);
  std::vector<char> fixed(n2, 0);
  for (std::size_t x = 0; x < c.value.size(); ++x)
    for (int a = 0; a < 2; ++a) {
      if (c.full[x] || !std::isnan(c.value[x](a))) fixed[2 * x + a] = 1;
      if (!c.full[x] && !std::isnan(c.value[x](a))) val(2 * x + a) = c.value[x](a);
    }
  for (Eigen::Index col = 0; col < n2; ++col)
    for (Eigen::SparseMatrix<double>::InnerIterator it(sys.H, col); it; ++it) {
      const Eigen::Index row = it.row();
      if (fixed[col] || fixed[row]) {
        if (!fixed[row]) sys.g(row) -= it.value() * val(col);
        it.valueRef() = row == col ? 1.0 : 0.0;
      }
    }
  for (Eigen::Index k = 0; k < n2; ++k)
    if (fixed[k]) sys.g(k) = val(k);
}

}  // namespace

double dirichlet_energy(const BarycentricSubdivision& bs, const Eigen::MatrixXd& weights,
                        const CornerUV& uv) {
  double e = 0.0;
  for (int s = 0; s < bs.n_triangles(); ++s)
    for (int i = 0; i < 3; ++i) {
      const int j = (i + 1) % 3;
      e += weights(s, i) * (uv.block<1, 2>(s, 2 * i) - uv.block<1, 2>(s, 2 * j)).squaredNorm();
    }
  return e;
}

RelaxationResult seamless_relaxation(const RelaxationInput& in) {
  const BarycentricSubdivision& bs = *in.bs;
  const PointCorners pc = point_corners(bs);
  const Gluing g = glue(bs, *in.patches, pc);
  const Constraints c = constraints(in, g);
  System sys = allocate(bs);
  assemble(in, g, c, sys);
  regularise(in, pc, g, sys);
  eliminate(c, sys);

  RelaxationResult r;
  const auto t0 = std::chrono::steady_clock::now();
  Eigen::CholmodSupernodalLLT<Eigen::SparseMatrix<double>, Eigen::Lower> solver;
  // AMD alone: on these 2D mesh systems METIS costs more to compute than it saves.
  solver.cholmod().nmethods = 1;
  solver.cholmod().method[0].ordering = CHOLMOD_AMD;
  solver.compute(sys.H);
  if (solver.info() != Eigen::Success)
    throw SolverError("param-relax: the relaxation system (" + std::to_string(sys.H.rows()) +
                      " unknowns) is not positive definite; check the layout for cells with "
                      "self-adjacent sides");
  const Eigen::VectorXd q = solver.solve(sys.g);
  r.solve_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  Eigen::Matrix2d M;
  Eigen::Vector2d t;
  r.uv = *in.initial;
  for (int s = 0; s < bs.n_triangles(); ++s)
    for (int i = 0; i < 3 && in.patches->cells[in.patches->triangle_cell[s]].valid; ++i) {
      const int x = bs.T(s, i);
      corner_affine(in, g, c, 3 * s + i, M, t);
      r.uv.block<1, 2>(s, 2 * i) = (M * q.segment<2>(2 * x) + t).transpose();
    }
  for (int x = 0; x < bs.n_points(); ++x) {
    r.n_points_fixed += c.full[x];
    r.n_singular_points += g.singular[x];
    r.n_points_on_curves += !c.full[x] && !(std::isnan(c.value[x](0)) && std::isnan(c.value[x](1)));
  }
  r.n_unknowns = static_cast<int>(sys.H.rows());
  r.energy_initial = dirichlet_energy(bs, *in.weights, *in.initial);
  r.energy_final = dirichlet_energy(bs, *in.weights, r.uv);
  return r;
}

}  // namespace specquad::param
