#pragma once
// Private: the pre-scanners that run before CGAL's readers. Each walks a whole file buffer, throws
// InvalidInput "<file>:<line>: <what>" (or "<file>: <what>" for binary data) at the first thing
// that is malformed, and otherwise returns what the file holds. They exist because CGAL 5.5's
// readers crash, hang or allocate without bound on some malformed input (see read_polygon_soup.cpp)
// and because a failed CGAL read says nothing about where the file is broken.

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace specquad::mesh::detail {

/// What a well-formed file holds (corners = sum of the polygons' vertex counts).
struct SoupCounts {
  std::size_t vertices = 0;
  std::size_t faces = 0;
  std::size_t corners = 0;
};

/// ASCII OFF (OFF, COFF, NOFF, STOFF, 4OFF and combinations): header keyword, "nv nf ne", one
/// vertex per line (3 finite coordinates first, 4 for 4OFF), one face per line ("k i1 .. ik",
/// integer indices in [0, nv)); anything after the coordinates or indices (normals, colours,
/// texture coordinates) is ignored. Binary OFF, nOFF and SKEL are rejected.
struct OffScan {
  SoupCounts counts;
  std::size_t keyword_offset = 0;  ///< where the header keyword starts in the buffer
  std::size_t keyword_size = 0;    ///< its length ("COFF" = 4)
  bool homogeneous = false;        ///< 4OFF: vertices are x y z w
};
OffScan scan_off(std::string_view text, const std::string& file);

/// ASCII OBJ: 'v' lines with 3 finite coordinates, 'f' lines whose indices (before any '/') are
/// non-zero integers referring to existing vertices (negative = relative), and only statements
/// CGAL's reader knows, plus 'l' (polylines), whose offsets are returned so that the caller can
/// blank them out (CGAL rejects them; a surface mesh does not need them).
struct ObjScan {
  SoupCounts counts;
  std::vector<std::size_t> polyline_offsets;  ///< offset of the 'l' of each polyline statement
};
ObjScan scan_obj(std::string_view text, const std::string& file);

/// PLY, ASCII or binary: a header CGAL can read without crashing (vertex x/y/z as float or double,
/// face vertex_indices as a list of int or uint) and data that matches it exactly.
SoupCounts scan_ply(std::string_view text, const std::string& file);

/// STL: ASCII (solid/facet/vertex x3/endfacet/endsolid, finite coordinates) or binary (80-byte
/// header, triangle count, 50 bytes per triangle, finite coordinates). `binary` says which.
struct StlCounts {
  bool binary = false;
  std::size_t triangles = 0;
};
StlCounts scan_stl(std::string_view text, const std::string& file);

}  // namespace specquad::mesh::detail
