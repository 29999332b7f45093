#pragma once
// A picture before rendering: the scene, the corner labels and an optional colour bar; and the
// layout that puts them into one image (labels in a band at the top, the colour bar at the right,
// the scene fitted into what is left).

#include <optional>
#include <string>
#include <vector>

#include "specquad/render/colorbar.hpp"
#include "specquad/render/scene.hpp"

namespace specquad::render_app {

struct Picture {
  render::Scene scene;
  std::vector<std::string> labels;
  std::optional<render::ColorBar> bar;
};

/// Renders the picture at options.width x options.height (options.frame is set by the layout).
render::Image compose(const Picture& picture, render::RenderOptions options);

}  // namespace specquad::render_app
