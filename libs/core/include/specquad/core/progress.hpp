#pragma once
// Progress of a counted loop (Gauss-Newton iterations, ...): one line per step with the time a
// step takes and an estimate of what is left, e.g.
//   enhance-vibration: iteration 3/10, E 0.412, 0.24 s per iteration, about 1.7 s left

#include <chrono>
#include <string>

namespace specquad {

class ProgressMeter {
 public:
  /// `prefix` names the stage ("enhance-vibration"), `unit` the step ("iteration"), `total` the
  /// number of steps planned.
  ProgressMeter(std::string prefix, std::string unit, int total);
  /// Reports step `done` (1-based) with an optional detail ("E 0.412"); shown unless --quiet.
  void step(int done, const std::string& detail = "");
  /// The line step() would print, at `elapsed_seconds` since construction (for tests).
  std::string line(int done, const std::string& detail, double elapsed_seconds) const;

 private:
  std::string prefix_, unit_;
  int total_;
  std::chrono::steady_clock::time_point start_;
};

}  // namespace specquad
