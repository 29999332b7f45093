#include <catch2/catch.hpp>

#include "specquad/core/progress.hpp"

TEST_CASE("a progress line gives the step, the time per step and what is left", "[core]") {
  const specquad::ProgressMeter p("enhance-vibration", "iteration", 10);
  CHECK(p.line(3, "E 0.41", 0.75) ==
        "enhance-vibration: iteration 3/10, E 0.41, 0.25 s per iteration, about 1.8 s left");
  CHECK(p.line(10, "", 2.5) == "enhance-vibration: iteration 10/10, 0.25 s per iteration");
  CHECK(p.line(0, "", 0.0) == "enhance-vibration: iteration 0/10");
}
