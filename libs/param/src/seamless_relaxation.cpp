#include "specquad/param/seamless_relaxation.hpp"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <limits>
#include <string>

#include <Eigen/CholmodSupport>
#include <Eigen/Geometry>
#include <Eigen/Sparse>

#include "specquad/core/capped_openmp_teams.hpp"
#include "specquad/core/errors.hpp"
#include "specquad/param/square_map.hpp"

namespace specquad::param {
namespace {

constexpr double kUnset = std::numeric_limits<double>::quiet_NaN();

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
  auto valid = [&](int s) { return patches.cells[patches.triangle_cell[s]].valid; };
  // Each point's walk touches only its own corners: points are independent.
#pragma omp parallel for schedule(dynamic, 4096)
  for (int x = 0; x < bs.n_points(); ++x) {
    thread_local std::vector<int> queue;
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
  const double q = (val - m.shift()(comp)) / r(comp, master);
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

/// A point's master coordinates as a combination of unknown points' master coordinates:
/// q_y = sum_j R_j q_{x_j} + c. Unknowns are the mesh vertices and the few subdivision points
/// that cannot be interpolated; every other edge midpoint and barycentre is the average of its
/// edge's or face's vertices (the map is linear on each input triangle, in any one cell frame),
/// which cuts the unknowns about six-fold and changes nothing where a triangle lies in one cell.
template <int kMax>
struct ExpansionOf {
  int n = 0;
  std::array<int, kMax> point{};
  std::array<Eigen::Matrix2d, kMax> R;
  Eigen::Vector2d c = Eigen::Vector2d::Zero();
  void add(int x, const Eigen::Matrix2d& r) {
    for (int j = 0; j < n; ++j)
      if (point[j] == x) {
        R[j] += r;
        return;
      }
    point[n] = x, R[n] = r, ++n;
  }
};
/// A point or a corner: itself or up to three parents.
using Expansion = ExpansionOf<3>;
/// A difference of two corners: up to six points.
using Difference = ExpansionOf<6>;

struct Reduction {
  std::vector<int> unknown;        ///< #points: unknown index, -1 if interpolated or fixed
  std::vector<Expansion> expand;   ///< #points (for interpolated points)
  std::vector<char> interpolated;  ///< #points
  int n_unknowns = 0;
};

int corner_of(const BarycentricSubdivision& bs, int s, int x) {
  for (int i = 0; i < 3; ++i)
    if (bs.T(s, i) == x) return 3 * s + i;
  return -1;
}

/// Adds parent x's contribution, weight w, to y's expansion, seen from small triangle s (which
/// has corners at both x and y): x's master -> s's frame -> y's master.
void add_parent(const RelaxationInput& in, const Gluing& g, const Constraints& c, int s, int x,
                int y, double w, Expansion& e) {
  const SquareMap to_y = g.corner_map[corner_of(*in.bs, s, y)].inverse();
  const int cx = corner_of(*in.bs, s, x);
  if (c.full[x]) {
    e.c += w * to_y.apply(in.initial->block<1, 2>(s, 2 * (cx % 3)).transpose());
  } else {
    const SquareMap m = g.corner_map[cx].then(to_y);
    e.add(x, w * m.rotation());
    e.c += w * m.shift();
  }
}

bool all_valid(const RelaxationInput& in, const PointCorners& pc, int y) {
  for (int i = pc.offsets[y]; i < pc.offsets[y + 1]; ++i)
    if (!in.patches->cells[in.patches->triangle_cell[pc.corners[i] / 3]].valid) return false;
  return pc.offsets[y] < pc.offsets[y + 1];
}

Reduction reduce(const RelaxationInput& in, const PointCorners& pc, const Gluing& g,
                 const Constraints& c) {
  const BarycentricSubdivision& bs = *in.bs;
  Reduction r{std::vector<int>(bs.n_points(), -1), std::vector<Expansion>(bs.n_points()),
              std::vector<char>(bs.n_points(), 0), 0};
  auto plain = [&](int y) { return !c.full[y] && !g.singular[y] && all_valid(in, pc, y); };
  // Edge midpoints: from the two small triangles on either side of the half-edge at each end.
  for (int s = 0; s < bs.n_triangles(); s += 2) {  // (t, k, 0): corners p, m, b
    const int m = bs.T(s, 1);
    if (r.interpolated[m] || !plain(m)) continue;
    const int p = bs.T(s, 0), q = bs.T(s + 1, 1);  // (t, k, 1): m, q, b
    Expansion e;
    add_parent(in, g, c, s, p, m, 0.5, e);
    add_parent(in, g, c, s + 1, q, m, 0.5, e);
    r.expand[m] = e;
    r.interpolated[m] = 1;
  }
  // Barycentres of faces whose midpoints are not fixed.
  for (int t = 0; t < bs.n_faces; ++t) {
    const int b = bs.face_vertex(t);
    bool ok = plain(b);
    for (int k = 0; k < 3 && ok; ++k) ok = !c.full[bs.T(6 * t + 2 * k, 1)];
    if (!ok) continue;
    Expansion e;
    for (int k = 0; k < 3; ++k)
      add_parent(in, g, c, 6 * t + 2 * k, bs.T(6 * t + 2 * k, 0), b, 1.0 / 3.0, e);
    r.expand[b] = e;
    r.interpolated[b] = 1;
  }
  for (int y = 0; y < bs.n_points(); ++y)
    if (!r.interpolated[y] && !c.full[y] && pc.offsets[y] < pc.offsets[y + 1])
      r.unknown[y] = r.n_unknowns++;
  return r;
}

/// A corner's uv as an expansion over unknown points (their master coordinates).
Expansion corner_expansion(const RelaxationInput& in, const Gluing& g, const Constraints& c,
                           const Reduction& red, int corner) {
  const int s = corner / 3, y = in.bs->T(s, corner % 3);
  Expansion out;
  if (c.full[y]) {
    out.c = in.initial->block<1, 2>(s, 2 * (corner % 3)).transpose();
    return out;
  }
  const SquareMap& m = g.corner_map[corner];
  const Eigen::Matrix2d R = m.rotation();
  if (!red.interpolated[y]) {
    out.add(red.unknown[y], R);
  } else {
    const Expansion& e = red.expand[y];
    for (int j = 0; j < e.n; ++j) out.add(red.unknown[e.point[j]], R * e.R[j]);
    out.c = R * e.c;
  }
  out.c += m.shift();
  return out;
}

/// Sparse symmetric system over the unknowns (2 each), on the pattern of the unknowns that
/// share a small triangle.
struct System {
  std::vector<int> offsets, columns;  ///< CSR of unknown neighbours (incl. self), sorted
  Eigen::SparseMatrix<double> H;
  Eigen::VectorXd g;
  double& at(int x, int a, int y, int b) {  // entry (2x + a, 2y + b), stored in column 2x + a
    const int n = offsets[x + 1] - offsets[x];
    const auto first = columns.begin() + offsets[x];
    const int pos = static_cast<int>(std::lower_bound(first, first + n, y) - first);
    return H.valuePtr()[4 * offsets[x] + a * 2 * n + 2 * pos + b];
  }
};

/// One term of the energy: a triangle (a small one, or a whole input face lying in one cell)
/// with its corners as expansions and the weight of each edge (corner i to corner i+1).
struct Element {
  std::array<Expansion, 3> corner;
  std::array<double, 3> weight{};
};

/// Half the cotangent of the angle at corner k of input face t, clamped like harmonic_weights.
double face_weight(const BarycentricSubdivision& bs, int t, int k) {
  const Eigen::Vector3d o = bs.X.row(bs.F(t, k));
  const Eigen::Vector3d a = Eigen::Vector3d(bs.X.row(bs.F(t, (k + 1) % 3))) - o;
  const Eigen::Vector3d b = Eigen::Vector3d(bs.X.row(bs.F(t, (k + 2) % 3))) - o;
  const double cross = a.cross(b).norm();
  return std::max(0.5 * (cross > 0 ? a.dot(b) / cross : 0.0), 1e-4);
}

/// The energy's elements: an input face whose six small triangles lie in one valid cell and
/// whose midpoints and barycentre are interpolated is one linear triangle (cotangent weights of
/// the face); every other small triangle of a valid cell is its own element. They are computed
/// on the fly each time they are visited, never stored: stored, they took 250 MiB on fandisk
/// (half a million elements of 430 bytes) and the page faults of that memory were a fifth of
/// param-relax's time.
struct ElementSource {
  const RelaxationInput& in;
  const Gluing& g;
  const Constraints& c;
  const Reduction& red;

  /// Calls visit(const Element&) for every element, in input-face order.
  template <class Visit>
  void for_each(Visit&& visit) const {
    const BarycentricSubdivision& bs = *in.bs;
    const auto& cell = in.patches->triangle_cell;
    Element el;
    for (int t = 0; t < bs.n_faces; ++t) {
      bool clean = in.patches->cells[cell[6 * t]].valid && red.interpolated[bs.face_vertex(t)];
      for (int j = 1; j < 6 && clean; ++j) clean = cell[6 * t + j] == cell[6 * t];
      for (int k = 0; k < 3 && clean; ++k) clean = red.interpolated[bs.T(6 * t + 2 * k, 1)];
      if (clean) {
        for (int k = 0; k < 3; ++k) {
          el.corner[k] = corner_expansion(in, g, c, red, 3 * (6 * t + 2 * k));  // F(t,k)
          el.weight[k] = face_weight(bs, t, (k + 2) % 3);  // edge k is opposite corner k+2
        }
        visit(el);
        continue;
      }
      for (int s = 6 * t; s < 6 * t + 6; ++s) {
        if (!in.patches->cells[cell[s]].valid) continue;
        for (int i = 0; i < 3; ++i) {
          el.corner[i] = corner_expansion(in, g, c, red, 3 * s + i);
          el.weight[i] = (*in.weights)(s, i);
        }
        visit(el);
      }
    }
  }
};

/// Each unknown's neighbours (itself included): unknowns that share an element, without
/// duplicates, in rows of `width` slots (row x at x * width, its length in count[x]). False if a
/// row would need more than `width` slots.
bool neighbour_rows(const ElementSource& elements, int n_unknowns, int width,
                    std::vector<int>& slots, std::vector<int>& count) {
  slots.assign(static_cast<std::size_t>(n_unknowns) * width, 0);
  count.assign(n_unknowns, 1);
  for (int x = 0; x < n_unknowns; ++x) slots[static_cast<std::size_t>(x) * width] = x;
  bool fits = true;
  elements.for_each([&](const Element& el) {
    if (!fits) return;
    std::array<int, 9> pts{};
    int n = 0;
    for (const Expansion& e : el.corner)
      for (int j = 0; j < e.n; ++j) pts[n++] = e.point[j];
    for (int i = 0; i < n; ++i) {
      int* row = slots.data() + static_cast<std::size_t>(pts[i]) * width;
      int& len = count[pts[i]];
      for (int j = 0; j < n; ++j) {
        if (std::find(row, row + len, pts[j]) != row + len) continue;
        if (len == width) {
          fits = false;
          return;
        }
        row[len++] = pts[j];
      }
    }
  });
  return fits;
}

/// The system's pattern (rows of the unknowns sharing an element) with zero values.
System allocate(const ElementSource& elements, int n_unknowns) {
  // About 7 neighbours per unknown on the examples (17 at most on beetle): 24 slots almost always
  // suffice, and a wider retry covers the rest.
  std::vector<int> slots, count;
  int width = 24;
  while (!neighbour_rows(elements, n_unknowns, width, slots, count)) width *= 2;
  System sys;
  sys.offsets.assign(1, 0);
  sys.offsets.reserve(static_cast<std::size_t>(n_unknowns) + 1);
  for (int x = 0; x < n_unknowns; ++x) {
    int* row = slots.data() + static_cast<std::size_t>(x) * width;
    std::sort(row, row + count[x]);
    sys.columns.insert(sys.columns.end(), row, row + count[x]);
    sys.offsets.push_back(static_cast<int>(sys.columns.size()));
  }
  sys.H.resize(2 * n_unknowns, 2 * n_unknowns);
  sys.H.resizeNonZeros(4 * static_cast<Eigen::Index>(sys.columns.size()));
  int* outer = sys.H.outerIndexPtr();
  int* inner = sys.H.innerIndexPtr();
  int k = 0;
  for (int x = 0; x < n_unknowns; ++x)
    for (int a = 0; a < 2; ++a) {
      outer[2 * x + a] = k;
      for (int p = sys.offsets[x]; p < sys.offsets[x + 1]; ++p)
        for (int b = 0; b < 2; ++b) inner[k++] = 2 * sys.columns[p] + b;
    }
  outer[2 * n_unknowns] = k;
  std::fill(sys.H.valuePtr(), sys.H.valuePtr() + k, 0.0);
  sys.g = Eigen::VectorXd::Zero(2 * n_unknowns);
  return sys;
}

/// Adds w |E_a - E_b|^2 for each edge of each small triangle: the three edges are summed into
/// one small dense form over the triangle's points first, then scattered once per point pair.
void assemble(const ElementSource& elements, System& sys) {
  constexpr int kMaxPoints = 9;
  std::array<int, kMaxPoints> pts{};
  Eigen::Matrix<double, 2 * kMaxPoints, 2 * kMaxPoints> h;
  Eigen::Matrix<double, 2 * kMaxPoints, 1> grad;
  elements.for_each([&](const Element& el) {
    int n = 0;
    auto slot = [&](int x) {
      for (int j = 0; j < n; ++j)
        if (pts[j] == x) return j;
      pts[n] = x;
      return n++;
    };
    h.setZero();
    grad.setZero();
    for (int i = 0; i < 3; ++i) {
      const double w = el.weight[i];
      const Expansion& ea = el.corner[i];
      const Expansion& eb = el.corner[(i + 1) % 3];
      Difference d;  // ea - eb
      for (int j = 0; j < ea.n; ++j) d.add(ea.point[j], ea.R[j]);
      for (int j = 0; j < eb.n; ++j) d.add(eb.point[j], -eb.R[j]);
      d.c = ea.c - eb.c;
      std::array<int, 6> at{};
      for (int u = 0; u < d.n; ++u) at[u] = slot(d.point[u]);
      for (int u = 0; u < d.n; ++u) {
        grad.segment<2>(2 * at[u]) -= w * d.R[u].transpose() * d.c;
        for (int v = 0; v < d.n; ++v)
          h.block<2, 2>(2 * at[u], 2 * at[v]) += w * d.R[u].transpose() * d.R[v];
      }
    }
    for (int u = 0; u < n; ++u) {
      sys.g.segment<2>(2 * pts[u]) += grad.segment<2>(2 * u);
      for (int v = 0; v < n; ++v) {
        // Column 2 pts[v] + b holds rows 2 pts[u] + a at one offset.
        const int x = pts[v], y = pts[u];
        const int len = sys.offsets[x + 1] - sys.offsets[x];
        const auto first = sys.columns.begin() + sys.offsets[x];
        const int pos = static_cast<int>(std::lower_bound(first, first + len, y) - first);
        double* col0 = sys.H.valuePtr() + 4 * sys.offsets[x] + 2 * pos;
        double* col1 = col0 + 2 * len;
        col0[0] += h(2 * u, 2 * v), col0[1] += h(2 * u + 1, 2 * v);
        col1[0] += h(2 * u, 2 * v + 1), col1[1] += h(2 * u + 1, 2 * v + 1);
      }
    }
  });
}

/// A small pull of every unknown towards its starting value (the per-cell maps), which removes
/// the translations a closed or cylindrical layout would leave free.
void regularise(const RelaxationInput& in, const PointCorners& pc, const Gluing& g,
                const Reduction& red, System& sys) {
  const double eps = 1e-9 * (sys.H.diagonal().sum() / std::max<Eigen::Index>(1, sys.H.rows()));
  for (int y = 0; y < in.bs->n_points(); ++y) {
    const int u = red.unknown[y];
    if (u < 0) continue;
    const int corner = first_valid_corner(*in.patches, pc, y);
    Eigen::Vector2d q0 = Eigen::Vector2d::Zero();
    if (corner >= 0)
      q0 = g.corner_map[corner].inverse().apply(
          in.initial->block<1, 2>(corner / 3, 2 * (corner % 3)).transpose());
    for (int a = 0; a < 2; ++a) {
      sys.at(u, a, u, a) += eps;
      sys.g(2 * u + a) += eps * q0(a);
    }
  }
}

/// Eliminates the coordinates the curves fix, symmetrically.
void eliminate(const Constraints& c, const Reduction& red, System& sys) {
  const Eigen::Index n2 = sys.H.rows();
  Eigen::VectorXd val = Eigen::VectorXd::Zero(n2);
  std::vector<char> fixed(n2, 0);
  for (std::size_t y = 0; y < c.value.size(); ++y) {
    const int u = red.unknown[y];
    if (u < 0) continue;
    for (int a = 0; a < 2; ++a)
      if (!std::isnan(c.value[y](a))) fixed[2 * u + a] = 1, val(2 * u + a) = c.value[y](a);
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

Eigen::Vector2d evaluate(const Expansion& e, const Eigen::VectorXd& q) {
  Eigen::Vector2d uv = e.c;
  for (int j = 0; j < e.n; ++j) uv += e.R[j] * q.segment<2>(2 * e.point[j]);
  return uv;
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
  const Reduction red = reduce(in, pc, g, c);
  const ElementSource elements{in, g, c, red};
  System sys = allocate(elements, red.n_unknowns);
  assemble(elements, sys);
  regularise(in, pc, g, red, sys);
  eliminate(c, red, sys);

  RelaxationResult r;
  const auto t0 = std::chrono::steady_clock::now();
  Eigen::VectorXd q = Eigen::VectorXd::Zero(sys.H.rows());
  if (sys.H.rows() > 0) {  // none when every cell is left out
    Eigen::CholmodSupernodalLLT<Eigen::SparseMatrix<double>, Eigen::Lower> solver;
    // AMD alone: on these 2D mesh systems METIS costs more to compute than it saves.
    solver.cholmod().nmethods = 1;
    solver.cholmod().method[0].ordering = CHOLMOD_AMD;
    {
      const CappedOpenMpTeams capped;  // CHOLMOD's teams of 4 on 2 cores
      solver.compute(sys.H);
    }
    if (solver.info() != Eigen::Success)
      throw SolverError("param-relax: the relaxation system (" + std::to_string(sys.H.rows()) +
                        " unknowns) is not positive definite; check the layout for cells with "
                        "self-adjacent sides");
    q = solver.solve(sys.g);
  }
  r.solve_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  r.uv = *in.initial;
#pragma omp parallel for schedule(static)
  for (int s = 0; s < bs.n_triangles(); ++s)
    for (int i = 0; i < 3 && in.patches->cells[in.patches->triangle_cell[s]].valid; ++i)
      r.uv.block<1, 2>(s, 2 * i) =
          evaluate(corner_expansion(in, g, c, red, 3 * s + i), q).transpose();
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
