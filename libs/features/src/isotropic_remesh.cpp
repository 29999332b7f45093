// The only translation unit of specquad_features that includes CGAL (its remeshing headers are
// heavy; keep them here).
#include "specquad/features/isotropic_remesh.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/remesh.h>
#include <CGAL/Surface_mesh.h>

#include "specquad/core/errors.hpp"
#include "specquad/mesh/edge_topology.hpp"
#include "specquad/spatial/closest_point.hpp"

namespace specquad::features {
namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_3;
using Mesh = CGAL::Surface_mesh<Point>;
using VertexIndex = Mesh::Vertex_index;
using EdgeIndex = Mesh::Edge_index;

/// The vertices remeshing must not touch: the corners, and every curve vertex whose curve
/// degree is not 2 (ends and junctions; build_feature_graph makes those corners too).
std::vector<char> fixed_vertices(Eigen::Index n_vertices, const FeatureGraph& features) {
  std::vector<int> degree(static_cast<std::size_t>(n_vertices), 0);
  for (Eigen::Index e = 0; e < features.curve_edges.rows(); ++e)
    for (int k = 0; k < 2; ++k) ++degree[features.curve_edges(e, k)];
  std::vector<char> fixed(static_cast<std::size_t>(n_vertices), 0);
  for (std::size_t v = 0; v < degree.size(); ++v) fixed[v] = degree[v] != 0 && degree[v] != 2;
  for (int c : features.corners) fixed[c] = 1;
  return fixed;
}

Mesh surface_mesh(const Eigen::MatrixXd& V, const Eigen::MatrixXi& F) {
  Mesh mesh;
  std::vector<VertexIndex> vertex(static_cast<std::size_t>(V.rows()));
  for (Eigen::Index v = 0; v < V.rows(); ++v)
    vertex[v] = mesh.add_vertex(Point(V(v, 0), V(v, 1), V(v, 2)));
  for (Eigen::Index f = 0; f < F.rows(); ++f)
    if (mesh.add_face(vertex[F(f, 0)], vertex[F(f, 1)], vertex[F(f, 2)]) == Mesh::null_face())
      throw SolverError("remeshing: face " + std::to_string(f) +
                        " does not fit a manifold surface mesh (the cleaned mesh should)");
  return mesh;
}

std::string too_many_vertices(double estimate, std::int64_t max_vertices, double length) {
  std::ostringstream s;
  s << "remeshing at edge length " << length << " would need about " << std::llround(estimate)
    << " vertices, more than --max-vertices " << max_vertices
    << "; lower |lambda| or --target-quads, or use --refine bisect";
  return s.str();
}

}  // namespace

double sliver_area_fraction(const Eigen::MatrixXd& V, const Eigen::MatrixXi& F,
                            double min_angle_deg) {
  const Eigen::VectorXd area = mesh::face_areas(V, F);
  const double total = area.sum();
  const Eigen::VectorXd angle = mesh::smallest_angles_deg(V, F);
  double sliver = 0.0;
  for (Eigen::Index f = 0; f < F.rows(); ++f)
    if (angle(f) < min_angle_deg) sliver += area(f);
  return total > 0.0 ? sliver / total : 0.0;
}

