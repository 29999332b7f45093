#pragma once
// A minimal reader of MSH 4.1 ASCII for the tests: sections, physical names, nodes, elements.

#include <map>
#include <stdexcept>
#include <string>
#include <tuple>
#include <vector>

#include "grid_mesh.hpp"

namespace specquad::quadmesh::test {

struct MshNode {
  int dim, entity;
  double x, y, z;
};

struct MshElement {
  int dim, entity, type, tag;
  std::vector<long> nodes;
};

struct Msh {
  std::map<std::string, std::vector<std::string>> sections;    ///< "$Nodes" -> its lines
  std::map<std::tuple<int, int>, std::string> physical_names;  ///< (dim, tag) -> name
  std::map<long, MshNode> nodes;                               ///< by tag
  std::map<long, int> node_listings;                           ///< tag -> times listed
  std::vector<MshElement> elements;
};

/// Splits the sections, then reads $PhysicalNames, $Nodes and $Elements (if present).
inline Msh read_msh(const std::string& text) {
  Msh m;
  std::string open;
  for (const std::string& line : lines_of(text)) {
    if (line.rfind("$End", 0) == 0)
      open.clear();
    else if (!line.empty() && line[0] == '$')
      m.sections[open = line];
    else if (!open.empty())
      m.sections[open].push_back(line);
  }
  for (std::size_t i = 1; i < m.sections["$PhysicalNames"].size(); ++i) {
    const auto w = words_of(m.sections["$PhysicalNames"][i]);
    m.physical_names[{std::stoi(w[0]), std::stoi(w[1])}] = w[2].substr(1, w[2].size() - 2);
  }
  const auto& nodes = m.sections["$Nodes"];
  for (std::size_t i = 1; i < nodes.size();) {
    const auto block = words_of(nodes[i++]);
    const int count = std::stoi(block[3]);
    for (int k = 0; k < count; ++k) {
      const auto xyz = words_of(nodes[i + count + k]);
      const long tag = std::stol(nodes[i + k]);
      m.nodes[tag] = {std::stoi(block[0]), std::stoi(block[1]), std::stod(xyz[0]),
                      std::stod(xyz[1]), std::stod(xyz[2])};
      ++m.node_listings[tag];
    }
    i += 2 * count;
  }
  const auto& elements = m.sections["$Elements"];
  for (std::size_t i = 1; i < elements.size();) {
    const auto block = words_of(elements[i++]);
    const int count = std::stoi(block[3]);
    for (int k = 0; k < count; ++k) {
      const auto w = words_of(elements[i++]);
      MshElement e{
          std::stoi(block[0]), std::stoi(block[1]), std::stoi(block[2]), std::stoi(w[0]), {}};
      for (std::size_t n = 1; n < w.size(); ++n) e.nodes.push_back(std::stol(w[n]));
      m.elements.push_back(e);
    }
  }
  return m;
}

/// How many elements of `type` the file has.
inline int count_type(const Msh& m, int type) {
  int n = 0;
  for (const auto& e : m.elements) n += e.type == type ? 1 : 0;
  return n;
}

}  // namespace specquad::quadmesh::test
