#include "specquad/report/read_polygon_obj.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <sstream>

#include "specquad/core/errors.hpp"

namespace specquad::report {
namespace {

struct RawFace {
  std::vector<long> index;  ///< 0-based, possibly still out of range
  long line = 0;
};

[[noreturn]] void fail(const std::filesystem::path& file, long line, const std::string& what) {
  throw InvalidInput(file.string() + ":" + std::to_string(line) + ": " + what);
}

std::vector<std::string> tokens(const std::string& line) {
  std::istringstream in(line.substr(0, line.find('#')));
  std::vector<std::string> out;
  for (std::string t; in >> t;) out.push_back(t);
  return out;
}

template <class T>
bool parse(const std::string& s, T& value) {
  const char* end = s.data() + s.size();
  const auto [ptr, ec] = std::from_chars(s.data(), end, value);
  return ec == std::errc() && ptr == end;
}

Eigen::Vector3d parse_vertex(const std::vector<std::string>& t, const std::filesystem::path& file,
                             long line) {
  if (t.size() < 4) fail(file, line, "vertex needs 3 coordinates");
  Eigen::Vector3d p;
  for (int k = 0; k < 3; ++k) {
    if (!parse(t[k + 1], p[k])) fail(file, line, "bad coordinate '" + t[k + 1] + "'");
    if (!std::isfinite(p[k])) fail(file, line, "coordinate is NaN or infinite");
  }
  return p;
}

RawFace parse_face(const std::vector<std::string>& t, long n_vertices_so_far,
                   const std::filesystem::path& file, long line) {
  if (t.size() < 4) fail(file, line, "face has fewer than 3 vertices");
  RawFace f;
  f.line = line;
  for (std::size_t k = 1; k < t.size(); ++k) {
    long i = 0;
    if (!parse(t[k].substr(0, t[k].find('/')), i) || i == 0)
      fail(file, line, "bad vertex index '" + t[k] + "'");
    f.index.push_back(i > 0 ? i - 1 : n_vertices_so_far + i);
  }
  return f;
}

std::vector<int> checked_face(const RawFace& f, long n_vertices,
                              const std::filesystem::path& file) {
  std::vector<int> out;
  for (long i : f.index) {
    if (i < 0 || i >= n_vertices)
      fail(file, f.line,
           "vertex index out of range (the file has " + std::to_string(n_vertices) + " vertices)");
    out.push_back(static_cast<int>(i));
  }
  std::vector<int> sorted = out;
  std::sort(sorted.begin(), sorted.end());
  if (std::adjacent_find(sorted.begin(), sorted.end()) != sorted.end())
    fail(file, f.line, "face repeats a vertex");
  return out;
}

}  // namespace

PolygonObj read_polygon_obj(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InvalidInput(file.string() + ": cannot read the file");
  std::vector<Eigen::Vector3d> vertices;
  std::vector<RawFace> faces;
  long line_no = 0;
  for (std::string line; std::getline(in, line);) {
    ++line_no;
    const auto t = tokens(line);
    if (t.empty()) continue;
    if (t[0] == "v") vertices.push_back(parse_vertex(t, file, line_no));
    if (t[0] == "f")
      faces.push_back(parse_face(t, static_cast<long>(vertices.size()), file, line_no));
  }
  if (faces.empty()) throw InvalidInput(file.string() + ": no faces (not a polygon OBJ file?)");
  PolygonObj out;
  quadmesh::QuadMesh& m = out.quads;
  m.V.resize(static_cast<Eigen::Index>(vertices.size()), 3);
  for (std::size_t i = 0; i < vertices.size(); ++i) m.V.row(i) = vertices[i].transpose();
  std::vector<std::vector<int>> quads;
  for (const RawFace& f : faces) {
    std::vector<int> face = checked_face(f, static_cast<long>(vertices.size()), file);
    (face.size() == 4 ? quads : out.non_quads).push_back(std::move(face));
  }
  m.Q.resize(static_cast<Eigen::Index>(quads.size()), 4);
  for (std::size_t q = 0; q < quads.size(); ++q)
    for (int k = 0; k < 4; ++k) m.Q(q, k) = quads[q][k];
  m.curve_edges.resize(0, 2);
  m.vertex_curve = Eigen::VectorXi::Constant(m.V.rows(), -1);
  return out;
}

}  // namespace specquad::report
