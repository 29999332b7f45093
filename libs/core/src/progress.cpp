#include "specquad/core/progress.hpp"

#include <cstdio>

#include "specquad/core/log.hpp"

namespace specquad {
namespace {

std::string seconds(double s) {
  char buf[32];
  std::snprintf(buf, sizeof buf, s < 10 ? "%.2g s" : "%.0f s", s);
  return buf;
}

}  // namespace

ProgressMeter::ProgressMeter(std::string prefix, std::string unit, int total)
    : prefix_(std::move(prefix)),
      unit_(std::move(unit)),
      total_(total),
      start_(std::chrono::steady_clock::now()) {}

std::string ProgressMeter::line(int done, const std::string& detail, double elapsed) const {
  std::string s =
      prefix_ + ": " + unit_ + " " + std::to_string(done) + "/" + std::to_string(total_);
  if (!detail.empty()) s += ", " + detail;
  if (done > 0) {
    const double each = elapsed / done;
    s += ", " + seconds(each) + " per " + unit_;
    if (done < total_) s += ", about " + seconds(each * (total_ - done)) + " left";
  }
  return s;
}

void ProgressMeter::step(int done, const std::string& detail) {
  const double elapsed =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  log_info(line(done, detail, elapsed));
}

}  // namespace specquad
