#include <cmath>
#include <numbers>

#include <Eigen/Geometry>
#include <catch2/catch.hpp>

#include "load_off.hpp"
#include "specquad/features/delaunay_flips.hpp"
#include "specquad/features/refine.hpp"
#include "specquad/mesh/edge_topology.hpp"

using namespace specquad::features;
using test_support::load_example;

namespace {

/// A convex quadrilateral (0,0), (2,0), (2.2,1), (0.2,1)... split along its long diagonal 0-2;
/// `lift` raises vertex 3 out of the plane.
struct Quad {
  Eigen::MatrixXd V;
  Eigen::MatrixXi F;
  explicit Quad(double lift = 0.0) {
    V.resize(4, 3);
    V << 0, 0, 0, 2, 0, 0, 2.3, 0.5, 0, 0.3, 0.5, lift;
    F.resize(2, 3);
    F << 0, 1, 2, 0, 2, 3;  // diagonal 0-2 (long); angles at 1 and 3 are obtuse
  }
};

bool has_edge(const Eigen::MatrixXi& F, int a, int b) {
  for (int f = 0; f < F.rows(); ++f)
    for (int k = 0; k < 3; ++k)
      if ((F(f, k) == a && F(f, (k + 1) % 3) == b) || (F(f, k) == b && F(f, (k + 1) % 3) == a))
        return true;
  return false;
}

double angle_at(const Eigen::Vector3d& p, const Eigen::Vector3d& q, const Eigen::Vector3d& s) {
  const Eigen::Vector3d u = q - p, v = s - p;
  return std::atan2(u.cross(v).norm(), u.dot(v));
}

}  // namespace

TEST_CASE("a long diagonal between coplanar triangles is flipped, keeping orientation",
          "[features]") {
  Quad q;
  const Eigen::MatrixXi none(0, 2);
  CHECK(flip_flat_edges_to_delaunay(q.V, q.F, none) == 1);
  CHECK(has_edge(q.F, 1, 3));
  CHECK_FALSE(has_edge(q.F, 0, 2));
  for (int f = 0; f < 2; ++f) {
    const Eigen::Vector3d a = q.V.row(q.F(f, 0)), b = q.V.row(q.F(f, 1)), c = q.V.row(q.F(f, 2));
    CHECK((b - a).cross(c - a).z() > 0);
  }
  CHECK(flip_flat_edges_to_delaunay(q.V, q.F, none) == 0);  // nothing left to flip
}

TEST_CASE("creases and curve edges are never flipped", "[features]") {
  Quad folded(0.05);
  const Eigen::MatrixXi none(0, 2);
  CHECK(flip_flat_edges_to_delaunay(folded.V, folded.F, none) == 0);
  Quad flat;
  Eigen::MatrixXi curve(1, 2);
  curve << 2, 0;
  CHECK(flip_flat_edges_to_delaunay(flat.V, flat.F, curve) == 0);
}

TEST_CASE("after refinement every flat interior edge is Delaunay or the shorter diagonal",
          "[features]") {
  const auto m = load_example("square", false);
  const FeatureGraph g = detect_features(m.V, m.F, FeatureOptions{});
  const Eigen::VectorXd r = Eigen::VectorXd::Ones(m.V.rows());
  RefineResult out = refine_for_wavelength(m.V, m.F, r, g, -2200, RefineOptions{});
  CHECK(out.n_flips > 0);
  const int n = static_cast<int>(out.V.rows());
  const auto topo = specquad::mesh::edge_topology(out.F, n);
  int non_delaunay = 0;
  std::vector<int> valence(static_cast<std::size_t>(n), 0);
  for (int e = 0; e < topo.E.rows(); ++e) {
    ++valence[topo.E(e, 0)], ++valence[topo.E(e, 1)];
    const int f = topo.EF(e, 0), h = topo.EF(e, 1);
    if (f < 0 || h < 0) continue;
    const int a = topo.E(e, 0), b = topo.E(e, 1);
    auto third = [&](int face) {
      for (int k = 0; k < 3; ++k)
        if (out.F(face, k) != a && out.F(face, k) != b) return out.F(face, k);
      return -1;
    };
    const Eigen::Vector3d A = out.V.row(a), B = out.V.row(b), Z = out.V.row(third(f)),
                          W = out.V.row(third(h));
    const bool delaunay = angle_at(Z, A, B) + angle_at(W, A, B) <= std::numbers::pi + 1e-9;
    non_delaunay += !delaunay && (Z - W).squaredNorm() < (A - B).squaredNorm();
  }
  CHECK(non_delaunay == 0);
  // Bisection alone leaves valence 4 and 8 in its patterns; the flipped mesh is mostly 6.
  int interior = 0, six = 0, four = 0;
  for (int v = 0; v < n; ++v) {
    const bool on_boundary =
        std::abs(std::abs(out.V(v, 0)) - 1) < 1e-12 || std::abs(std::abs(out.V(v, 1)) - 1) < 1e-12;
    if (on_boundary) continue;
    ++interior;
    six += valence[v] == 6;
    four += valence[v] <= 4;
  }
  INFO("interior vertices " << interior << ", valence 6: " << six << ", valence <= 4: " << four);
  CHECK(six > 0.6 * interior);
  CHECK(four < 0.05 * interior);
  // Idempotent: a second pass finds nothing.
  CHECK(flip_flat_edges_to_delaunay(out.V, out.F, out.curve_edges) == 0);
}
