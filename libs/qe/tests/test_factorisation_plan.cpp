// QeOptions::before_factorisation: told about every numeric factorisation before it starts, with
// the flops of its symbolic analysis; listening changes nothing in the result.

#include <catch2/catch.hpp>

#include <cstring>
#include <vector>

#include "model_problems.hpp"
#include "specquad/qe/quasi_eigenfunction.hpp"

using namespace specquad::qe;
using namespace specquad::qe::test;

namespace {

/// Solves `p` with `o`, once without and once with a listener; checks the two f are the same
/// bits and returns the plans the listener was given.
std::vector<FactorisationPlan> plans_of(const QeProblem& p, QeOptions o) {
  const QeResult quiet = solve_quasi_eigenfunction(p, o);
  std::vector<FactorisationPlan> plans;
  o.before_factorisation = [&](const FactorisationPlan& plan) { plans.push_back(plan); };
  const QeResult heard = solve_quasi_eigenfunction(p, o);
  REQUIRE(quiet.f.size() == heard.f.size());
  CHECK(std::memcmp(quiet.f.data(), heard.f.data(), sizeof(double) * quiet.f.size()) == 0);
  return plans;
}

QeProblem closed_surface() {
  auto [W, area] = cot_laplacian(icosphere(3, 0.1));
  QeProblem p;
  p.W = W;
  p.mass = area;
  p.L = area.cwiseInverse().asDiagonal() * W;
  p.B.resize(0, W.cols());
  p.lambda = -6.3;
  return p;
}

}  // namespace

TEST_CASE("al-cholmod announces its supernodal factorisation of K", "[qe][progress]") {
  const QeProblem p = random_problem(20, 60, -80.0, 9);
  QeOptions o;
  o.solver = Solver::AugmentedCholmod;
  const std::vector<FactorisationPlan> plans = plans_of(p, o);
  REQUIRE(plans.size() == 1);
  CHECK(plans[0].kernel == FactorisationPlan::Kernel::CholmodSupernodal);
  CHECK(plans[0].matrix.rfind("K = H + rho B^T B", 0) == 0);
  CHECK(plans[0].rows == p.L.rows());
  CHECK(plans[0].flops > 0.0);
  CHECK(plans[0].estimated_seconds() == Approx(plans[0].flops / 14e9));
  CHECK(plans[0].kernel_name() == "CHOLMOD supernodal Cholesky");
}

TEST_CASE("kkt-umfpack announces its LU of the KKT matrix", "[qe][progress]") {
  const QeProblem p = random_problem(20, 60, -80.0, 9);
  QeOptions o;
  o.solver = Solver::KktUmfpack;
  const std::vector<FactorisationPlan> plans = plans_of(p, o);
  REQUIRE(plans.size() == 1);
  CHECK(plans[0].kernel == FactorisationPlan::Kernel::UmfpackLu);
  CHECK(plans[0].rows == p.L.rows() + p.B.rows());
  CHECK(plans[0].flops > 0.0);
  CHECK(plans[0].kernel_name() == "UMFPACK LU");
}

TEST_CASE("the eigen mode announces its simplicial LDL^T of A - sigma M", "[qe][progress]") {
  const QeProblem p = closed_surface();
  const std::vector<FactorisationPlan> plans = plans_of(p, QeOptions{});
  REQUIRE(plans.size() >= 1);
  CHECK(plans[0].kernel == FactorisationPlan::Kernel::CholmodSimplicial);
  CHECK(plans[0].rows == p.W.rows());
  CHECK(plans[0].flops > 0.0);
  CHECK(plans[0].estimated_seconds() == Approx(plans[0].flops / 1.7e9));
}

TEST_CASE("a plan's summary: matrix, size, kernel, flops and the estimate", "[qe][progress]") {
  FactorisationPlan plan{"K = H + rho B^T B (rho 1e+05)",
                         FactorisationPlan::Kernel::CholmodSupernodal, 139340, 16.79e9};
  CHECK(plan.summary() ==
        "K = H + rho B^T B (rho 1e+05), 139340 x 139340, by CHOLMOD supernodal Cholesky: 17 "
        "GFlop, about 1.2 s");
  plan = {"the KKT matrix [H B^T; B 0]", FactorisationPlan::Kernel::UmfpackLu, 145836, 1977e9};
  CHECK(plan.summary() ==
        "the KKT matrix [H B^T; B 0], 145836 x 145836, by UMFPACK LU: at most 1977 GFlop, about "
        "2 s");
}
