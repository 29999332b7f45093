#include "scenes.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <set>

#include "specquad/core/errors.hpp"
#include "specquad/render/labels.hpp"

namespace specquad::render_app {
namespace {

using Eigen::Vector3d;
using render::Rgb;
using render::rgb8;

constexpr Rgb kArc = rgb8(25, 25, 30), kCurve = rgb8(70, 70, 75);
constexpr Rgb kNodeColor[3] = {rgb8(0, 200, 255), rgb8(40, 200, 60), rgb8(255, 220, 0)};
constexpr Rgb kQuadFace = rgb8(200, 203, 210), kQuadEdge = rgb8(15, 15, 15),
              kQuadCurve = rgb8(225, 25, 25);
/// Surfaces are shaded smoothly except across edges sharper than this (degrees).
constexpr double kCreaseDeg = 30;
constexpr Rgb kDeficit = rgb8(30, 110, 255), kExcess = rgb8(255, 140, 0);

/// A number for a label: 4 significant digits.
std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4g", v);
  return buf;
}

std::string count(Eigen::Index n, const char* what) {
  return std::to_string(n) + " " + what;
}

std::vector<std::string> header(const Context& c, const std::string& title) {
  std::vector<std::string> lines{c.model.empty() ? title : c.model + ": " + title};
  if (c.lambda) lines.push_back("lambda " + num(*c.lambda));
  return lines;
}

void finish_labels(std::vector<std::string>& lines, const Context& c) {
  if (!c.extra_label.empty()) lines.push_back(c.extra_label);
}

/// Bounding-box diagonal of the rows of V.
double diagonal(const Eigen::MatrixXd& V) {
  return V.rows() ? (V.colwise().maxCoeff() - V.colwise().minCoeff()).norm() : 1.0;
}

/// Picture pixels per scene unit, roughly (the scene's diagonal spans the picture's smaller side).
double pixels_per_unit(const Eigen::MatrixXd& V, const Context& c) {
  return std::min(c.width, c.height) / std::max(diagonal(V), 1e-12);
}

/// Base line width: 1.6 pixels at 1000 x 800.
double line_width(const Context& c) {
  return 0.6 + 0.5 * render::font_scale(c.width, c.height);
}

/// The surface with one colour per vertex, smoothly shaded except across creases.
render::Scene surface(const Surface& s, const std::vector<Rgb>& colors) {
  render::Scene scene;
  for (Eigen::Index v = 0; v < s.V.rows(); ++v) scene.vertices.push_back(s.V.row(v).transpose());
  scene.vertex_colors = colors;
  for (Eigen::Index t = 0; t < s.F.rows(); ++t)
    scene.triangles.push_back({s.F(t, 0), s.F(t, 1), s.F(t, 2)});
  scene.corner_normals = render::crease_normals(scene.vertices, scene.triangles, kCreaseDeg);
  return scene;
}

/// The crease-aware corner normals of the prep mesh.
std::vector<std::array<Vector3d, 3>> corner_normals(const Surface& s) {
  return surface(s, std::vector<Rgb>(s.V.rows())).corner_normals;
}

void add_curves(render::Scene& scene, const Surface& s, const Rgb& color, double width) {
  for (Eigen::Index e = 0; e < s.curve_edges.rows(); ++e)
    scene.lines.push_back(
        {{s.V.row(s.curve_edges(e, 0)).transpose(), s.V.row(s.curve_edges(e, 1)).transpose()},
         color,
         width});
}

/// Median arc length in scene units (for the node marker size).
double median_arc_length(const Complex& k) {
  std::vector<double> len;
  for (const auto& arc : k.arcs) {
    double l = 0;
    for (std::size_t i = 0; i + 1 < arc.size(); ++i) l += (arc[i + 1] - arc[i]).norm();
    len.push_back(l);
  }
  if (len.empty()) return 0;
  std::nth_element(len.begin(), len.begin() + len.size() / 2, len.end());
  return len[len.size() / 2];
}

void add_complex(render::Scene& scene, const Surface& s, const Complex& k, const Context& c) {
  for (const auto& arc : k.arcs) scene.lines.push_back({arc, kArc, line_width(c)});
  const double arc_px = median_arc_length(k) * pixels_per_unit(s.V, c);
  const double diameter = std::clamp(0.3 * arc_px, 4.0, 0.012 * std::min(c.width, c.height) + 2);
  // Saddles first, extrema on top.
  for (int type : {1, 0, 2})
    for (Eigen::Index n = 0; n < k.node_position.rows(); ++n)
      if (k.node_type[n] == type)
        scene.markers.push_back({k.node_position.row(n).transpose(), kNodeColor[type], diameter});
}

std::string complex_counts(const Complex& k) {
  int n[3] = {0, 0, 0};
  for (int t : k.node_type)
    if (t >= 0 && t < 3) ++n[t];
  return count(n[0], "minima (cyan), ") + count(n[1], "saddles (green), ") +
         count(n[2], "maxima (yellow); ") +
         count(static_cast<Eigen::Index>(k.arcs.size()), "arcs, ") + count(k.n_cells, "cells");
}

/// The colour range of f: the 99th percentile of |f| (a few extreme vertices, e.g. in a
/// boundary layer, would otherwise wash out the whole picture); colours saturate beyond it.
double color_range(const Eigen::VectorXd& f) {
  std::vector<double> a(f.data(), f.data() + f.size());
  for (double& v : a) v = std::abs(v);
  if (a.empty()) return 1;
  const std::size_t k = std::min(a.size() - 1, a.size() * 99 / 100);
  std::nth_element(a.begin(), a.begin() + static_cast<std::ptrdiff_t>(k), a.end());
  return a[k] > 0 ? a[k] : 1;
}

/// Small triangle 6t + 2k + j of face t: corner F(t, k + j), midpoint of edge k, barycentre.
std::array<Vector3d, 3> sector(const Surface& s, Eigen::Index t, int k, int j) {
  const Vector3d a = s.V.row(s.F(t, k)).transpose(), b = s.V.row(s.F(t, (k + 1) % 3)).transpose();
  const Vector3d bary =
      (s.V.row(s.F(t, 0)) + s.V.row(s.F(t, 1)) + s.V.row(s.F(t, 2))).transpose() / 3;
  const Vector3d mid = (a + b) / 2;
  return j == 0 ? std::array<Vector3d, 3>{a, mid, bary} : std::array<Vector3d, 3>{mid, b, bary};
}

}  // namespace

