#include <catch2/catch.hpp>

#include "grid_problem.hpp"
#include "specquad/core/errors.hpp"
#include "specquad/vibration/enhance_vibration.hpp"

using namespace specquad::vibration;
using test_support::grid_problem;

TEST_CASE("zero iterations (--iters 0) pass f through unchanged") {
  const VibrationProblem p = grid_problem(10);
  VibrationOptions o;
  o.iterations = 0;
  const VibrationResult r = enhance_vibration(p, o);
  CHECK(r.iterations == 0);
  REQUIRE(r.history.size() == 1);
  CHECK(r.f.size() == p.f0.size());
  CHECK((r.f.array() == p.f0.array()).all());
  CHECK(r.ratio_before.mean == r.ratio_after.mean);
}

TEST_CASE("the energy never increases and the amplitude term falls") {
  const VibrationProblem p = grid_problem(16);
  VibrationOptions o;
  o.iterations = 8;
  const VibrationResult r = enhance_vibration(p, o);
  REQUIRE(r.history.size() == static_cast<std::size_t>(r.iterations) + 1);
  CHECK(r.iterations >= 3);
  for (std::size_t i = 1; i < r.history.size(); ++i) {
    INFO("iteration " << i);
    CHECK(r.history[i].total <= r.history[i - 1].total);
    CHECK(r.history[i].total == Approx(r.history[i].e_l + r.history[i].e_a + r.history[i].penalty));
  }
  // The start normalisation: e_l = 1 at f0.
  CHECK(r.history.front().e_l == Approx(1.0));
  CHECK(r.history.back().total < 0.9 * r.history.front().total);
  CHECK(r.history.back().e_a < r.history.front().e_a);
  CHECK(r.ratio_after.mean > r.ratio_before.mean);
  // The energy of the returned f, recomputed independently, is the last history entry.
  CHECK(vibration_energy(p, o, r.f).total == Approx(r.history.back().total).epsilon(1e-10));
}

TEST_CASE("omega = 0 and xi > 0 from a feasible QE-like start keeps the energy's start terms") {
  const VibrationProblem p = grid_problem(10);
  VibrationOptions o;
  o.iterations = 3;
  o.omega = 0.0;
  const VibrationResult r = enhance_vibration(p, o);
  CHECK(r.history.front().e_a == 0.0);
  for (std::size_t i = 1; i < r.history.size(); ++i)
    CHECK(r.history[i].total <= r.history[i - 1].total);
}

TEST_CASE("bad sizes and lambda are refused") {
  VibrationProblem p = grid_problem(6);
  p.lambda = 1.0;
  CHECK_THROWS_AS(enhance_vibration(p, {}), specquad::InvalidInput);
  p = grid_problem(6);
  p.constraint_scale.resize(1);
  CHECK_THROWS_AS(enhance_vibration(p, {}), specquad::InvalidInput);
}

TEST_CASE("inexact steps on the last factorisation reach the energy of exact Gauss-Newton") {
  const VibrationProblem p = grid_problem(16);
  VibrationOptions exact;
  exact.iterations = 8;
  exact.step_tolerance = 0.0;
  VibrationOptions inexact = exact;
  inexact.step_tolerance = 0.1;
  const VibrationResult a = enhance_vibration(p, exact);
  const VibrationResult b = enhance_vibration(p, inexact);
  // Exact steps: one factorisation per trial, no CG.
  CHECK(a.factorizations == a.iterations + a.rejected_steps);
  CHECK(a.cg_iterations == 0);
  // Inexact: fewer factorisations, CG instead, and E still never increases.
  CHECK(b.factorizations < a.factorizations);
  CHECK(b.cg_iterations > 0);
  for (std::size_t i = 1; i < b.history.size(); ++i)
    CHECK(b.history[i].total <= b.history[i - 1].total);
  const double drop_exact = a.history.front().total - a.history.back().total;
  const double drop_inexact = b.history.front().total - b.history.back().total;
  CHECK(drop_inexact == Approx(drop_exact).epsilon(0.02));
}
