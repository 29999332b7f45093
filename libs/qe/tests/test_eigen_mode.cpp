// The eigen mode (no constraints) against a dense generalised eigensolver, on a jittered
// icosphere whose cot Laplacian approximates the sphere's: eigenvalues -l(l+1), multiplicity 2l+1.

#include <catch2/catch.hpp>

#include <Eigen/Dense>

#include "model_problems.hpp"
#include "specquad/qe/quasi_eigenfunction.hpp"

#ifdef SPECQUAD_QE_TEST_WITH_OPERATORS
#include "specquad/operators/cotangent_laplacian.hpp"
#endif

using namespace specquad::qe;
using namespace specquad::qe::test;

namespace {

struct SphereProblem {
  QeProblem problem;
  Eigen::VectorXd mu;       ///< dense generalised eigenvalues of W f = mu M f, descending (0 first)
  Eigen::MatrixXd vectors;  ///< M-orthonormal eigenvectors, same order
};

SphereProblem dense_problem(const TriangleMesh& mesh) {
  SphereProblem out;
  auto [W, area] = cot_laplacian(mesh);
  out.problem.W = W;
  out.problem.mass = area;
  out.problem.L = area.cwiseInverse().asDiagonal() * W;
  out.problem.B.resize(0, W.cols());
  Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> dense(
      -Eigen::MatrixXd(W), Eigen::MatrixXd(area.asDiagonal()));
  out.mu = -dense.eigenvalues();  // ascending -mu = descending mu
  out.vectors = dense.eigenvectors();
  return out;
}

/// The unit sphere: 642 vertices, jittered (the eigenvalues of a cluster differ by ~1e-4).
const SphereProblem& sphere() {
  static const SphereProblem s = dense_problem(icosphere(3, 0.1));
  return s;
}

/// An ellipsoid (axes 1.4, 1, 0.7): well separated eigenvalues, unique eigenvectors.
const SphereProblem& ellipsoid() {
  static const SphereProblem s = [] {
    TriangleMesh mesh = icosphere(3, 0.1);
    mesh.V = mesh.V * Eigen::Vector3d(1.4, 1.0, 0.7).asDiagonal();
    return dense_problem(mesh);
  }();
  return s;
}

Eigen::Index nearest(const Eigen::VectorXd& mu, double lambda) {
  Eigen::Index k;
  (mu.array() - lambda).abs().minCoeff(&k);
  return k;
}

}  // namespace

TEST_CASE("the icosphere's dense spectrum clusters at -l(l+1), 2l+1 each", "[qe][eigen]") {
  const SphereProblem& s = sphere();
  CHECK(std::abs(s.mu[0]) < 1e-9);
  for (int l = 1; l <= 4; ++l) {
    const double exact = -l * (l + 1.0);
    for (int k = l * l; k < (l + 1) * (l + 1); ++k) {
      INFO("l " << l << " k " << k << " mu " << s.mu[k]);
      CHECK(std::abs(s.mu[k] - exact) < 0.03 * std::abs(exact));
    }
    // The next cluster starts clearly below.
    CHECK(s.mu[(l + 1) * (l + 1)] < exact - 0.5 * (2 * l + 2));
  }
}

/// Checks the normalisation, W f = mu M f, and the energy of an eigen-mode result.
void check_eigenpair(const QeProblem& p, const QeResult& r) {
  const Eigen::VectorXd& m = p.mass;
  CHECK(r.mode == Mode::Eigen);
  CHECK(r.f.dot(m.cwiseProduct(r.f)) == Approx(1.0).epsilon(1e-12));
  Eigen::Index largest;
  r.f.cwiseAbs().maxCoeff(&largest);
  CHECK(r.f[largest] > 0.0);
  // A combination of a cluster's eigenvectors (eigenvalues within 0.5%) is an eigenvector to
  // within the cluster's spread.
  CHECK(r.n_cluster >= 1);
  const double spread = r.n_cluster > 1 ? 0.01 : 1e-8;
  CHECK((p.W * r.f - r.eigenvalue * m.cwiseProduct(r.f)).norm() <= spread * (p.W * r.f).norm());
  const double energy = (r.eigenvalue - p.lambda) * (r.eigenvalue - p.lambda) * r.f.squaredNorm();
  CHECK(r.energy == Approx(energy).epsilon(r.n_cluster > 1 ? 0.05 : 1e-6));
  CHECK(r.constraint_residual_max == 0.0);
  CHECK(r.factor_nnz >= p.W.rows());
}

