// NumPy .npy reading and writing (format description: numpy.lib.format).
//
// Layout: magic "\x93NUMPY", major, minor, header length (uint16 LE for 1.0, uint32 LE
// for 2.0/3.0), then an ASCII Python dict literal {'descr': ..., 'fortran_order': ..., 'shape':
// (...), } padded with spaces and ending in '\n' so that the data starts at a multiple of 64 bytes.

#include "specquad/store/npy.hpp"

#include <fstream>
#include <limits>
#include <map>
#include <span>

namespace specquad::store {
namespace {

constexpr char kMagic[] = "\x93NUMPY";
constexpr std::size_t kMagicSize = 6;
constexpr std::size_t kAlignment = 64;

struct DTypeInfo {
  DType type;
  const char* name;
  const char* descr;
  std::size_t size;
};

constexpr DTypeInfo kDTypes[] = {
    {DType::Float64, "float64", "<f8", 8}, {DType::Float32, "float32", "<f4", 4},
    {DType::Int32, "int32", "<i4", 4},     {DType::Int64, "int64", "<i8", 8},
    {DType::UInt8, "uint8", "|u1", 1},     {DType::UInt32, "uint32", "<u4", 4},
};

const DTypeInfo& info(DType t) {
  for (const auto& d : kDTypes)
    if (d.type == t) return d;
  throw std::logic_error("unknown DType");
}

[[noreturn]] void fail(const std::string& label, const std::string& what) {
  throw InvalidInput(label + ": " + what);
}

/// The header's Python dict literal, parsed just far enough for the three keys numpy writes.
struct HeaderValue {
  enum Kind { String, Bool, Tuple, Other } kind = Other;
  std::string text;
  bool flag = false;
  std::vector<std::int64_t> ints;
};

class HeaderParser {
 public:
  HeaderParser(const std::string& text, const std::string& label) : s_(text), label_(label) {}

  std::map<std::string, HeaderValue> parse_dict() {
    std::map<std::string, HeaderValue> dict;
    expect('{');
    while (true) {
      skip_space();
      if (peek() == '}') break;
      std::string key = parse_string();
      expect(':');
      if (dict.count(key)) fail(label_, "header repeats key '" + key + "'");
      dict[key] = parse_value();
      skip_space();
      if (peek() == ',') {
        ++pos_;
        continue;
      }
      if (peek() != '}')
        fail(label_, "header dict is malformed near offset " + std::to_string(pos_));
    }
    ++pos_;
    skip_space();
    if (pos_ != s_.size()) fail(label_, "header has text after the dict");
    return dict;
  }

 private:
  char peek() const { return pos_ < s_.size() ? s_[pos_] : '\0'; }
  void skip_space() {
    while (pos_ < s_.size() && (s_[pos_] == ' ' || s_[pos_] == '\n' || s_[pos_] == '\t')) ++pos_;
  }
  void expect(char c) {
    skip_space();
    if (peek() != c)
      fail(label_, std::string("header dict is malformed: expected '") + c + "' at offset " +
                       std::to_string(pos_));
    ++pos_;
  }
  std::string parse_string() {
    skip_space();
    const char quote = peek();
    if (quote != '\'' && quote != '"') fail(label_, "header dict key is not a string");
    const std::size_t end = s_.find(quote, pos_ + 1);
    if (end == std::string::npos) fail(label_, "header has an unterminated string");
    std::string out = s_.substr(pos_ + 1, end - pos_ - 1);
    pos_ = end + 1;
    return out;
  }
  HeaderValue parse_value() {
    skip_space();
    HeaderValue v;
    const char c = peek();
    if (c == '\'' || c == '"') {
      v.kind = HeaderValue::String;
      v.text = parse_string();
    } else if (s_.compare(pos_, 4, "True") == 0 || s_.compare(pos_, 5, "False") == 0) {
      v.kind = HeaderValue::Bool;
      v.flag = s_[pos_] == 'T';
      pos_ += v.flag ? 4 : 5;
    } else if (c == '(') {
      v.kind = HeaderValue::Tuple;
      v.ints = parse_tuple();
    } else {
      skip_other();
    }
    return v;
  }
  std::vector<std::int64_t> parse_tuple() {
    std::vector<std::int64_t> ints;
    ++pos_;
    while (true) {
      skip_space();
      if (peek() == ')') break;
      ints.push_back(parse_int());
      skip_space();
      if (peek() == 'L') ++pos_;  // Python 2 long suffix
      skip_space();
      if (peek() == ',') {
        ++pos_;
      } else if (peek() != ')') {
        fail(label_, "header shape is not a tuple of integers");
      }
    }
    ++pos_;
    return ints;
  }
  std::int64_t parse_int() {
    const std::size_t start = pos_;
    std::int64_t value = 0;
    while (pos_ < s_.size() && s_[pos_] >= '0' && s_[pos_] <= '9') {
      const int digit = s_[pos_] - '0';
      if (value > (std::numeric_limits<std::int64_t>::max() - digit) / 10)
        fail(label_, "header shape has a dimension too large");
      value = value * 10 + digit;
      ++pos_;
    }
    if (pos_ == start) fail(label_, "header shape has a non-integer or negative dimension");
    return value;
  }
  /// Skips a value we do not interpret (a list for structured dtypes, a number), bracket-aware.
  void skip_other() {
    int depth = 0;
    while (pos_ < s_.size()) {
      const char c = s_[pos_];
      if (c == '[' || c == '(' || c == '{') ++depth;
      if (c == ']' || c == ')' || c == '}') {
        if (depth == 0) return;
        --depth;
      }
      if (c == ',' && depth == 0) return;
      ++pos_;
    }
  }

