#include "number_text.hpp"

#include <charconv>

namespace specquad::quadmesh::detail {

std::string g17(double v) {
  char buf[64];
  const auto result = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::general, 17);
  return std::string(buf, result.ptr);
}

}  // namespace specquad::quadmesh::detail