Picture qe_picture(const Surface& s, const Eigen::VectorXd& f, const Complex* complex,
                   const Context& c) {
  const double fmax = color_range(f);
  std::vector<Rgb> colors;
  for (Eigen::Index v = 0; v < f.size(); ++v) colors.push_back(render::diverging_map(f[v] / fmax));
  Picture p{
      surface(s, colors), header(c, complex ? "QE f with its Morse-Smale complex" : "QE f"), {}};
  p.labels.push_back(count(s.V.rows(), "vertices, ") + count(s.F.rows(), "faces"));
  if (complex) {
    add_complex(p.scene, s, *complex, c);
    p.labels.push_back(complex_counts(*complex));
  } else {
    add_curves(p.scene, s, kCurve, 0.6 * line_width(c));
  }
  finish_labels(p.labels, c);
  p.bar = render::ColorBar{[](double t) { return render::diverging_map(2 * t - 1); }, "f",
                           "<= " + num(-fmax), "0", ">= " + num(fmax)};
  return p;
}

Picture density_picture(const Surface& s, const Context& c) {
  const double lo = s.r.size() ? s.r.minCoeff() : 0, hi = s.r.size() ? s.r.maxCoeff() : 1;
  std::vector<Rgb> colors;
  for (Eigen::Index v = 0; v < s.r.size(); ++v)
    colors.push_back(render::sequential_map(hi > lo ? (s.r[v] - lo) / (hi - lo) : 0.5));
  Picture p{surface(s, colors), header(c, "density r"), {}};
  p.labels.push_back(count(s.V.rows(), "vertices, ") + count(s.F.rows(), "faces; r in [") +
                     num(lo) + ", " + num(hi) + "]");
  add_curves(p.scene, s, kCurve, 0.6 * line_width(c));
  finish_labels(p.labels, c);
  if (hi > lo) {
    p.bar = render::ColorBar{render::sequential_map, "r", num(lo), num((lo + hi) / 2), num(hi)};
  } else {
    p.bar = render::ColorBar{[](double) { return render::sequential_map(0.5); }, "r", "",
                             num(lo) + " (uniform)", ""};
  }
  return p;
}

Picture msc_picture(const Surface& s, const Complex& k, const Context& c) {
  if (static_cast<Eigen::Index>(k.sector_cell.size()) != 6 * s.F.rows())
    throw InvalidInput("msc state: sector_cell has " + std::to_string(k.sector_cell.size()) +
                       " entries, expected 6 per prep face (" + std::to_string(6 * s.F.rows()) +
                       ")");
  const std::vector<int> color = cell_colors(s.F, k.sector_cell, k.n_cells);
  Picture p{{}, header(c, "Morse-Smale complex cells"), {}};
  // Smooth shading of the sectors from the prep mesh's crease-aware corner normals.
  const auto corner = corner_normals(s);
  for (Eigen::Index t = 0; t < s.F.rows(); ++t) {
    const auto& n = corner[t];
    const Vector3d bary = (n[0].normalized() + n[1].normalized() + n[2].normalized()) / 3;
    for (int q = 0; q < 6; ++q) {
      const int cell = k.sector_cell[6 * t + q];
      const Rgb col =
          cell >= 0 && cell < k.n_cells ? render::pastel(color[cell]) : rgb8(120, 120, 120);
      const auto tri = sector(s, t, q / 2, q % 2);
      const int e = q / 2, j = q % 2;
      const Vector3d mid = (n[e].normalized() + n[(e + 1) % 3].normalized()) / 2;
      const Vector3d end = n[(e + j) % 3].normalized();
      p.scene.add_flat_triangle(tri[0], tri[1], tri[2], col);
      p.scene.corner_normals.push_back(j == 0 ? std::array<Vector3d, 3>{end, mid, bary}
                                              : std::array<Vector3d, 3>{mid, end, bary});
    }
  }
  add_complex(p.scene, s, k, c);
  p.labels.push_back(complex_counts(k));
  finish_labels(p.labels, c);
  return p;
}

