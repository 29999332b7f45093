#pragma once
// Wall-clock timing of a stage's phases, printed as they finish and written to the manifest.

#include <chrono>
#include <string>
#include <utility>
#include <vector>

namespace specquad {

/// Records the wall-clock duration of named phases, in seconds, in the order they ran.
/// Each finished phase is logged as "<stage>: <phase> 0.12 s" (see log.hpp).
class PhaseTimer {
 public:
  explicit PhaseTimer(std::string stage = {}) : stage_(std::move(stage)) {}

  /// Starts a phase; a phase still running is stopped first.
  void start(const std::string& phase);
  /// Stops the running phase (no-op if none) and logs its duration.
  void stop();
  /// Phases finished so far: (name, seconds). A name used twice accumulates.
  const std::vector<std::pair<std::string, double>>& phases() const { return phases_; }
  /// Sum of all finished phases, in seconds.
  double total_seconds() const;
  /// Seconds recorded for one phase (0 if it never ran).
  double seconds(const std::string& phase) const;

 private:
  using Clock = std::chrono::steady_clock;
  std::string stage_;
  std::string running_;
  Clock::time_point started_{};
  std::vector<std::pair<std::string, double>> phases_;
};

/// RAII phase: starts on construction, stops on destruction.
class ScopedPhase {
 public:
  ScopedPhase(PhaseTimer& timer, const std::string& phase) : timer_(timer) { timer_.start(phase); }
  ~ScopedPhase() { timer_.stop(); }
  ScopedPhase(const ScopedPhase&) = delete;
  ScopedPhase& operator=(const ScopedPhase&) = delete;

 private:
  PhaseTimer& timer_;
};

}  // namespace specquad
