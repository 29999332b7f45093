// Pre-scan of OBJ files (see soup_scan.hpp). CGAL 5.5's OBJ reader stops reading a face at the
// first index it cannot parse ("f 1 2 abc" silently becomes a 2-vertex face, so does an index
// beyond int, and "f 1\t2\t3" a 1-vertex face), maps index 0 to one past the last vertex and
// accepts an index equal to the vertex count; this scan reports all of those with a line number.

#include <climits>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "soup_scan.hpp"
#include "text_scan.hpp"

namespace specquad::mesh::detail {

namespace {

/// Statements CGAL's OBJ reader accepts and ignores (besides v, vt, vn, f and comments).
bool is_ignored_statement(std::string_view s) {
  static const char* const kIgnored[] = {
      "vp",       "bevel",    "lod",        "ctech",     "c_interp", "usemap",   "usemtl", "stech",
      "d_interp", "mtllib",   "shadow_obj", "trace_obj", "o",        "g",        "s",      "p",
      "cstype",   "deg",      "step",       "bmat",      "con",      "curv",     "curv2",  "surf",
      "parm",     "trim",     "hole",       "scrv",      "sp",       "end",      "surf_1", "q0_1",
      "q1_1",     "curv2d_1", "surf_2",     "q0_2",      "q1_2",     "curv2d_2", "bsp",    "bzp",
      "cdc",      "cdp",      "res"};
  for (const char* k : kIgnored)
    if (s == k) return true;
  return false;
}

class ObjScanner {
 public:
  ObjScanner(std::string_view text, const std::string& file)
      : text_(text), file_(file), lines_(text) {}

  ObjScan run() {
    std::string_view line;
    while (lines_.next(line)) {
      split_tokens(strip_comment(line), tokens_);
      if (tokens_.empty()) continue;
      const std::string_view s = tokens_[0];
      if (s == "v") {
        read_vertex();
      } else if (s == "f") {
        read_face();
      } else if (s == "l") {
        scan_.polyline_offsets.push_back(static_cast<std::size_t>(s.data() - text_.data()));
      } else if (s != "vt" && s != "vn" && !is_ignored_statement(s)) {
        fail("unknown OBJ statement " + quoted(s));
      }
    }
    check_forward_references();
    return scan_;
  }

 private:
  [[noreturn]] void fail(const std::string& what) const {
    fail_at_line(file_, lines_.line_number(), what);
  }

  void read_vertex() {
    if (tokens_.size() < 4)
      fail("vertex " + std::to_string(scan_.counts.vertices) + ": expected 3 coordinates, got " +
           std::to_string(tokens_.size() - 1) + " numbers");
    for (std::size_t k = 1; k <= 3; ++k) {
      double x = 0;
      const NumberParse r = parse_double(tokens_[k], x);
      if (r == NumberParse::NotANumber)
        fail("vertex " + std::to_string(scan_.counts.vertices) + ": expected 3 coordinates, got " +
             quoted(tokens_[k]));
      if (r == NumberParse::NonFinite)
        fail("vertex " + std::to_string(scan_.counts.vertices) + " has a non-finite coordinate (" +
             std::string(tokens_[k]) + ")");
      if (r == NumberParse::Overflow)
        fail("vertex " + std::to_string(scan_.counts.vertices) + ": coordinate " +
             quoted(tokens_[k]) + " is beyond the range of double");
    }
    ++scan_.counts.vertices;
  }

  void read_face() {
    const auto n = static_cast<std::int64_t>(scan_.counts.vertices);
    std::int64_t largest = 0;
    for (std::size_t k = 1; k < tokens_.size(); ++k) {
      const std::string_view token = tokens_[k];
      std::int64_t i = 0;
      if (!parse_int64(token.substr(0, token.find('/')), i))
        fail("face " + std::to_string(scan_.counts.faces) + ": expected a vertex index, got " +
             quoted(token));
      if (i == 0)
        fail("face " + std::to_string(scan_.counts.faces) +
             ": vertex index 0 is invalid (OBJ indices start at 1)");
      if (i > INT_MAX || i < -static_cast<std::int64_t>(INT_MAX))
        fail("face " + std::to_string(scan_.counts.faces) + ": vertex index " + std::to_string(i) +
             " is too large");
      if (i < 0 && n + i < 0)
        fail("face " + std::to_string(scan_.counts.faces) + ": relative vertex index " +
             std::to_string(i) + " points before the first vertex (" + std::to_string(n) +
             " vertices so far)");
      if (i > largest) largest = i;
    }
    if (largest > n) forward_.push_back({lines_.line_number(), largest, scan_.counts.faces});
    ++scan_.counts.faces;
    scan_.counts.corners += tokens_.size() - 1;
  }

  /// Faces may name vertices defined further down; check them against the final count.
  void check_forward_references() const {
    const auto n = static_cast<std::int64_t>(scan_.counts.vertices);
    for (const ForwardReference& r : forward_)
      if (r.index > n)
        fail_at_line(file_, r.line,
                     "face " + std::to_string(r.face) + " refers to vertex " +
                         std::to_string(r.index) + ", but the file has " + std::to_string(n) +
                         " vertices (valid indices 1.." + std::to_string(n) + ")");
  }

  struct ForwardReference {
    std::size_t line;
    std::int64_t index;
    std::size_t face;
  };

  std::string_view text_;
  const std::string& file_;
  LineReader lines_;
  std::vector<std::string_view> tokens_;
  std::vector<ForwardReference> forward_;
  ObjScan scan_;
};

}  // namespace

ObjScan scan_obj(std::string_view text, const std::string& file) {
  return ObjScanner(text, file).run();
}

}  // namespace specquad::mesh::detail