Picture quad_picture(const DisplayMesh& m, const Context& c) {
  Picture p{{}, header(c, "quad mesh"), {}};
  for (const auto& f : m.faces) {
    Vector3d n = Vector3d::Zero();  // Newell's normal of the polygon
    for (std::size_t i = 0; i < f.size(); ++i)
      n += Vector3d(m.V.row(f[i]).transpose())
               .cross(Vector3d(m.V.row(f[(i + 1) % f.size()]).transpose()));
    for (std::size_t i = 1; i + 1 < f.size(); ++i)
      p.scene.add_flat_triangle(m.V.row(f[0]).transpose(), m.V.row(f[i]).transpose(),
                                m.V.row(f[i + 1]).transpose(), kQuadFace, n);
  }
  const auto edges = unique_edges(m);
  std::vector<double> len;
  for (const auto& e : edges) len.push_back((m.V.row(e[0]) - m.V.row(e[1])).norm());
  std::sort(len.begin(), len.end());
  const double edge_px = len.empty() ? 0 : len[len.size() / 2] * pixels_per_unit(m.V, c);
  const double w = std::clamp(0.1 * edge_px, 0.5, line_width(c));
  std::set<std::array<int, 2>> curve;
  for (const auto& e : m.curve_edges) curve.insert({std::min(e[0], e[1]), std::max(e[0], e[1])});
  for (const auto& e : edges)
    if (!curve.count(e))
      p.scene.lines.push_back(
          {{m.V.row(e[0]).transpose(), m.V.row(e[1]).transpose()}, kQuadEdge, w});
  for (const auto& e : curve)
    p.scene.lines.push_back(
        {{m.V.row(e[0]).transpose(), m.V.row(e[1]).transpose()}, kQuadCurve, 1.6 * line_width(c)});
  const Irregular irr = irregular_vertices(m);
  const double diameter = std::clamp(0.35 * edge_px, 4.0, 0.012 * std::min(c.width, c.height) + 2);
  for (int v : irr.deficit) p.scene.markers.push_back({m.V.row(v).transpose(), kDeficit, diameter});
  for (int v : irr.excess) p.scene.markers.push_back({m.V.row(v).transpose(), kExcess, diameter});
  p.labels.push_back(count(static_cast<Eigen::Index>(m.faces.size()), "quads, ") +
                     count(m.V.rows(), "vertices, ") +
                     count(static_cast<Eigen::Index>(m.curve_edges.size()), "curve edges (red)"));
  p.labels.push_back(
      "irregular: " + count(static_cast<Eigen::Index>(irr.deficit.size()), "valence 3 (blue), ") +
      count(static_cast<Eigen::Index>(irr.excess.size()), "valence 5+ (orange)"));
  finish_labels(p.labels, c);
  return p;
}

std::vector<int> cell_colors(const Eigen::MatrixXi& F, const std::vector<int>& sector_cell,
                             int n_cells) {
  std::vector<std::set<int>> touching(n_cells);
  auto link = [&](int a, int b) {
    if (a != b && a >= 0 && b >= 0 && a < n_cells && b < n_cells)
      touching[a].insert(b), touching[b].insert(a);
  };
  std::vector<std::set<int>> at_vertex(F.size() ? F.maxCoeff() + 1 : 0);
  for (Eigen::Index t = 0; t < F.rows(); ++t)
    for (int q = 0; q < 6; ++q) {
      link(sector_cell[6 * t + q], sector_cell[6 * t + (q + 1) % 6]);
      const int cell = sector_cell[6 * t + q];
      if (cell >= 0) at_vertex[F(t, (q / 2 + q % 2) % 3)].insert(cell);
    }
  for (const auto& cells : at_vertex)
    for (int a : cells)
      for (int b : cells) link(a, b);
  std::vector<int> color(n_cells, -1);
  for (int cell = 0; cell < n_cells; ++cell) {
    int uses[render::kPastelCount] = {};
    for (int other : touching[cell])
      if (color[other] >= 0) ++uses[color[other]];
    color[cell] = static_cast<int>(std::min_element(uses, uses + render::kPastelCount) - uses);
  }
  return color;
}

}  // namespace specquad::render_app
