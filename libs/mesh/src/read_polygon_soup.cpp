// Reading a mesh file into a polygon soup with CGAL 5.5's readers. The only translation unit that
// includes CGAL (its headers are heavy).
//
// Every file is first walked by our own pre-scanner (soup_scan.hpp), for two reasons:
//  * CGAL's readers crash, hang or allocate without bound on some malformed input (OFF: negative
//    or huge counts -> std::bad_alloc / std::length_error; PLY: "property int x" -> null pointer
//    dereference, huge list counts -> bad_alloc, a huge element without properties -> endless
//    loop; STL: NaN coordinates break its std::map), and silently misread other input (OBJ:
//    "f 1 2 abc" -> a 2-vertex face, tabs between indices, index 0);
//  * a failed CGAL read says nothing about where a file is broken; the scan names the line.
// CGAL then reads the buffer the scan accepted, and its result is checked against the scan's
// counts, so any remaining disagreement is an error rather than a silently different mesh.

#include <CGAL/IO/OBJ.h>
#include <CGAL/IO/OFF.h>
#include <CGAL/IO/PLY.h>
#include <CGAL/IO/STL.h>
#include <CGAL/Simple_cartesian.h>

#include <algorithm>
#include <cctype>
#include <fstream>
#include <sstream>
#include <string>
#include <system_error>
#include <vector>

#include "soup_scan.hpp"
#include "specquad/core/errors.hpp"
#include "specquad/mesh/mesh_io.hpp"
#include "text_scan.hpp"

