// Mutated versions of small valid files (fixed seed): reading and cleaning either succeed or throw
// InvalidInput; they never crash, hang or throw anything else.

#include <catch2/catch.hpp>

#include <random>
#include <string>
#include <vector>

#include "mesh_test_helpers.hpp"
#include "specquad/mesh/clean_mesh.hpp"
#include "specquad/mesh/mesh_io.hpp"
#include "specquad/testing/testing.hpp"

using namespace specquad;
using namespace specquad::mesh;
using specquad::testing::ScratchDir;

namespace {

/// One random edit: flip a byte, delete or duplicate a range, insert a nasty token, truncate.
std::string mutate(std::string s, std::mt19937& rng) {
  static const std::vector<std::string> kTokens = {
      "-1",  "nan", "inf",  "1e999", "99999999999", "4000000000", "-2147483648", " ",
      "\n",  "#",   "0",    "3",     "1.5",         "abc",        "\t",          "/",
      "255", "256", "-0",   "OFF",   "solid",       "endfacet",   "vertex",      "f",
      "v",   "ply", "list", "int",   "element",     "end_header", "\r\n",        "+"};
  if (s.empty()) return kTokens[rng() % kTokens.size()];
  const std::size_t at = rng() % s.size();
  switch (rng() % 6) {
    case 0:
      s[at] = static_cast<char>(rng() % 256);
      break;
    case 1:
      s.erase(at, 1 + rng() % 8);
      break;
    case 2:
      s.insert(at, kTokens[rng() % kTokens.size()]);
      break;
    case 3:
      s.insert(at, s.substr(at, 1 + rng() % 16));
      break;
    case 4:
      s.resize(at);
      break;
    default: {  // replace a token-sized range
      const std::string& t = kTokens[rng() % kTokens.size()];
      s.replace(at, 1 + rng() % 3, t);
    }
  }
  return s;
}

/// Reads and cleans `bytes` as `name`; true if a mesh came out. Fails the test on anything but
/// InvalidInput.
bool survive(const ScratchDir& dir, const std::string& name, const std::string& bytes) {
  const auto file = dir / name;
  test::write_bytes(file, bytes);
  try {
    const PolygonSoup soup = read_polygon_soup(file);
    for (bool repair : {false, true}) {
      CleanMeshOptions o;
      o.repair = repair;
      try {
        clean_mesh(soup, o, name);
      } catch (const InvalidInput&) {
      }
    }
    return true;
  } catch (const InvalidInput& e) {
    const std::string m = e.what();
    CHECK(m.find('\n') == std::string::npos);
    CHECK(m.rfind(file.string(), 0) == 0);  // names the file first
    return false;
  }
}

std::string valid_binary_ply() {
  std::string s =
      "ply\nformat binary_little_endian 1.0\nelement vertex 4\nproperty float x\nproperty float y\n"
      "property float z\nelement face 2\nproperty list uchar int vertex_indices\nend_header\n";
  for (float c : {0.f, 0.f, 0.f, 1.f, 0.f, 0.f, 1.f, 1.f, 0.f, 0.f, 1.f, 0.f}) test::put_le(s, c);
  for (int f = 0; f < 2; ++f) {
    s += char(3);
    for (int i : {0, 1 + f, 2 + f}) test::put_le<std::int32_t>(s, i);
  }
  return s;
}

}  // namespace

TEST_CASE("mutated files never crash the readers", "[mesh][read][fuzz]") {
  ScratchDir dir("mesh-fuzz");
  const std::vector<std::pair<std::string, std::string>> seeds = {
      {"m.off", "OFF\n4 2 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n3 0 1 2\n3 0 2 3\n"},
      {"c.off", "COFF\n4 1 0\n0 0 0 1 2 3\n1 0 0 4\n1 1 0 1 2 3 4\n0 1 0\n4 0 1 2 3 255 0 0\n"},
      {"m.obj", "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nvt 0 0\nf 1/1 2/1 3/1 4/1\nf -4 -2 -1\n"},
      {"a.ply",
       "ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\nproperty float y\n"
       "property float z\nproperty uchar red\nproperty uchar green\nproperty uchar blue\n"
       "element face 2\nproperty list uchar int vertex_indices\nend_header\n"
       "0 0 0 1 2 3\n1 0 0 1 2 3\n1 1 0 1 2 3\n0 1 0 1 2 3\n3 0 1 2\n3 0 2 3\n"},
      {"b.ply", valid_binary_ply()},
      {"a.stl",
       "solid s\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 1 1 0\n"
       "endloop\nendfacet\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 1 0\n"
       "vertex 0 1 0\nendloop\nendfacet\nendsolid s\n"},
      {"b.stl", test::binary_stl({{0, 0, 0, 1, 0, 0, 1, 1, 0}, {0, 0, 0, 1, 1, 0, 0, 1, 0}})},
  };
  std::mt19937 rng(20140701);
  for (const auto& [name, text] : seeds) {
    INFO(name);
    REQUIRE(survive(dir, name, text));  // the seed itself is valid
    int survived = 0;
    for (int trial = 0; trial < 400; ++trial) {
      std::string bytes = text;
      const int edits = 1 + static_cast<int>(rng() % 3);
      for (int e = 0; e < edits; ++e) bytes = mutate(bytes, rng);
      INFO("trial " << trial);
      survived += survive(dir, name, bytes);
    }
    CHECK(survived > 0);  // some mutations (e.g. in whitespace) leave a readable file
  }
}
