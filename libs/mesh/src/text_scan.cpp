#include "text_scan.hpp"

#include <charconv>
#include <cmath>
#include <cstdlib>
#include <string>

#include "specquad/core/errors.hpp"

namespace specquad::mesh::detail {

namespace {

bool is_space(char c) {
  return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f' || c == '\v';
}

}  // namespace

bool LineReader::next(std::string_view& line) {
  if (pos_ >= text_.size()) return false;
  const std::size_t end = text_.find('\n', pos_);
  const std::size_t stop = end == std::string_view::npos ? text_.size() : end;
  line = text_.substr(pos_, stop - pos_);
  if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
  pos_ = end == std::string_view::npos ? text_.size() : end + 1;
  ++line_number_;
  return true;
}

void split_tokens(std::string_view line, std::vector<std::string_view>& tokens) {
  tokens.clear();
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && is_space(line[i])) ++i;
    const std::size_t start = i;
    while (i < line.size() && !is_space(line[i])) ++i;
    if (i > start) tokens.push_back(line.substr(start, i - start));
  }
}

std::string_view strip_comment(std::string_view line) {
  const std::size_t hash = line.find('#');
  return hash == std::string_view::npos ? line : line.substr(0, hash);
}

NumberParse parse_double(std::string_view token, double& value) {
  if (token.size() > 1 && token[0] == '+' && token[1] != '-' && token[1] != '+')
    token.remove_prefix(1);
  if (token.empty()) return NumberParse::NotANumber;
  const char* first = token.data();
  const char* last = token.data() + token.size();
  const auto [ptr, ec] = std::from_chars(first, last, value);
  if (ptr != last) return NumberParse::NotANumber;
  if (ec == std::errc::result_out_of_range) {
    // from_chars reports underflow and overflow alike; strtod tells them apart.
    const std::string copy(token);
    value = std::strtod(copy.c_str(), nullptr);
    return std::isinf(value) ? NumberParse::Overflow : NumberParse::Ok;
  }
  if (ec != std::errc()) return NumberParse::NotANumber;
  return std::isfinite(value) ? NumberParse::Ok : NumberParse::NonFinite;
}

bool parse_int64(std::string_view token, std::int64_t& value) {
  if (token.size() > 1 && token[0] == '+' && token[1] != '-') token.remove_prefix(1);
  if (token.empty()) return false;
  const char* last = token.data() + token.size();
  const auto [ptr, ec] = std::from_chars(token.data(), last, value);
  return ec == std::errc() && ptr == last;
}

std::string quoted(std::string_view text) {
  constexpr std::size_t kMax = 40;
  std::string s = "\"";
  for (char c : text.substr(0, kMax)) {
    const auto u = static_cast<unsigned char>(c);
    s += c == '\t' ? ' ' : (u < 32 || u >= 127) ? '?' : c;  // keep the message one printable line
  }
  if (text.size() > kMax) s += "...";
  return s + "\"";
}

void fail_at_line(const std::string& file, std::size_t line, const std::string& what) {
  throw InvalidInput(file + ":" + std::to_string(line) + ": " + what);
}

void fail_in_file(const std::string& file, const std::string& what) {
  throw InvalidInput(file + ": " + what);
}

}  // namespace specquad::mesh::detail
