// The feature-edge file: lines "i j" of 0-based input vertex indices (feature_graph.hpp).

#include <cerrno>
#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "specquad/core/errors.hpp"
#include "specquad/features/feature_graph.hpp"

namespace specquad::features {
namespace {

/// Parses a whole token as a base-10 integer; false if it is not one (or overflows int).
bool parse_int(const std::string& token, long long& value) {
  errno = 0;
  char* end = nullptr;
  value = std::strtoll(token.c_str(), &end, 10);
  return errno == 0 && end != token.c_str() && *end == '\0' && value >= INT32_MIN &&
         value <= INT32_MAX;
}

}  // namespace

std::vector<std::array<int, 2>> read_feature_edges(const std::string& file, int n_input_vertices) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InvalidInput(file + ": cannot open the feature-edge file");
  std::vector<std::array<int, 2>> edges;
  std::string line;
  int line_no = 0;
  while (std::getline(in, line)) {
    ++line_no;
    const std::string where = file + ":" + std::to_string(line_no) + ": ";
    if (const auto hash = line.find('#'); hash != std::string::npos) line.erase(hash);
    std::istringstream tokens(line);
    std::vector<std::string> fields;
    for (std::string t; tokens >> t;) fields.push_back(t);
    if (fields.empty()) continue;
    if (fields.size() != 2)
      throw InvalidInput(where + "expected two vertex indices \"i j\", found " +
                         std::to_string(fields.size()) + " fields");
    std::array<int, 2> edge{};
    for (int k = 0; k < 2; ++k) {
      long long value = 0;
      if (!parse_int(fields[k], value))
        throw InvalidInput(where + "'" + fields[k] + "' is not an integer vertex index");
      if (value < 0 || value >= n_input_vertices)
        throw InvalidInput(where + "vertex index " + fields[k] + " is outside [0, " +
                           std::to_string(n_input_vertices) + ") (indices are 0-based)");
      edge[k] = static_cast<int>(value);
    }
    if (edge[0] == edge[1])
      throw InvalidInput(where + "edge (" + fields[0] + ", " + fields[1] +
                         ") joins a vertex to itself");
    edges.push_back(edge);
  }
  if (in.bad()) throw InvalidInput(file + ": read error");
  if (edges.empty()) throw InvalidInput(file + ": the feature-edge file lists no edges");
  return edges;
}

}  // namespace specquad::features
