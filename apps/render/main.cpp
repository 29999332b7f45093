// render: PNG pictures of a state or a quad mesh (the QE with its Morse-Smale complex, the
// density field, the MSC layout, the quad mesh). Reads states, writes one PNG file; it writes no
// state. See docs/DESIGN.md ("Pictures").

#include <CLI/CLI.hpp>

#include <cstdio>
#include <regex>

#include "display_mesh.hpp"
#include "scenes.hpp"
#include "specquad/core/cli_checks.hpp"
#include "specquad/core/errors.hpp"
#include "specquad/core/log.hpp"
#include "specquad/core/phase_timer.hpp"
#include "specquad/core/stage_main.hpp"
#include "specquad/quadmesh/quad_mesh.hpp"
#include "specquad/render/png_io.hpp"

using namespace specquad;
using namespace specquad::render_app;

namespace {

struct Args {
  std::string in, mesh, what, out, view = "auto", size = "1000x800", label, up = "z";
  int supersample = 2;
};

/// "WxH" with both in [16, 4096]; throws InvalidInput naming --size otherwise.
std::pair<int, int> parse_size(const std::string& text) {
  std::smatch m;
  if (std::regex_match(text, m, std::regex(R"((\d{1,5})x(\d{1,5}))"))) {
    const int w = std::stoi(m[1]), h = std::stoi(m[2]);
    if (w >= 16 && h >= 16 && w <= 4096 && h <= 4096) return {w, h};
  }
  throw InvalidInput("--size: '" + text + "' is not WxH with W and H in [16, 4096] pixels");
}

std::optional<render::View> parse_view_option(const std::string& text) {
  if (text == "auto") return std::nullopt;
  if (auto v = render::parse_view(text)) return v;
  throw InvalidInput("--view: '" + text +
                     "' is not auto, top, bottom, front, back, left, right, iso, three-quarter "
                     "or AZIMUTH,ELEVATION in degrees (elevation in [-90, 90])");
}

void require_stage(const store::StateReader& s, std::initializer_list<const char*> stages,
                   const std::string& what) {
  for (const char* st : stages)
    if (s.stage() == st) return;
  std::string list;
  for (const char* st : stages) list += (list.empty() ? "" : ", ") + std::string(st);
  throw InvalidInput(s.dir().string() + ": the state is from " + s.stage() + "; --what " + what +
                     " needs one from " + list);
}

Picture state_picture(const Args& a, Context& c) {
  const store::StateReader state(a.in);
  c.model = model_name(state);
  c.lambda = find_lambda(state);
  if (a.what == "quad") {
    if (!state.has_output("Q"))
      throw InvalidInput(
          a.in + ": the " + state.stage() +
          " state has no quad mesh (Q); --what quad needs a subdivide state or --mesh");
    return quad_picture(from_quad_mesh(quadmesh::read_quad_arrays(state)), c);
  }
  const Surface s = read_surface(prep_of(state));
  if (a.what == "density") return density_picture(s, c);
  if (a.what == "msc") {
    require_stage(state, {"extract-msc"}, a.what);
    return msc_picture(s, read_complex(state), c);
  }
  require_stage(state, {"solve-qe", "enhance-vibration", "extract-msc"}, a.what);
  const Eigen::VectorXd f = read_f(state, s.V.rows());
  if (state.stage() != "extract-msc") return qe_picture(s, f, nullptr, c);
  const Complex k = read_complex(state);
  return qe_picture(s, f, &k, c);
}

void run(const Args& a) {
  PhaseTimer timer("render");
  const auto [w, h] = parse_size(a.size);
  render::RenderOptions o;
  o.width = w, o.height = h, o.view = parse_view_option(a.view), o.supersample = a.supersample;
  o.up = a.up.at(0);
  Context c{"", std::nullopt, a.label, w, h};
  if (a.in.empty() == a.mesh.empty()) throw InvalidInput("give exactly one of --in and --mesh");
  if (!a.mesh.empty() && a.what != "quad") throw InvalidInput("--mesh: only with --what quad");
  timer.start("read");
  Picture p;
  if (!a.mesh.empty()) {
    // A mesh inside a state (an msc state's layout.obj) is named after the state's model.
    const std::filesystem::path dir = std::filesystem::absolute(a.mesh).parent_path();
    c.model = std::filesystem::exists(dir / "manifest.json")
                  ? dir.parent_path().filename().string()
                  : std::filesystem::path(a.mesh).stem().string();
    p = quad_picture(read_obj(a.mesh), c);
  } else {
    p = state_picture(a, c);
  }
  timer.start("render");
  const render::Image image = compose(p, o);
  timer.start("write");
  render::write_png(a.out, image);
  timer.stop();
  log_info("render: wrote " + a.out + " (" + std::to_string(w) + "x" + std::to_string(h) + ")");
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "render: a PNG picture of a state or a quad mesh. --what qe: f as a diverging colour map "
      "(blue negative, white 0, red positive, saturating at the 99th percentile of |f|), with the "
      "Morse-Smale arcs and "
      "nodes (minima cyan, saddles green, maxima yellow) when the input is an msc state; density: "
      "the prep state's r as a sequential colour map with a colour bar; msc: the complex's cells "
      "in pastel colours with arcs and nodes; quad: grey faces, black edges, boundary/feature "
      "curves red, irregular vertices marked (valence 3 blue, 5+ orange). Orthographic, "
      "z-buffered; "
      "labels (model, lambda, counts) in the top-left corner.",
      "render"};
  Args a;
  app.add_option("--in", a.in,
                 "Input state: solve-qe, enhance-vibration or extract-msc for qe; any state with a "
                 "prep-features state upstream (or one) for density; extract-msc for msc; a state "
                 "with the quad mesh arrays (subdivide) for quad");
  app.add_option(
      "--mesh", a.mesh,
      "Instead of --in, with --what quad: a polygon OBJ file (e.g. an msc state's "
      "layout.obj); its boundary edges and sharp edges (over 30 degrees) are drawn as curves");
  app.add_option("--what", a.what, "What to draw: qe, density, msc or quad")
      ->required()
      ->check(CLI::IsMember({"qe", "density", "msc", "quad"}));
  app.add_option("--out", a.out, "Output PNG file (overwritten)")->required();
  app.add_option(
         "--view", a.view,
         "View direction: auto (top for planar inputs, three-quarter otherwise), top, "
         "bottom, front, back, left, right, iso (= three-quarter: azimuth 35, elevation 30) "
         "or AZIMUTH,ELEVATION in degrees (0,0 looks along +y; z is up)")
      ->capture_default_str();
  app.add_option("--up", a.up,
                 "The model's up axis: z (CAD parts), y (most scans and graphics models) or x; "
                 "--view is read with that axis up")
      ->capture_default_str()
      ->check(CLI::IsMember({"x", "y", "z"}));
  app.add_option("--size", a.size, "Picture size WxH in pixels, each in [16, 4096]")
      ->capture_default_str();
  app.add_option("--label", a.label,
                 "An extra line of text under the corner labels (default none)");
  app.add_option("--supersample", a.supersample,
                 "Anti-aliasing: samples per pixel along each axis, in [1, 4] (lowered "
                 "automatically when the "
                 "framebuffer would exceed 16 million samples)")
      ->capture_default_str()
      ->check(cli::closed(1, 4, "samples per pixel along each axis"));
  add_common_options(app);
  return stage_main(app, argc, argv, [&] { run(a); });
}