TEST_CASE("eigen mode on the sphere: the eigenvalue nearest lambda, f in its cluster",
          "[qe][eigen]") {
  const SphereProblem& s = sphere();
  const double lambda = GENERATE(-5.0, -6.3, -13.0, -19.0);
  QeProblem p = s.problem;
  p.lambda = lambda;
  const QeResult r = solve_quasi_eigenfunction(p, QeOptions{});  // auto: B has no rows
  const Eigen::Index k = nearest(s.mu, lambda);
  INFO("lambda " << lambda << " nearest dense mu " << s.mu[k] << " got " << r.eigenvalue);
  CHECK(std::abs(r.eigenvalue - s.mu[k]) <= 1e-8 * std::abs(s.mu[k]));
  check_eigenpair(p, r);
  // f lies in the span of the cluster's eigenvectors (M-orthonormal): nothing outside.
  Eigen::VectorXd outside = r.f;
  for (Eigen::Index j = 0; j < s.mu.size(); ++j)
    if (std::abs(s.mu[j] - s.mu[k]) < 0.1 * std::abs(s.mu[k]))
      outside -= s.vectors.col(j).dot(p.mass.cwiseProduct(r.f)) * s.vectors.col(j);
  CHECK(std::sqrt(outside.dot(p.mass.cwiseProduct(outside))) < 1e-8);
  // Within a cluster f is a combination, not the one vector Lanczos returned first (the mesh's
  // choice, often the most symmetric): at least two of the dense eigenvectors take part.
  if (r.n_cluster > 1) {
    int taking_part = 0;
    for (Eigen::Index j = 0; j < s.mu.size(); ++j)
      if (std::abs(s.mu[j] - s.mu[k]) < 0.1 * std::abs(s.mu[k]))
        taking_part += std::abs(s.vectors.col(j).dot(p.mass.cwiseProduct(r.f))) > 0.1;
    CHECK(taking_part >= 2);
  }
}

TEST_CASE("eigen mode on an ellipsoid: the eigenvector of the dense solver", "[qe][eigen]") {
  const SphereProblem& s = ellipsoid();
  const double lambda = GENERATE(-4.0, -9.0, -15.0);
  QeProblem p = s.problem;
  p.lambda = lambda;
  const QeResult r = solve_quasi_eigenfunction(p, QeOptions{});
  const Eigen::Index k = nearest(s.mu, lambda);
  const double gap = std::min(std::abs(s.mu[k] - s.mu[k - 1]), std::abs(s.mu[k] - s.mu[k + 1]));
  INFO("lambda " << lambda << " nearest dense mu " << s.mu[k] << " gap " << gap << " got "
                 << r.eigenvalue);
  REQUIRE(gap > 0.01);
  CHECK(std::abs(r.eigenvalue - s.mu[k]) <= 1e-8 * std::abs(s.mu[k]));
  check_eigenpair(p, r);
  Eigen::VectorXd expected = s.vectors.col(k);
  Eigen::Index largest;
  r.f.cwiseAbs().maxCoeff(&largest);
  if (expected[largest] < 0) expected = -expected;
  CHECK((r.f - expected).cwiseAbs().maxCoeff() <= 1e-6 * expected.cwiseAbs().maxCoeff());
}

TEST_CASE("eigen mode is deterministic", "[qe][eigen]") {
  QeProblem p = sphere().problem;
  p.lambda = -6.3;
  const QeResult a = solve_quasi_eigenfunction(p, QeOptions{});
  const QeResult b = solve_quasi_eigenfunction(p, QeOptions{});
  CHECK(std::memcmp(a.f.data(), b.f.data(), sizeof(double) * a.f.size()) == 0);
  CHECK(a.eigenvalue == b.eigenvalue);
}

#ifdef SPECQUAD_QE_TEST_WITH_OPERATORS
TEST_CASE("the tests' cot Laplacian matches operators::cotangent_laplacian", "[qe][eigen]") {
  const TriangleMesh mesh = icosphere(2, 0.1);
  const auto [W, area] = cot_laplacian(mesh);
  const auto cot = specquad::operators::cotangent_laplacian(mesh.V, mesh.F);
  CHECK((Eigen::MatrixXd(cot.W) - Eigen::MatrixXd(W)).norm() <= 1e-12 * Eigen::MatrixXd(W).norm());
  CHECK((cot.vertex_area - area).norm() <= 1e-12 * area.norm());
}
#endif
