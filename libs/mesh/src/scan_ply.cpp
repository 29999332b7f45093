// Pre-scan of PLY files, ASCII and binary (see soup_scan.hpp). CGAL 5.5's PLY reader dereferences
// a null pointer when a vertex's x/y/z is not float/double (e.g. "property int x") or a colour
// property's type disagrees with its siblings, crashes on a property declared before any element,
// silently skips properties of unknown type (misreading everything after them), resizes a face's
// index list to whatever count the file claims (4e9 -> bad_alloc), and loops forever over an
// element with a huge count and no properties. This walk rejects all of that up front.

#include <cfloat>
#include <cstdint>
#include <cstring>
#include <string>
#include <utility>
#include <vector>

#include "soup_scan.hpp"
#include "text_scan.hpp"

namespace specquad::mesh::detail {

namespace {

enum class PlyType { Int8, UInt8, Int16, UInt16, Int32, UInt32, Float32, Float64 };

struct PlyProperty {
  std::string name;
  PlyType type = PlyType::Float32;  ///< scalar type, or a list's item type
  bool list = false;
  PlyType count_type = PlyType::UInt8;  ///< a list's count type
};

struct PlyElement {
  std::string name;
  std::int64_t count = 0;
  std::vector<PlyProperty> properties;
  std::size_t line = 0;
  int index_property = -1;  ///< for face elements: the list CGAL reads indices from
  const PlyProperty* first(const char* n) const {
    for (const PlyProperty& p : properties)
      if (p.name == n) return &p;
    return nullptr;
  }
};

bool parse_type(std::string_view s, PlyType& t) {
  struct Name {
    const char *a, *b;
    PlyType t;
  };
  static const Name kNames[] = {
      {"char", "int8", PlyType::Int8},        {"uchar", "uint8", PlyType::UInt8},
      {"short", "int16", PlyType::Int16},     {"ushort", "uint16", PlyType::UInt16},
      {"int", "int32", PlyType::Int32},       {"uint", "uint32", PlyType::UInt32},
      {"float", "float32", PlyType::Float32}, {"double", "float64", PlyType::Float64}};
  for (const Name& n : kNames)
    if (s == n.a || s == n.b) return t = n.t, true;
  return false;
}

std::size_t type_size(PlyType t) {
  switch (t) {
    case PlyType::Int8:
    case PlyType::UInt8:
      return 1;
    case PlyType::Int16:
    case PlyType::UInt16:
      return 2;
    case PlyType::Int32:
    case PlyType::UInt32:
    case PlyType::Float32:
      return 4;
    case PlyType::Float64:
      return 8;
  }
  return 1;
}

bool is_float(PlyType t) {
  return t == PlyType::Float32 || t == PlyType::Float64;
}
bool is_vertex_element(const std::string& n) {
  return n == "vertex" || n == "vertices";
}
bool is_face_element(const std::string& n) {
  return n == "face" || n == "faces";
}

/// Range of an integer type.
void int_range(PlyType t, std::int64_t& lo, std::int64_t& hi) {
  const std::size_t bits = 8 * type_size(t);
  const bool is_signed = t == PlyType::Int8 || t == PlyType::Int16 || t == PlyType::Int32;
  lo = is_signed ? -(std::int64_t{1} << (bits - 1)) : 0;
  hi = is_signed ? (std::int64_t{1} << (bits - 1)) - 1 : (std::int64_t{1} << bits) - 1;
}

class PlyScanner {
 public:
  PlyScanner(std::string_view text, const std::string& file) : text_(text), file_(file) {}

  SoupCounts run() {
    read_header();
    check_cgal_can_read();
    for (const PlyElement& e : elements_) walk_element(e);
    return counts_;
  }

 private:
  [[noreturn]] void fail_header(std::size_t line, const std::string& what) const {
    fail_at_line(file_, line, what);
  }

  void read_header() {
    LineReader lines(text_);
    std::string_view line;
    std::vector<std::string_view> tok;
    bool ended = false;
    while (!ended && lines.next(line)) {
      split_tokens(line, tok);
      const std::size_t n = lines.line_number();
      if (n == 1) {
        if (tok.empty() || tok[0] != "ply") fail_header(n, "expected \"ply\" on the first line");
      } else if (n == 2) {
        if (tok.size() != 3 || tok[0] != "format")
          fail_header(n, "expected \"format <ascii|binary_little_endian|binary_big_endian> 1.0\"");
        if (tok[1] == "ascii")
          format_ = 0;
        else if (tok[1] == "binary_little_endian")
          format_ = 1;
        else if (tok[1] == "binary_big_endian")
          format_ = 2;
        else
          fail_header(n, "unknown PLY format " + quoted(tok[1]));
      } else if (tok.empty()) {
        fail_header(n, "empty line in the PLY header");
      } else if (tok[0] == "element") {
        read_element_line(tok, n);
      } else if (tok[0] == "property") {
        read_property_line(tok, n);
      } else if (tok[0] == "end_header") {
        ended = true;
      } else if (tok[0] != "comment" && tok[0] != "obj_info") {
        fail_header(n, "unknown PLY header keyword " + quoted(tok[0]));
      }
    }
    if (!ended) fail_in_file(file_, "the PLY header has no end_header line");
    data_begin_ = lines.offset();
    line_ = lines.line_number() + 1;
  }

