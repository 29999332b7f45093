#pragma once
// A tiny ASCII OFF reader for the features tests (the examples are plain "OFF / V F 0 / x y z /
// 3 i j k" files), so these tests do not depend on libs/mesh's readers.

#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>

#include <Eigen/Core>

#include "specquad/testing/testing.hpp"

namespace specquad::features::test_support {

struct OffMesh {
  Eigen::MatrixXd V;  ///< #V x 3
  Eigen::MatrixXi F;  ///< #F x 3
};

/// Reads a triangle-only ASCII OFF file; throws std::runtime_error on anything else.
inline OffMesh load_off(const std::filesystem::path& file) {
  std::ifstream in(file);
  std::string magic;
  int nv = 0, nf = 0, ne = 0;
  if (!(in >> magic >> nv >> nf >> ne) || magic != "OFF")
    throw std::runtime_error(file.string() + ": not an OFF file");
  OffMesh m;
  m.V.resize(nv, 3);
  m.F.resize(nf, 3);
  for (int v = 0; v < nv; ++v)
    if (!(in >> m.V(v, 0) >> m.V(v, 1) >> m.V(v, 2)))
      throw std::runtime_error(file.string() + ": truncated vertex list");
  for (int f = 0; f < nf; ++f) {
    int k = 0;
    if (!(in >> k >> m.F(f, 0) >> m.F(f, 1) >> m.F(f, 2)) || k != 3)
      throw std::runtime_error(file.string() + ": face " + std::to_string(f) +
                               " is not a triangle");
  }
  return m;
}

/// Scales and translates V to fit the box [-1,1]^3 (largest half extent 1), as prep-features does.
inline void normalise_to_unit_box(Eigen::MatrixXd& V) {
  const Eigen::RowVector3d lo = V.colwise().minCoeff(), hi = V.colwise().maxCoeff();
  const Eigen::RowVector3d centre = 0.5 * (lo + hi);
  const double half = 0.5 * (hi - lo).maxCoeff();
  V = (V.rowwise() - centre) / half;
}

/// examples/<model>/<model>.off, optionally normalised to [-1,1]^3.
inline OffMesh load_example(const std::string& model, bool normalise) {
  OffMesh m = load_off(specquad::testing::example_mesh(model));
  if (normalise) normalise_to_unit_box(m.V);
  return m;
}

}  // namespace specquad::features::test_support
