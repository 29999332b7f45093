// mesh-report: the quality report (docs/QUALITY.md) of a quad mesh against its input surface.
// Reads a subdivide state (the prep state found upstream) or a foreign OBJ plus a prep state;
// writes report.json (schemas/report.schema.json) and prints the headline figures.

#include <cstdio>
#include <optional>

#include <CLI/CLI.hpp>

#include "specquad/core/errors.hpp"
#include "specquad/core/log.hpp"
#include "specquad/core/phase_timer.hpp"
#include "specquad/core/stage_main.hpp"
#include "specquad/report/quality_report.hpp"
#include "specquad/report/read_polygon_obj.hpp"
#include "specquad/report/snap_to_curves.hpp"
#include "specquad/store/sha256.hpp"
#include "write_report.hpp"

using namespace specquad;
using Json = nlohmann::ordered_json;

namespace {

struct Paths {
  std::string in, mesh, prep, out;
};

/// What the report is computed from.
struct Loaded {
  quadmesh::QuadMesh quads;
  report::Polygons non_quads;
  report::SurfaceReference surface;
  Json inputs = Json::array();
};

Json state_input(const std::string& name, const store::StateReader& s) {
  return Json{{"name", name},
              {"kind", "state"},
              {"path", s.dir().string()},
              {"stage", s.stage()},
              {"sha256", s.manifest_sha256()}};
}

store::StateReader open_prep(const std::string& dir) {
  store::StateReader prep(dir);
  if (prep.stage() != "prep-features")
    throw InvalidInput(dir + ": is a " + prep.stage() + " state, expected prep-features");
  return prep;
}

Loaded load_state(const Paths& p) {
  const store::StateReader quad(p.in);
  if (!quad.has_output("Q"))
    throw InvalidInput(p.in + ": is a " + quad.stage() +
                       " state without quad arrays (V, Q, ...), expected a subdivide state");
  const std::optional<store::StateReader> prep = quad.find_upstream("prep-features");
  if (!prep) throw InvalidInput(p.in + ": no prep-features state upstream of it");
  Loaded l;
  l.quads = quadmesh::read_quad_arrays(quad);
  l.surface = report::read_surface_reference(*prep);
  l.inputs.push_back(state_input("quad", quad));
  l.inputs.push_back(state_input("prep", *prep));
  return l;
}

Loaded load_obj(const Paths& p) {
  report::PolygonObj obj = report::read_polygon_obj(p.mesh);
  const store::StateReader prep = open_prep(p.prep);
  Loaded l;
  l.surface = report::read_surface_reference(prep);
  l.quads = std::move(obj.quads);
  l.non_quads = std::move(obj.non_quads);
  l.quads.curve_kind = l.surface.curve_kind;
  l.quads.corners = report::snap_corners(l.quads.V, l.surface.V, l.surface.corners);
  l.quads.vertex_curve = report::snap_curve_vertices(
      l.quads.V, report::mesh_edges(report::all_faces(l.quads.Q, l.non_quads)), l.surface);
  l.inputs.push_back(Json{{"name", "mesh"},
                          {"kind", "file"},
                          {"path", p.mesh},
                          {"sha256", store::sha256_file(p.mesh)}});
  l.inputs.push_back(state_input("prep", prep));
  return l;
}

Json timings_json(const PhaseTimer& timer, const report::QualityReport& r) {
  Json t = Json::object();
  for (const auto& [phase, seconds] : timer.phases()) t[phase] = seconds;
  for (const auto& [group, seconds] : r.timings) t[group] = seconds;
  t["total"] = timer.total_seconds();
  return t;
}

void run(const Paths& p, const std::string& command) {
  if (p.in.empty() == p.mesh.empty())
    throw InvalidInput("give either --in QUAD_STATE or --mesh FILE.obj --prep PREP_STATE");
  if (!p.mesh.empty() && p.prep.empty()) throw InvalidInput("--mesh needs --prep PREP_STATE");
  PhaseTimer timer("mesh-report");
  timer.start("read");
  Loaded l = p.in.empty() ? load_obj(p) : load_state(p);
  timer.start("report");
  const report::QualityReport r = report::quality_report(l.quads, l.surface, l.non_quads);
  timer.stop();
  const Json doc{{"tool_version", SPECQUAD_VERSION},
                 {"command", command},
                 {"inputs", l.inputs},
                 {"metrics", report::to_json(r)},
                 {"timings", timings_json(timer, r)}};
  apps::write_json_atomically(p.out, doc);
  if (verbosity() != Verbosity::Quiet) std::fputs(report::summary_table(r).c_str(), stdout);
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "mesh-report: the quality report of a quad mesh against its input surface "
      "(docs/QUALITY.md): counts, valences and singularities, scaled Jacobian, angles, aspect "
      "ratio, two-sided Hausdorff distance, feature alignment, size fidelity. Writes report.json "
      "and prints the headline figures.",
      "mesh-report"};
  Paths paths;
  app.add_option("--in", paths.in,
                 "Input subdivide state (its prep-features state is found upstream)");
  app.add_option("--mesh", paths.mesh,
                 "A foreign quad(-dominant) OBJ in the input's coordinates (instead of --in)")
      ->check(CLI::ExistingFile);
  app.add_option("--prep", paths.prep, "The prep-features state the --mesh is judged against");
  app.add_option("--out", paths.out, "report.json to write (atomically)")->required();
  add_common_options(app);
  return stage_main(app, argc, argv, [&] { run(paths, command_line(argc, argv)); });
}