  void read_element_line(const std::vector<std::string_view>& tok, std::size_t n) {
    PlyElement e;
    if (tok.size() != 3 || !parse_int64(tok[2], e.count) || e.count < 0)
      fail_header(n, "expected \"element <name> <count>\" with a non-negative count");
    e.name = std::string(tok[1]);
    e.line = n;
    elements_.push_back(std::move(e));
  }

  void read_property_line(const std::vector<std::string_view>& tok, std::size_t n) {
    if (elements_.empty()) fail_header(n, "property declared before any element");
    PlyProperty p;
    if (tok.size() == 5 && tok[1] == "list") {
      p.list = true;
      if (!parse_type(tok[2], p.count_type) || is_float(p.count_type))
        fail_header(n, "unsupported list count type " + quoted(tok[2]));
      if (!parse_type(tok[3], p.type))
        fail_header(n, "unknown PLY property type " + quoted(tok[3]));
      p.name = std::string(tok[4]);
    } else if (tok.size() == 3 && tok[1] != "list") {
      if (!parse_type(tok[1], p.type))
        fail_header(n, "unknown PLY property type " + quoted(tok[1]));
      p.name = std::string(tok[2]);
    } else {
      fail_header(
          n, "expected \"property <type> <name>\" or \"property list <count type> <type> <name>\"");
    }
    elements_.back().properties.push_back(std::move(p));
  }

  /// The conditions under which CGAL's reader neither crashes nor misreads silently.
  void check_cgal_can_read() {
    for (PlyElement& e : elements_) {
      if (e.count > 0 && e.properties.empty())
        fail_header(e.line, "element '" + e.name + "' has " + std::to_string(e.count) +
                                " items but no properties");
      if (is_vertex_element(e.name)) {
        for (const char* c : {"x", "y", "z"}) {
          const PlyProperty* p = e.first(c);
          if (!p || p->list || !is_float(p->type))
            fail_header(e.line,
                        "element '" + e.name + "' needs a float or double property '" + c + "'");
        }
      }
      if (is_face_element(e.name)) e.index_property = find_index_property(e);
      if (is_vertex_element(e.name) || is_face_element(e.name)) check_colours(e);
      if (e.name == "halfedge")
        for (const char* c : {"source", "target"})
          if (const PlyProperty* p = e.first(c); p && (p->list || p->type != PlyType::UInt32))
            fail_header(e.line, "halfedge property '" + std::string(c) + "' must be uint");
    }
  }

  int find_index_property(const PlyElement& e) const {
    for (const char* tag : {"vertex_indices", "vertex_index"}) {
      const PlyProperty* p = e.first(tag);
      if (p && p->list && (p->type == PlyType::Int32 || p->type == PlyType::UInt32))
        return static_cast<int>(p - e.properties.data());
    }
    fail_header(e.line, "element '" + e.name +
                            "' needs a property 'vertex_indices' that is a list of int or uint");
  }

  /// CGAL reads colours when red/green/blue (or r/g/b) are uchar, then assumes they all are.
  void check_colours(const PlyElement& e) const {
    auto is_u8 = [&](const char* n) {
      const PlyProperty* p = e.first(n);
      return p && !p->list && p->type == PlyType::UInt8;
    };
    if (!((is_u8("red") || is_u8("r")) && (is_u8("green") || is_u8("g")) &&
          (is_u8("blue") || is_u8("b"))))
      return;
    const bool long_names = is_u8("red");
    for (const char* n : long_names ? std::vector<const char*>{"red", "green", "blue"}
                                    : std::vector<const char*>{"r", "g", "b"})
      if (e.first(n) && !is_u8(n))
        fail_header(e.line, "colour property '" + std::string(n) + "' of element '" + e.name +
                                "' must be uchar like the others");
  }

  /// Where a value is, for messages: "face 17, property 'vertex_indices'".
  struct Where {
    const PlyElement& element;
    std::int64_t item;
    const PlyProperty& property;
    std::string str() const {
      return element.name + " " + std::to_string(item) + ", property '" + property.name + "'";
    }
  };