  const std::string& s_;
  const std::string& label_;
  std::size_t pos_ = 0;
};

DType dtype_from_descr(const HeaderValue& v, const std::string& label) {
  if (v.kind != HeaderValue::String)
    fail(label, "descr is not a simple dtype string (structured arrays are not supported)");
  std::string d = v.text;
  if (d.size() >= 2 && d[0] == '>' && d.substr(1) != "u1" && d.substr(1) != "i1")
    fail(label, "big-endian dtype '" + d + "' is not supported (save it little-endian)");
  if (d == "<u1" || d == "=u1" || d == ">u1") d = "|u1";
  for (const auto& t : kDTypes)
    if (d == t.descr) return t.type;
  fail(label, "unsupported dtype '" + v.text +
                  "' (expected float64, float32, int32, int64, uint8 or uint32)");
}

std::uint64_t read_le(const std::uint8_t* p, int bytes) {
  std::uint64_t v = 0;
  for (int i = bytes - 1; i >= 0; --i) v = (v << 8) | p[i];
  return v;
}

std::string shape_literal(const std::vector<std::int64_t>& shape) {
  std::string out = "(";
  for (std::size_t i = 0; i < shape.size(); ++i) {
    if (i) out += ", ";
    out += std::to_string(shape[i]);
  }
  if (shape.size() == 1) out += ",";
  return out + ")";
}

/// Product of `shape` times `element_size`, or throws if it overflows.
std::uint64_t byte_count(const std::vector<std::int64_t>& shape, std::size_t element_size,
                         const std::string& label) {
  std::uint64_t n = element_size;
  for (const std::int64_t d : shape) {
    if (d < 0) fail(label, "negative dimension in shape " + shape_literal(shape));
    if (d != 0 && n > std::numeric_limits<std::uint64_t>::max() / static_cast<std::uint64_t>(d))
      fail(label, "shape " + shape_literal(shape) + " is too large");
    n *= static_cast<std::uint64_t>(d);
  }
  return n;
}

}  // namespace

std::string dtype_name(DType t) {
  return info(t).name;
}
std::string dtype_descr(DType t) {
  return info(t).descr;
}
std::size_t dtype_size(DType t) {
  return info(t).size;
}

std::int64_t NpyArray::size() const {
  std::int64_t n = 1;
  for (const std::int64_t d : shape) n *= d;
  return n;
}

std::vector<std::uint8_t> npy_header(const NpyArray& a) {
  const std::uint64_t expected = byte_count(a.shape, dtype_size(a.dtype), "array");
  if (expected != a.data.size())
    throw InvalidInput("array of shape " + shape_literal(a.shape) + " needs " +
                       std::to_string(expected) + " bytes of data, has " +
                       std::to_string(a.data.size()));
  std::string dict = "{'descr': '" + dtype_descr(a.dtype) +
                     "', 'fortran_order': False, 'shape': " + shape_literal(a.shape) + ", }";
  // Version 1.0 has a 2-byte header length; fall back to 2.0 (4 bytes) for huge shapes.
  std::size_t prefix = kMagicSize + 2 + 2;
  std::size_t total = (prefix + dict.size() + 1 + kAlignment - 1) / kAlignment * kAlignment;
  if (total - prefix > 0xffff) {
    prefix = kMagicSize + 2 + 4;
    total = (prefix + dict.size() + 1 + kAlignment - 1) / kAlignment * kAlignment;
  }
  const std::size_t header_len = total - prefix;
  dict.append(header_len - dict.size() - 1, ' ');
  dict += '\n';

  std::vector<std::uint8_t> out(total);
  std::memcpy(out.data(), kMagic, kMagicSize);
  const bool v1 = prefix == kMagicSize + 4;
  out[kMagicSize] = v1 ? 1 : 2;
  out[kMagicSize + 1] = 0;
  for (std::size_t i = 0; i < prefix - kMagicSize - 2; ++i)
    out[kMagicSize + 2 + i] = static_cast<std::uint8_t>((header_len >> (8 * i)) & 0xff);
  std::memcpy(out.data() + prefix, dict.data(), dict.size());
  return out;
}

std::vector<std::uint8_t> serialise_npy(const NpyArray& a) {
  std::vector<std::uint8_t> out = npy_header(a);
  out.insert(out.end(), a.data.begin(), a.data.end());
  return out;
}

namespace {

/// Everything of parse_npy but the data: dtype and shape, checked against the bytes' length;
/// `data_offset` receives where the data starts.
NpyArray parse_npy_header(std::span<const std::uint8_t> bytes, const std::string& label,
                          std::size_t& data_offset) {
  if (bytes.size() < kMagicSize + 4)
    fail(label, "not a .npy file (only " + std::to_string(bytes.size()) + " bytes)");
  if (std::memcmp(bytes.data(), kMagic, kMagicSize) != 0)
    fail(label, "not a .npy file (bad magic bytes)");
  const int major = bytes[6];
  if (major < 1 || major > 3)
    fail(label, "unsupported .npy format version " + std::to_string(major) + "." +
                    std::to_string(bytes[7]));
  const int len_bytes = major == 1 ? 2 : 4;
  const std::size_t prefix = kMagicSize + 2 + len_bytes;
  if (bytes.size() < prefix) fail(label, "truncated .npy header");
  const std::uint64_t header_len = read_le(bytes.data() + kMagicSize + 2, len_bytes);
  if (header_len > bytes.size() - prefix)
    fail(label, "header length " + std::to_string(header_len) + " runs past the end of the file (" +
                    std::to_string(bytes.size()) + " bytes)");
  const std::string header(bytes.begin() + prefix, bytes.begin() + prefix + header_len);
  if (header.empty() || header.back() != '\n') fail(label, "header does not end with a newline");

  const auto dict = HeaderParser(header, label).parse_dict();
  for (const char* key : {"descr", "fortran_order", "shape"})
    if (!dict.count(key)) fail(label, std::string("header has no '") + key + "' key");
  if (dict.size() != 3) fail(label, "header has keys other than descr, fortran_order and shape");
  const HeaderValue& order = dict.at("fortran_order");
  if (order.kind != HeaderValue::Bool) fail(label, "fortran_order is not True or False");
  if (order.flag) fail(label, "Fortran-order arrays are not supported (save it in C order)");
  if (dict.at("shape").kind != HeaderValue::Tuple) fail(label, "shape is not a tuple");

  NpyArray a;
  a.dtype = dtype_from_descr(dict.at("descr"), label);
  a.shape = dict.at("shape").ints;
  const std::uint64_t expected = byte_count(a.shape, dtype_size(a.dtype), label);
  const std::uint64_t available = bytes.size() - prefix - header_len;
  if (available < expected)
    fail(label, "truncated data: shape " + shape_literal(a.shape) + " needs " +
                    std::to_string(expected) + " bytes, file has " + std::to_string(available));
  if (available > expected)
    fail(label, std::to_string(available - expected) + " trailing bytes after the data of shape " +
                    shape_literal(a.shape));
  data_offset = prefix + header_len;
  return a;
}

}  // namespace

NpyArray parse_npy(std::span<const std::uint8_t> bytes, const std::string& label) {
  std::size_t offset = 0;
  NpyArray a = parse_npy_header(bytes, label, offset);
  a.data.assign(bytes.begin() + static_cast<std::ptrdiff_t>(offset), bytes.end());
  return a;
}

NpyArray parse_npy(std::vector<std::uint8_t>&& bytes, const std::string& label) {
  std::size_t offset = 0;
  NpyArray a = parse_npy_header(std::span<const std::uint8_t>(bytes), label, offset);
  a.data = std::move(bytes);
  a.data.erase(a.data.begin(), a.data.begin() + static_cast<std::ptrdiff_t>(offset));
  return a;
}

NpyArray parse_npy(const std::vector<std::uint8_t>& bytes, const std::string& label) {
  return parse_npy(std::span<const std::uint8_t>(bytes), label);
}

void write_npy(const std::filesystem::path& file, const NpyArray& a) {
  const std::vector<std::uint8_t> bytes = serialise_npy(a);
  std::ofstream out(file, std::ios::binary | std::ios::trunc);
  if (!out) throw IoError(file.string() + ": cannot open for writing");
  out.write(reinterpret_cast<const char*>(bytes.data()),
            static_cast<std::streamsize>(bytes.size()));
  out.close();
  if (!out) throw IoError(file.string() + ": write failed");
}

NpyArray read_npy(const std::filesystem::path& file) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(file, ec))
    throw InvalidInput(file.string() + ": no such file");
  std::ifstream in(file, std::ios::binary | std::ios::ate);
  if (!in) throw InvalidInput(file.string() + ": cannot open for reading");
  const std::streamoff size = in.tellg();
  in.seekg(0);
  std::vector<std::uint8_t> bytes(static_cast<std::size_t>(size));
  in.read(reinterpret_cast<char*>(bytes.data()), size);
  if (in.gcount() != size) throw InvalidInput(file.string() + ": read failed");
  return parse_npy(std::move(bytes), file.string());
}

}  // namespace specquad::store
