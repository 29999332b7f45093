// Pre-scan of ASCII OFF files (see soup_scan.hpp). CGAL 5.5's OFF reader resizes its arrays to
// the header's counts and a face to its first number before checking anything, so a negative or
// huge count throws std::bad_alloc / std::length_error or allocates gigabytes; it also reads
// colour entries without bounds checks. This scan makes sure none of that can happen.

#include <climits>
#include <cstdint>
#include <string>
#include <vector>

#include "soup_scan.hpp"
#include "text_scan.hpp"

namespace specquad::mesh::detail {

namespace {

struct Keyword {
  bool valid = false;
  bool homogeneous = false;
  bool dimensional = false;
  bool skel = false;
};

/// [ST][C][N][4][n]OFF or ...SKEL, in the order CGAL's header parser accepts them.
Keyword parse_keyword(std::string_view k) {
  Keyword kw;
  std::size_t j = 0;
  if (k.substr(j, 2) == "ST") j += 2;
  if (j < k.size() && k[j] == 'C') ++j;
  if (j < k.size() && k[j] == 'N') ++j;
  if (j < k.size() && k[j] == '4') kw.homogeneous = true, ++j;
  if (j < k.size() && k[j] == 'n') kw.dimensional = true, ++j;
  const std::string_view rest = k.substr(j);
  kw.skel = rest == "SKEL";
  kw.valid = rest == "OFF" || kw.skel;
  return kw;
}

std::string trimmed(std::string_view line) {
  std::vector<std::string_view> tokens;
  split_tokens(line, tokens);
  std::string s;
  for (std::string_view t : tokens) s += (s.empty() ? "" : " ") + std::string(t);
  return s;
}

class OffScanner {
 public:
  OffScanner(std::string_view text, const std::string& file)
      : text_(text), file_(file), lines_(text) {}

  OffScan run() {
    OffScan scan;
    read_header(scan);
    for (std::int64_t i = 0; i < n_vertices_; ++i) read_vertex(i, scan.homogeneous ? 4 : 3);
    for (std::int64_t f = 0; f < n_faces_; ++f) scan.counts.corners += read_face(f);
    scan.counts.vertices = static_cast<std::size_t>(n_vertices_);
    scan.counts.faces = static_cast<std::size_t>(n_faces_);
    return scan;
  }

 private:
  /// Advances to the next line with tokens (comments removed); false at the end of the file.
  bool next_content() {
    while (lines_.next(line_)) {
      split_tokens(strip_comment(line_), tokens_);
      if (!tokens_.empty()) return true;
    }
    return false;
  }

  [[noreturn]] void fail(const std::string& what) const {
    fail_at_line(file_, lines_.line_number(), what);
  }

  void read_header(OffScan& scan) {
    if (!next_content()) fail_in_file(file_, "empty file");
    const Keyword kw = parse_keyword(tokens_[0]);
    if (!kw.valid)
      fail("expected the OFF header keyword (OFF, COFF, NOFF, ...), got " + quoted(tokens_[0]));
    if (kw.skel) fail("SKEL files hold no faces; expected an OFF surface mesh");
    if (kw.dimensional) fail("nOFF (n-dimensional OFF) is not supported");
    scan.keyword_offset = static_cast<std::size_t>(tokens_[0].data() - text_.data());
    scan.keyword_size = tokens_[0].size();
    scan.homogeneous = kw.homogeneous;
    std::vector<std::string_view> counts(tokens_.begin() + 1, tokens_.end());
    if (!counts.empty() && counts[0] == "BINARY")
      fail("binary OFF is not supported; convert it to ASCII OFF, PLY or STL");
    if (counts.empty()) {
      if (!next_content()) fail("the file ends before the counts 'vertices faces edges'");
      counts = tokens_;
    }
    if (counts.size() != 3)
      fail("expected the 3 counts 'vertices faces edges', got " + quoted(trimmed(line_)));
    n_vertices_ = read_count(counts[0], "vertex");
    n_faces_ = read_count(counts[1], "face");
    // CGAL doubles the edge count in an int (signed overflow beyond INT_MAX / 2).
    std::int64_t edges = 0;
    if (!parse_int64(counts[2], edges) || edges < 0 || edges > INT_MAX / 2)
      fail("the edge count " + quoted(counts[2]) + " is not an integer in 0.." +
           std::to_string(INT_MAX / 2));
  }

  std::int64_t read_count(std::string_view token, const char* what) const {
    std::int64_t n = 0;
    if (!parse_int64(token, n) || n < 0)
      fail(std::string("the ") + what + " count " + quoted(token) +
           " is not a non-negative integer");
    if (n > INT_MAX)
      fail(std::string("the ") + what + " count " + std::to_string(n) + " is too large");
    return n;
  }

  void read_vertex(std::int64_t i, std::size_t n_coordinates) {
    if (!next_content())
      fail("the header announces " + std::to_string(n_vertices_) +
           " vertices, but the file ends after " + std::to_string(i));
    auto fail_count = [&] {
      fail("vertex " + std::to_string(i) + ": expected " + std::to_string(n_coordinates) +
           " coordinates, got " + quoted(trimmed(strip_comment(line_))));
    };
    if (tokens_.size() < n_coordinates) fail_count();
    for (std::size_t k = 0; k < n_coordinates; ++k) {
      double x = 0;
      switch (parse_double(tokens_[k], x)) {
        case NumberParse::Ok:
          break;
        case NumberParse::NotANumber:
          fail_count();
          break;
        case NumberParse::NonFinite:
          fail("vertex " + std::to_string(i) + " has a non-finite coordinate (" +
               std::string(tokens_[k]) + ")");
        case NumberParse::Overflow:
          fail("vertex " + std::to_string(i) + ": coordinate " + quoted(tokens_[k]) +
               " is beyond the range of double");
      }
    }
  }

  std::size_t read_face(std::int64_t f) {
    const auto face = [f] { return "face " + std::to_string(f); };
    if (!next_content())
      fail("the header announces " + std::to_string(n_faces_) + " faces, but the file ends after " +
           std::to_string(f));
    std::int64_t k = 0;
    if (!parse_int64(tokens_[0], k) || k < 0)
      fail(face() + ": expected its vertex count first, got " + quoted(tokens_[0]));
    const std::size_t listed = tokens_.size() - 1;
    if (static_cast<std::uint64_t>(k) > listed)
      fail(face() + ": announces " + std::to_string(k) + " vertices but lists " +
           std::to_string(listed) + " numbers");
    for (std::int64_t j = 1; j <= k; ++j) {
      std::int64_t index = 0;
      if (!parse_int64(tokens_[j], index))
        fail(face() + ": expected an integer vertex index, got " + quoted(tokens_[j]));
      if (index < 0 || index >= n_vertices_)
        fail(face() + " refers to vertex " + std::to_string(index) + ", but the file has " +
             std::to_string(n_vertices_) + " vertices (valid indices 0.." +
             std::to_string(n_vertices_ - 1) + ")");
    }
    return static_cast<std::size_t>(k);
  }

  std::string_view text_;
  const std::string& file_;
  LineReader lines_;
  std::string_view line_;
  std::vector<std::string_view> tokens_;
  std::int64_t n_vertices_ = 0;
  std::int64_t n_faces_ = 0;
};

}  // namespace

OffScan scan_off(std::string_view text, const std::string& file) {
  return OffScanner(text, file).run();
}

}  // namespace specquad::mesh::detail