  void walk_element(const PlyElement& e) {
    const bool vertex = is_vertex_element(e.name), face = is_face_element(e.name);
    for (std::int64_t i = 0; i < e.count; ++i)
      for (std::size_t k = 0; k < e.properties.size(); ++k) {
        const PlyProperty& p = e.properties[k];
        const Where where{e, i, p};
        if (!p.list) {
          read_value(p.type, where);
          continue;
        }
        const std::int64_t n = read_value(p.count_type, where);
        if (n < 0) fail_data(where.str() + ": negative list length " + std::to_string(n));
        if (format_ != 0 && static_cast<std::uint64_t>(n) * type_size(p.type) > remaining())
          fail_data(where.str() + ": the list claims " + std::to_string(n) +
                    " items, more than the file holds");
        for (std::int64_t j = 0; j < n; ++j) read_value(p.type, where);
        if (face && static_cast<int>(k) == e.index_property)
          counts_.corners += static_cast<std::size_t>(n);
      }
    if (vertex) counts_.vertices += static_cast<std::size_t>(e.count);
    if (face) counts_.faces += static_cast<std::size_t>(e.count);
  }

  std::size_t remaining() const { return text_.size() - (data_begin_ + pos_); }

  [[noreturn]] void fail_data(const std::string& what) const {
    if (format_ == 0) fail_at_line(file_, line_, what);
    fail_in_file(file_,
                 "binary PLY data, byte " + std::to_string(data_begin_ + pos_) + ": " + what);
  }

  [[noreturn]] void fail_truncated(const Where& w) const {
    fail_data("the file ends inside " + w.element.name + " " + std::to_string(w.item) +
              " (the header announces " + std::to_string(w.element.count) + ")");
  }

  /// Reads one value; integers are returned, floats are checked and give 0.
  std::int64_t read_value(PlyType t, const Where& where) {
    if (format_ == 0) return read_ascii_value(t, where);
    const std::size_t size = type_size(t);
    if (size > remaining()) fail_truncated(where);
    unsigned char bytes[8] = {0, 0, 0, 0, 0, 0, 0, 0};
    std::memcpy(bytes, text_.data() + data_begin_ + pos_, size);
    pos_ += size;
    if (is_float(t)) return 0;
    if (format_ == 2)
      for (std::size_t a = 0, b = size - 1; a < b; ++a, --b) std::swap(bytes[a], bytes[b]);
    std::uint64_t u = 0;
    for (std::size_t b = 0; b < size; ++b) u |= std::uint64_t{bytes[b]} << (8 * b);
    const std::size_t bits = 8 * size;
    const bool is_signed = t == PlyType::Int8 || t == PlyType::Int16 || t == PlyType::Int32;
    if (is_signed && ((u >> (bits - 1)) & 1))
      return static_cast<std::int64_t>(u) - (std::int64_t{1} << bits);
    return static_cast<std::int64_t>(u);
  }

  std::int64_t read_ascii_value(PlyType t, const Where& where) {
    const std::string_view token = next_token();
    if (token.empty()) fail_truncated(where);
    if (is_float(t)) {
      double x = 0;
      const NumberParse r = parse_double(token, x);
      if (r == NumberParse::NonFinite)
        fail_data(where.str() + ": non-finite value " + quoted(token));
      if (r != NumberParse::Ok || (t == PlyType::Float32 && (x > FLT_MAX || x < -FLT_MAX)))
        fail_data(where.str() + ": expected a " + (t == PlyType::Float32 ? "float" : "double") +
                  ", got " + quoted(token));
      return 0;
    }
    std::int64_t v = 0, lo = 0, hi = 0;
    int_range(t, lo, hi);
    if (!parse_int64(token, v) || v < lo || v > hi)
      fail_data(where.str() + ": expected an integer in " + std::to_string(lo) + ".." +
                std::to_string(hi) + ", got " + quoted(token));
    return v;
  }

  static bool is_space(char c) {
    return c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\f' || c == '\v';
  }

  /// The next whitespace-separated token of the ASCII data (empty at the end); counts lines.
  std::string_view next_token() {
    const std::string_view data = text_.substr(data_begin_);
    const std::size_t line_of_last_token = line_;
    while (pos_ < data.size() && is_space(data[pos_])) {
      if (data[pos_] == '\n') ++line_;
      ++pos_;
    }
    const std::size_t start = pos_;
    while (pos_ < data.size() && !is_space(data[pos_])) ++pos_;
    if (pos_ == start) line_ = line_of_last_token;  // at the end: report the last line with data
    return data.substr(start, pos_ - start);
  }

  std::string_view text_;
  const std::string& file_;
  int format_ = 0;  ///< 0 ascii, 1 binary little endian, 2 binary big endian
  std::vector<PlyElement> elements_;
  std::size_t data_begin_ = 0;
  std::size_t pos_ = 0;   ///< offset into the data
  std::size_t line_ = 0;  ///< current line of ASCII data
  SoupCounts counts_;
};

}  // namespace

SoupCounts scan_ply(std::string_view text, const std::string& file) {
  return PlyScanner(text, file).run();
}

}  // namespace specquad::mesh::detail
