// Pre-scan of STL files, ASCII or binary (see soup_scan.hpp). CGAL 5.5's STL reader merges
// vertices through a std::map ordered by coordinates, which NaN breaks (the ordering is no longer
// strict-weak: undefined behaviour, in practice NaN vertices merge with unrelated ones), and after
// a failed ASCII parse it re-reads any file as binary, turning a 4-vertex ASCII facet into garbage
// coordinates. This scan decides the flavour the way CGAL does and checks it fully.

#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <optional>
#include <string>
#include <vector>

#include "soup_scan.hpp"
#include "text_scan.hpp"

namespace specquad::mesh::detail {

namespace {

constexpr std::size_t kBinaryHeader = 84;    // 80-byte comment + uint32 triangle count
constexpr std::size_t kBinaryTriangle = 50;  // normal, 3 vertices (12 floats), uint16 attribute

/// CGAL's test: after leading whitespace, "solid" followed by ' ', '\n' or '\r'.
bool starts_like_ascii(std::string_view text) {
  std::size_t i = 0;
  while (i < text.size() && std::isspace(static_cast<unsigned char>(text[i]))) ++i;
  if (text.substr(i, 5) != "solid" || i + 5 >= text.size()) return false;
  const char c = text[i + 5];
  return c == ' ' || c == '\n' || c == '\r';
}

/// Number of triangles of an ASCII STL, or the first problem ("<line>: what").
struct AsciiResult {
  std::size_t triangles = 0;
  std::size_t error_line = 0;
  std::string error;
};

AsciiResult scan_ascii(std::string_view text) {
  AsciiResult r;
  LineReader lines(text);
  std::string_view line;
  std::vector<std::string_view> tok;
  bool in_solid = false, in_facet = false, solid_seen = false;
  int vertices = 0;
  auto fail = [&](const std::string& what) {
    r.error_line = lines.line_number();
    r.error = what;
    return r;
  };
  while (lines.next(line)) {
    split_tokens(line, tok);
    if (tok.empty()) continue;
    const std::string_view s = tok[0];
    const auto facet = [&r] { return "facet " + std::to_string(r.triangles); };
    if (s == "solid") {
      if (in_solid) return fail("'solid' inside a solid (missing 'endsolid')");
      in_solid = true;
    } else if (s == "endsolid") {
      if (in_facet) return fail(facet() + ": 'endsolid' before 'endfacet'");
      in_solid = false;
      solid_seen = true;
    } else if (s == "facet") {
      if (in_facet) return fail(facet() + ": 'facet' before 'endfacet'");
      in_facet = true;
      vertices = 0;
    } else if (s == "vertex") {
      if (!in_facet) return fail("'vertex' outside a facet");
      if (++vertices > 3)
        return fail(facet() + " has more than 3 vertices (only triangles are supported)");
      if (tok.size() < 4) return fail(facet() + ": expected 3 coordinates after 'vertex'");
      for (std::size_t k = 1; k <= 3; ++k) {
        double x = 0;
        const NumberParse p = parse_double(tok[k], x);
        if (p == NumberParse::NonFinite)
          return fail(facet() + " has a non-finite coordinate (" + std::string(tok[k]) + ")");
        if (p != NumberParse::Ok)
          return fail(facet() + ": expected 3 coordinates after 'vertex', got " + quoted(tok[k]));
      }
    } else if (s == "endfacet") {
      if (!in_facet) return fail("'endfacet' without 'facet'");
      if (vertices != 3)
        return fail(facet() + " has " + std::to_string(vertices) + " vertices (expected 3)");
      in_facet = false;
      ++r.triangles;
    } else if (s != "outer" && s != "endloop") {
      return fail("unexpected " + quoted(s) + " in an ASCII STL");
    }
  }
  if (in_facet || in_solid) return fail("the file ends before 'endfacet' / 'endsolid'");
  if (!solid_seen) return fail("no 'solid' ... 'endsolid' block");
  return r;
}

/// The triangle count if the size fits a binary STL, else nothing.
std::optional<std::size_t> binary_triangles(std::string_view text) {
  if (text.size() < kBinaryHeader) return std::nullopt;
  std::uint32_t n = 0;
  for (int b = 0; b < 4; ++b)
    n |= std::uint32_t{static_cast<unsigned char>(text[80 + b])} << (8 * b);
  if (kBinaryHeader + std::uint64_t{n} * kBinaryTriangle > text.size()) return std::nullopt;
  return n;
}

void check_binary_coordinates(std::string_view text, std::size_t n, const std::string& file) {
  for (std::size_t t = 0; t < n; ++t)
    for (int k = 0; k < 9; ++k) {
      const std::size_t at = kBinaryHeader + t * kBinaryTriangle + 12 + 4 * k;
      std::uint32_t bits = 0;
      for (int b = 0; b < 4; ++b)
        bits |= std::uint32_t{static_cast<unsigned char>(text[at + b])} << (8 * b);
      float x = 0;
      std::memcpy(&x, &bits, sizeof x);
      if (!std::isfinite(x))
        fail_in_file(file, "facet " + std::to_string(t) + " has a non-finite coordinate (" +
                               (std::isnan(x) ? "nan"
                                : x > 0       ? "inf"
                                              : "-inf") +
                               ")");
    }
}

}  // namespace

StlCounts scan_stl(std::string_view text, const std::string& file) {
  const bool ascii_start = starts_like_ascii(text);
  std::optional<AsciiResult> ascii;
  if (ascii_start) {
    ascii = scan_ascii(text);
    if (ascii->error.empty()) return {false, ascii->triangles};
  }
  if (const std::optional<std::size_t> n = binary_triangles(text)) {
    check_binary_coordinates(text, *n, file);
    return {true, *n};
  }
  if (ascii) fail_at_line(file, ascii->error_line, ascii->error);
  fail_in_file(file, "neither ASCII STL (it does not start with 'solid') nor binary STL (" +
                         std::to_string(text.size()) +
                         " bytes do not hold the 84-byte header and 50 bytes per triangle)");
}

}  // namespace specquad::mesh::detail
