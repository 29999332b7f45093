#pragma once
// What the pictures read from states: the prep surface, f, the Morse-Smale complex, and the label
// facts (model name, lambda).

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "specquad/store/state.hpp"

namespace specquad::render_app {

/// The prep state's surface (normalised coordinates) and its curves.
struct Surface {
  Eigen::MatrixXd V;            ///< #V x 3
  Eigen::MatrixXi F;            ///< #F x 3
  Eigen::VectorXd r;            ///< #V density
  Eigen::MatrixXi curve_edges;  ///< #C x 2 boundary and feature edges
};

/// The msc state's nodes, arcs and cells.
struct Complex {
  Eigen::MatrixXd node_position;                   ///< #N x 3
  std::vector<int> node_type;                      ///< 0 min, 1 saddle, 2 max
  std::vector<std::vector<Eigen::Vector3d>> arcs;  ///< polylines, saddle first
  std::vector<int> arc_descending;                 ///< 1 for saddle-to-minimum arcs
  std::vector<int> sector_cell;                    ///< 6 #F
  int n_cells = 0;
};

/// The prep-features state `state` is or builds on; throws InvalidInput if there is none.
store::StateReader prep_of(const store::StateReader& state);
/// Reads V, F, r, curve_edges of a prep state.
Surface read_surface(const store::StateReader& prep);
/// Reads f (#V) of a qe, vib or msc state; throws InvalidInput if its length is not `n_vertices`.
Eigen::VectorXd read_f(const store::StateReader& state, Eigen::Index n_vertices);
/// Reads the complex of an msc state.
Complex read_complex(const store::StateReader& msc);

/// The model's name: the name of the directory holding the state (out/<model>/<stage>).
std::string model_name(const store::StateReader& state);
/// The metric "lambda" of the state or the nearest upstream state that records one.
std::optional<double> find_lambda(const store::StateReader& state);

}  // namespace specquad::render_app
