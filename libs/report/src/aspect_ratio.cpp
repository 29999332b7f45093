#include <algorithm>
#include <limits>

#include "specquad/report/element_shape.hpp"

namespace specquad::report {

double aspect_ratio(const QuadCorners& p) {
  double lo = std::numeric_limits<double>::infinity(), hi = 0;
  for (int i = 0; i < 4; ++i) {
    const double len = (p[(i + 1) % 4] - p[i]).norm();
    lo = std::min(lo, len);
    hi = std::max(hi, len);
  }
  return lo > 0 ? hi / lo : std::numeric_limits<double>::infinity();
}

}  // namespace specquad::report
