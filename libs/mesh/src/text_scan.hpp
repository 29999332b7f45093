#pragma once
// Private helpers of the mesh readers' pre-scanners: lines, tokens, numbers and one-line errors.
// Not installed; only src/*.cpp include this.

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace specquad::mesh::detail {

/// Walks a text buffer line by line; lines lose their '\n' and a trailing '\r'.
class LineReader {
 public:
  explicit LineReader(std::string_view text) : text_(text) {}
  /// The next line, or false at the end of the buffer.
  bool next(std::string_view& line);
  /// 1-based number of the line last returned by next().
  std::size_t line_number() const { return line_number_; }
  /// Byte offset just after the line last returned (where the next line starts).
  std::size_t offset() const { return pos_; }

 private:
  std::string_view text_;
  std::size_t pos_ = 0;
  std::size_t line_number_ = 0;
};

/// Splits `line` at ASCII whitespace into `tokens` (cleared first).
void split_tokens(std::string_view line, std::vector<std::string_view>& tokens);

/// `line` without anything from the first '#' on.
std::string_view strip_comment(std::string_view line);

/// How a token parsed as a floating-point number.
enum class NumberParse { Ok, NotANumber, NonFinite, Overflow };

/// Parses the whole token as a decimal double (an optional leading '+' is allowed, as istream
/// allows it). "nan"/"inf" give NonFinite, values beyond the double range give Overflow; values
/// that underflow are accepted (as zero or subnormal), like std::istream does.
NumberParse parse_double(std::string_view token, double& value);

/// Parses the whole token as a decimal integer (optional sign). False if it is not one or does not
/// fit in int64.
bool parse_int64(std::string_view token, std::int64_t& value);

/// The token in double quotes, shortened to at most 40 characters ("..." marks the cut).
std::string quoted(std::string_view text);

/// Throws InvalidInput "<file>:<line>: <what>".
[[noreturn]] void fail_at_line(const std::string& file, std::size_t line, const std::string& what);

/// Throws InvalidInput "<file>: <what>".
[[noreturn]] void fail_in_file(const std::string& file, const std::string& what);

}  // namespace specquad::mesh::detail
