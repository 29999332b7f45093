#pragma once
// Shared helpers of the mesh tests: expected errors, procedural meshes, binary file writers.

#include <catch2/catch.hpp>

#include <array>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <string>
#include <typeinfo>
#include <vector>

#include "specquad/core/errors.hpp"
#include "specquad/mesh/mesh_io.hpp"

namespace specquad::mesh::test {

/// Runs `f`, requires it to throw exactly `E` (not a subclass, unless E is the most derived),
/// with a one-line message containing every string in `parts`; returns the message.
template <class E, class F>
std::string expect_error(F&& f, std::initializer_list<std::string> parts) {
  std::string message;
  bool thrown = false;
  try {
    f();
  } catch (const E& e) {
    thrown = true;
    message = e.what();
    INFO("message: " << message);
    CHECK(typeid(e) == typeid(E));
  } catch (const std::exception& e) {
    FAIL("threw " << typeid(e).name() << " instead: " << e.what());
  }
  if (!thrown) FAIL("no exception thrown");
  INFO("message: " << message);
  CHECK(message.find('\n') == std::string::npos);
  CHECK(!message.empty());
  for (const std::string& p : parts) CHECK(message.find(p) != std::string::npos);
  return message;
}

/// An n x n grid of unit squares in the z = 0 plane, each split into two counter-clockwise
/// triangles: (n+1)^2 vertices, 2n^2 faces, vertex (i, j) has index j (n+1) + i.
inline PolygonSoup grid_soup(int n) {
  PolygonSoup s;
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) s.points.emplace_back(i, j, 0);
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const std::int64_t a = j * (n + 1) + i, b = a + 1, c = a + n + 2, d = a + n + 1;
      s.polygons.push_back({a, b, c});
      s.polygons.push_back({a, c, d});
    }
  return s;
}

/// Bytes of a little-endian value.
template <class T>
void put_le(std::string& out, T value) {
  char b[sizeof(T)];
  std::memcpy(b, &value, sizeof(T));
  out.append(b, sizeof(T));
}

/// Bytes of a big-endian value.
template <class T>
void put_be(std::string& out, T value) {
  char b[sizeof(T)];
  std::memcpy(b, &value, sizeof(T));
  for (std::size_t i = sizeof(T); i-- > 0;) out += b[i];
}

inline void write_bytes(const std::filesystem::path& file, const std::string& bytes) {
  std::ofstream out(file, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
}

/// A binary STL of the given triangles (9 floats each), with an 80-byte header.
inline std::string binary_stl(const std::vector<std::array<float, 9>>& triangles,
                              const std::string& header = "binary STL written by a test") {
  std::string out = header;
  out.resize(80, ' ');
  put_le<std::uint32_t>(out, static_cast<std::uint32_t>(triangles.size()));
  for (const auto& t : triangles) {
    for (int k = 0; k < 3; ++k) put_le<float>(out, k == 2 ? 1.0f : 0.0f);  // normal
    for (float x : t) put_le<float>(out, x);
    put_le<std::uint16_t>(out, 0);
  }
  return out;
}

}  // namespace specquad::mesh::test
