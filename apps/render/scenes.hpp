#pragma once
// The four pictures as scenes with labels: qe (diverging map of f, the complex on top if there is
// one), density (sequential map of r with a colour bar), msc (cells in pastel colours, arcs,
// nodes) and quad (grey faces, black edges, red curves, irregular vertices).
//
// f's colours span +-(99th percentile of |f|), saturating beyond (the colour bar says so).
// Colours: arcs near-black; nodes minima cyan, saddles green, maxima yellow (each with a dark
// outline, chosen to stand out on both ends of the diverging map); quad mesh irregular vertices
// blue (valence 3, or boundary 2) and orange (valence 5+, or boundary 4+).

#include <optional>
#include <string>

#include "display_mesh.hpp"
#include "picture.hpp"
#include "state_inputs.hpp"

namespace specquad::render_app {

/// What the labels say about the input, and the picture size the line widths adapt to.
struct Context {
  std::string model;
  std::optional<double> lambda;
  std::string extra_label;  ///< --label, empty for none
  int width = 1000, height = 800;
};

/// The QE picture; `complex` adds arcs and nodes.
Picture qe_picture(const Surface& s, const Eigen::VectorXd& f, const Complex* complex,
                   const Context& c);
/// The density picture with its colour bar.
Picture density_picture(const Surface& s, const Context& c);
/// The MSC layout picture: cells coloured so that touching cells differ.
Picture msc_picture(const Surface& s, const Complex& complex, const Context& c);
/// The quad mesh picture.
Picture quad_picture(const DisplayMesh& m, const Context& c);

/// Cell colours (indices into render::pastel) such that cells touching at a vertex or across a
/// sector edge differ where the palette allows; deterministic (greedy in cell order).
std::vector<int> cell_colors(const Eigen::MatrixXi& F, const std::vector<int>& sector_cell,
                             int n_cells);

}  // namespace specquad::render_app