namespace specquad::mesh {

namespace {

using Point = CGAL::Simple_cartesian<double>::Point_3;
using Polygons = std::vector<std::vector<std::size_t>>;

const char* format_name(MeshFormat f) {
  switch (f) {
    case MeshFormat::Obj:
      return "OBJ";
    case MeshFormat::Off:
      return "OFF";
    case MeshFormat::Ply:
      return "PLY";
    case MeshFormat::Stl:
      return "STL";
  }
  return "?";
}

/// The whole file. Throws InvalidInput if it is missing, not a regular file, or unreadable.
std::string load_file(const std::filesystem::path& file) {
  const std::string name = file.string();
  std::error_code ec;
  const auto status = std::filesystem::status(file, ec);
  if (status.type() == std::filesystem::file_type::not_found)
    detail::fail_in_file(name, "no such file");
  if (ec) detail::fail_in_file(name, "cannot be accessed (" + ec.message() + ")");
  if (std::filesystem::is_directory(status))
    detail::fail_in_file(name, "is a directory, not a mesh file");
  std::ifstream in(file, std::ios::binary);
  if (!in) detail::fail_in_file(name, "cannot be opened for reading");
  std::ostringstream bytes;
  bytes << in.rdbuf();
  if (in.bad()) detail::fail_in_file(name, "read error");
  return std::move(bytes).str();
}

bool only_whitespace(const std::string& text) {
  return std::all_of(text.begin(), text.end(),
                     [](char c) { return std::isspace(static_cast<unsigned char>(c)) != 0; });
}

/// CGAL's reader for `format`, on an in-memory buffer. False if CGAL reports failure.
bool cgal_read(MeshFormat format, std::string buffer, std::vector<Point>& points,
               Polygons& polygons) {
  std::istringstream in(std::move(buffer));
  const auto quiet = CGAL::parameters::verbose(false);
  switch (format) {
    case MeshFormat::Obj:
      return CGAL::IO::read_OBJ(in, points, polygons, quiet);
    case MeshFormat::Off:
      return CGAL::IO::read_OFF(in, points, polygons, quiet);
    case MeshFormat::Ply:
      return CGAL::IO::read_PLY(in, points, polygons, quiet);
    case MeshFormat::Stl:
      return CGAL::IO::read_STL(in, points, polygons, quiet);
  }
  return false;
}

/// Scans `buffer`, prepares it for CGAL (see the file comment) and returns what it must hold.
/// For STL the vertex count is unknown (CGAL merges equal points): `vertices` is left 0.
detail::SoupCounts scan_and_prepare(MeshFormat format, std::string& buffer,
                                    const std::string& name) {
  switch (format) {
    case MeshFormat::Off: {
      const detail::OffScan scan = detail::scan_off(buffer, name);
      // Plain "OFF"/"4OFF" keeps CGAL away from its unchecked colour and texture parsing; the
      // extra numbers on each line are ignored.
      const std::string plain = scan.homogeneous ? "4OFF" : "OFF";
      buffer.replace(scan.keyword_offset, scan.keyword_size,
                     plain + std::string(scan.keyword_size - plain.size(), ' '));
      return scan.counts;
    }
    case MeshFormat::Obj: {
      const detail::ObjScan scan = detail::scan_obj(buffer, name);
      for (std::size_t at : scan.polyline_offsets) buffer[at] = '#';
      // CGAL skips from one index to the next up to a ' ', so other blanks must become spaces.
      std::replace_if(
          buffer.begin(), buffer.end(), [](char c) { return c == '\t' || c == '\v' || c == '\f'; },
          ' ');
      return scan.counts;
    }
    case MeshFormat::Ply:
      return detail::scan_ply(buffer, name);
    case MeshFormat::Stl: {
      const detail::StlCounts scan = detail::scan_stl(buffer, name);
      return {0, scan.triangles, 3 * scan.triangles};
    }
  }
  return {};
}

std::size_t corner_count(const Polygons& polygons) {
  std::size_t n = 0;
  for (const auto& p : polygons) n += p.size();
  return n;
}

}  // namespace

MeshFormat mesh_format_from_path(const std::filesystem::path& file) {
  std::string ext = file.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (ext == ".obj") return MeshFormat::Obj;
  if (ext == ".off") return MeshFormat::Off;
  if (ext == ".ply") return MeshFormat::Ply;
  if (ext == ".stl") return MeshFormat::Stl;
  throw InvalidInput(file.string() + ": unknown mesh format '" + file.extension().string() +
                     "' (expected .obj, .off, .ply or .stl)");
}

PolygonSoup read_polygon_soup(const std::filesystem::path& file) {
  const std::string name = file.string();
  std::string buffer = load_file(file);
  if (only_whitespace(buffer)) detail::fail_in_file(name, "empty file");
  const MeshFormat format = mesh_format_from_path(file);

  const detail::SoupCounts expected = scan_and_prepare(format, buffer, name);
  if (format != MeshFormat::Stl && expected.vertices == 0)
    detail::fail_in_file(name, "no vertices");
  if (expected.faces == 0) detail::fail_in_file(name, "no faces");

  std::vector<Point> points;
  Polygons polygons;
  bool ok = false;
  try {
    ok = cgal_read(format, std::move(buffer), points, polygons);
  } catch (const std::exception& e) {
    detail::fail_in_file(
        name, std::string("CGAL's ") + format_name(format) + " reader failed: " + e.what());
  }
  if (!ok)
    detail::fail_in_file(
        name, std::string("CGAL's ") + format_name(format) + " reader could not parse the file");
  const bool counts_match = (format == MeshFormat::Stl || points.size() == expected.vertices) &&
                            polygons.size() == expected.faces &&
                            corner_count(polygons) == expected.corners;
  if (!counts_match)
    detail::fail_in_file(name, std::string("CGAL's ") + format_name(format) + " reader read " +
                                   std::to_string(points.size()) + " vertices and " +
                                   std::to_string(polygons.size()) +
                                   " faces, which disagrees with the file's contents");

  PolygonSoup soup;
  soup.points.reserve(points.size());
  for (const Point& p : points) soup.points.emplace_back(p.x(), p.y(), p.z());
  soup.polygons.reserve(polygons.size());
  for (const auto& polygon : polygons)
    soup.polygons.emplace_back(polygon.begin(), polygon.end());  // size_t -> int64, 2's complement
  return soup;
}

}  // namespace specquad::mesh
