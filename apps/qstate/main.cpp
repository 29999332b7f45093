// qstate: look into a state directory (PIPELINE.md, "States").
//   qstate info DIR          summary of the manifest
//   qstate verify DIR        re-hash every output and input; exit 2 if anything changed
//   qstate vtu DIR OUT.vtu   the mesh with the state's arrays, for ParaView

#include <string>

#include "qstate.hpp"
#include "specquad/core/stage_main.hpp"

int main(int argc, char** argv) {
  CLI::App app("Inspect a specquad state directory: summary, integrity check, VTU export.",
               "qstate");
  specquad::add_common_options(app);
  app.require_subcommand(1);

  std::string dir;
  std::string out;
  CLI::App* info = app.add_subcommand(
      "info",
      "Print the state's stage, tool version, command line, parameters, inputs, outputs (name, "
      "format, dtype, shape, size on disk), timings in seconds, peak memory in MiB and metrics.");
  info->add_option("DIR", dir, "State directory (holds manifest.json)")->required();

  CLI::App* verify = app.add_subcommand(
      "verify",
      "Re-hash (SHA-256) every output file and every recorded input (input files, input-state "
      "manifests and the upstream files recorded with them). Prints 'ok: N files verified' and "
      "exits 0, or prints one line per changed or missing file and exits 2.");
  verify->add_option("DIR", dir, "State directory (holds manifest.json)")->required();

  CLI::App* vtu = app.add_subcommand(
      "vtu",
      "Write the state's mesh as a VTK XML UnstructuredGrid (ASCII). The mesh is V.npy and F.npy "
      "of the state itself or, if it has none, of the nearest upstream state that has both. "
      "Every .npy array of this state whose first dimension is #V becomes point data, #F cell "
      "data (#V first when #V == #F); other arrays are skipped (listed with --verbose). When the "
      "mesh comes from upstream, that state's density r is added as point data. Exit 2 if no "
      "mesh is found. For an msc state, the complex's nodes and arcs also go to OUT's siblings "
      "<stem>.nodes.vtu and <stem>.arcs.vtu.");
  vtu->add_option("DIR", dir, "State directory (holds manifest.json)")->required();
  vtu->add_option("OUT", out, "Output .vtu file (overwritten)")->required();

  return specquad::stage_main(app, argc, argv, [&] {
    if (*info) specquad::qstate::print_info(dir);
    if (*verify) specquad::qstate::verify(dir);
    if (*vtu) specquad::qstate::export_vtu(dir, out);
  });
}