RemeshResult remesh_isotropic(const Eigen::MatrixXd& V, const Eigen::MatrixXi& F,
                              const Eigen::VectorXd& r, const FeatureGraph& features,
                              const RemeshOptions& options) {
  const double length = options.target_edge_length;
  if (!(length > 0.0 && std::isfinite(length)))
    throw InvalidInput("remeshing: target edge length must be positive");
  const double area = mesh::face_areas(V, F).sum();
  // An equilateral mesh of edge `length` has about two triangles per vertex.
  const double estimate = area / (std::sqrt(3.0) / 4.0 * length * length) / 2.0;
  if (estimate > static_cast<double>(options.max_vertices))
    throw InvalidInput(too_many_vertices(estimate, options.max_vertices, length));

  Mesh mesh = surface_mesh(V, F);
  auto old_index = mesh.add_property_map<VertexIndex, int>("v:old", -1).first;
  auto vertex_fixed = mesh.add_property_map<VertexIndex, bool>("v:fixed", false).first;
  auto edge_on_curve = mesh.add_property_map<EdgeIndex, bool>("e:curve", false).first;
  const std::vector<char> fixed = fixed_vertices(V.rows(), features);
  for (Eigen::Index v = 0; v < V.rows(); ++v) {
    old_index[VertexIndex(static_cast<Mesh::size_type>(v))] = static_cast<int>(v);
    vertex_fixed[VertexIndex(static_cast<Mesh::size_type>(v))] = fixed[v] != 0;
  }
  for (Eigen::Index e = 0; e < features.curve_edges.rows(); ++e) {
    const auto h =
        mesh.halfedge(VertexIndex(static_cast<Mesh::size_type>(features.curve_edges(e, 0))),
                      VertexIndex(static_cast<Mesh::size_type>(features.curve_edges(e, 1))));
    if (h == Mesh::null_halfedge())
      throw InvalidInput("remeshing: curve edge " + std::to_string(e) + " is not a mesh edge");
    edge_on_curve[mesh.edge(h)] = true;
  }

  namespace PMP = CGAL::Polygon_mesh_processing;
  PMP::isotropic_remeshing(faces(mesh), length, mesh,
                           CGAL::parameters::number_of_iterations(
                               static_cast<unsigned int>(std::max(1, options.iterations)))
                               .edge_is_constrained_map(edge_on_curve)
                               .vertex_is_constrained_map(vertex_fixed)
                               .protect_constraints(false)
                               .collapse_constraints(true)
                               .relax_constraints(false)
                               .number_of_relaxation_steps(1));
  mesh.collect_garbage();

  RemeshResult out;
  const Eigen::Index n = static_cast<Eigen::Index>(mesh.number_of_vertices());
  out.V.resize(n, 3);
  out.r.resize(n);
  out.old_vertex.resize(n);
  const spatial::TriangleQuery surface(V, F);
  for (VertexIndex v : mesh.vertices()) {
    const Eigen::Index i = static_cast<Eigen::Index>(v.idx());
    const Point& p = mesh.point(v);
    out.V.row(i) << p.x(), p.y(), p.z();
    out.old_vertex(i) = old_index[v];
    if (old_index[v] >= 0) {
      out.r(i) = r(old_index[v]);
      continue;
    }
    const spatial::SurfaceHit hit = surface.closest(out.V.row(i).transpose());
    out.r(i) = 0.0;
    for (int k = 0; k < 3; ++k) out.r(i) += hit.bary(k) * r(F(hit.face, k));
  }
  out.F.resize(static_cast<Eigen::Index>(mesh.number_of_faces()), 3);
  for (auto f : mesh.faces()) {
    int k = 0;
    for (VertexIndex v : vertices_around_face(mesh.halfedge(f), mesh))
      out.F(static_cast<Eigen::Index>(f.idx()), k++) = static_cast<int>(v.idx());
  }

  std::vector<std::array<int, 3>> curve;  // a, b, kind
  for (EdgeIndex e : mesh.edges()) {
    if (!edge_on_curve[e] && !mesh.is_border(e)) continue;
    int a = static_cast<int>(mesh.vertex(e, 0).idx()),
        b = static_cast<int>(mesh.vertex(e, 1).idx());
    if (a > b) std::swap(a, b);
    const CurveKind kind = mesh.is_border(e) ? CurveKind::Boundary : CurveKind::Feature;
    curve.push_back({a, b, static_cast<int>(kind)});
  }
  std::sort(curve.begin(), curve.end());
  out.curve_edges.resize(static_cast<Eigen::Index>(curve.size()), 2);
  for (std::size_t e = 0; e < curve.size(); ++e) {
    out.curve_edges.row(static_cast<Eigen::Index>(e)) << curve[e][0], curve[e][1];
    out.edge_kind.push_back(static_cast<CurveKind>(curve[e][2]));
  }
  std::vector<int> new_of_old(static_cast<std::size_t>(V.rows()), -1);
  for (Eigen::Index i = 0; i < n; ++i)
    if (out.old_vertex(i) >= 0) new_of_old[out.old_vertex(i)] = static_cast<int>(i);
  for (int c : features.corners)
    if (new_of_old[c] >= 0) out.corners.push_back(new_of_old[c]);
  std::sort(out.corners.begin(), out.corners.end());
  return out;
}

}  // namespace specquad::features
