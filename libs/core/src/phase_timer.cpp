#include "specquad/core/phase_timer.hpp"

#include <cstdio>

#include "specquad/core/log.hpp"

namespace specquad {

void PhaseTimer::start(const std::string& phase) {
  stop();
  running_ = phase;
  started_ = Clock::now();
}

void PhaseTimer::stop() {
  if (running_.empty()) return;
  const double s = std::chrono::duration<double>(Clock::now() - started_).count();
  bool found = false;
  for (auto& [name, total] : phases_) {
    if (name == running_) {
      total += s;
      found = true;
    }
  }
  if (!found) phases_.emplace_back(running_, s);
  char buf[64];
  std::snprintf(buf, sizeof buf, " %.3g s", s);
  log_info(stage_.empty() ? running_ + buf : stage_ + ": " + running_ + buf);
  running_.clear();
}

double PhaseTimer::total_seconds() const {
  double t = 0;
  for (const auto& p : phases_) t += p.second;
  return t;
}

double PhaseTimer::seconds(const std::string& phase) const {
  for (const auto& p : phases_)
    if (p.first == phase) return p.second;
  return 0.0;
}

}  // namespace specquad
