// Gmsh itself loads the exported .msh: `gmsh -check` finds it coherent, and the mesh gmsh saves
// again has the same quads, curve lines, corner points, physical groups and entities.
//
// Hidden from test discovery ([.gmsh]); CMakeLists.txt registers it as its own ctest with a
// timeout. It fails when gmsh is not installed.

#include <catch2/catch.hpp>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "msh_reader.hpp"
#include "specquad/quadmesh/quad_export.hpp"
#include "specquad/testing/testing.hpp"

using namespace specquad;
using namespace specquad::quadmesh::test;

namespace {

std::string read_text(const std::filesystem::path& file) {
  std::ifstream in(file);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

bool gmsh_installed() {
  return std::system("command -v gmsh > /dev/null 2>&1") == 0;
}

/// Runs gmsh headless (no display, no popups, killed after 60 s) with `args`; its output goes to
/// `log`. True if it exited 0.
bool run_gmsh(const std::string& args, const std::filesystem::path& log) {
  const std::string cmd =
      "env -u DISPLAY timeout 60 gmsh -nopopup " + args + " > '" + log.string() + "' 2>&1";
  return std::system(cmd.c_str()) == 0;
}

/// The words of two $Entities sections match, numbers to 1e-15 (gmsh writes 16 digits).
bool same_entities(const std::vector<std::string>& a, const std::vector<std::string>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    const auto wa = words_of(a[i]), wb = words_of(b[i]);
    if (wa.size() != wb.size()) return false;
    for (std::size_t k = 0; k < wa.size(); ++k)
      if (std::abs(std::stod(wa[k]) - std::stod(wb[k])) > 1e-15) return false;
  }
  return true;
}

/// Writes `mesh` as .msh, checks it with gmsh, has gmsh save it again and reads that back.
Msh through_gmsh(const quadmesh::QuadMesh& mesh, const testing::ScratchDir& dir) {
  if (!gmsh_installed()) FAIL("gmsh not found: run scripts/install-deps.sh");
  const std::string in = (dir / "quad.msh").string(), out = (dir / "round.msh").string();
  testing::write_text(in, quadmesh::quad_msh(mesh));
  const bool checked = run_gmsh("-check '" + in + "'", dir / "check.log");
  INFO("gmsh -check:\n" << read_text(dir / "check.log"));
  REQUIRE(checked);
  CHECK_THAT(read_text(dir / "check.log"), !Catch::Contains("Error"));
  const bool saved =
      run_gmsh("'" + in + "' -save -format msh41 -o '" + out + "'", dir / "save.log");
  INFO("gmsh -save:\n" << read_text(dir / "save.log"));
  REQUIRE(saved);
  CHECK_THAT(read_text(dir / "save.log"), !Catch::Contains("Error"));
  return read_msh(read_text(out));
}

}  // namespace

TEST_CASE("gmsh loads the grid's msh and saves the same mesh and groups", "[.gmsh]") {
  testing::ScratchDir dir("quad-msh-gmsh");
  const quadmesh::QuadMesh mesh = grid_with_feature();
  const Msh ours = read_msh(quadmesh::quad_msh(mesh));
  const Msh back = through_gmsh(mesh, dir);
  CHECK(count_type(back, 3) == 6);
  CHECK(count_type(back, 1) == 12);
  CHECK(count_type(back, 15) == 4);
  CHECK(back.nodes.size() == 12);
  CHECK(back.physical_names == ours.physical_names);
  CHECK(back.physical_names.size() == 7);
  CHECK(same_entities(back.sections.at("$Entities"), ours.sections.at("$Entities")));
  for (const auto& [tag, node] : back.nodes) {
    CHECK(node.dim == ours.nodes.at(tag).dim);
    CHECK(node.entity == ours.nodes.at(tag).entity);
  }
}

TEST_CASE("gmsh loads the msh of a mesh without curves or corners", "[.gmsh]") {
  testing::ScratchDir dir("quad-msh-gmsh-plain");
  const Msh back = through_gmsh(grid_without_curves(), dir);
  CHECK(count_type(back, 3) == 6);
  CHECK(back.elements.size() == 6);
  CHECK(back.physical_names.size() == 1);
}
