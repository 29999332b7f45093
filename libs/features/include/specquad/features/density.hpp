#pragma once
// The density field r of paper section 3.2: quad edge length ~ 1/sqrt(r). Specs, evaluation,
// scaling to min r = 1, and the wave number lambda that a target quad count implies.

#include <string>
#include <vector>

#include <Eigen/Core>

#include "specquad/features/feature_graph.hpp"

namespace specquad::features {

/// Default averaging radius of the curvature density, normalised units.
inline constexpr double kDefaultCurvatureSigma = 0.05;

/// A parsed --density value.
struct DensitySpec {
  enum class Kind { Uniform, File, FeatureDist, Sizing, Curvature };
  Kind kind = Kind::Uniform;
  std::string path;    ///< File and Sizing: a text file (one value per line) or a .npy
  double alpha = 0.0;  ///< FeatureDist: r = 1 + alpha exp(-d / sigma); Curvature: 1 + alpha kappa
  double sigma = 0.1;  ///< FeatureDist: decay length; Curvature: averaging radius (normalised)
  std::string text;    ///< the spec as given
};

/// Parses "uniform", "file:PATH", "featuredist:ALPHA[,SIGMA]", "sizing:PATH",
/// "curvature:ALPHA[,SIGMA]" (SIGMA default 0.1 for featuredist, kDefaultCurvatureSigma for
/// curvature).
/// Throws InvalidInput naming the spec and the accepted forms.
DensitySpec parse_density_spec(const std::string& spec);

/// Reads one value per input vertex from a text file (whitespace separated, '#' comments) or a
/// .npy (float64/float32, shape (n,)). Throws InvalidInput if the count is not `n` or a value is
/// not finite.
Eigen::VectorXd read_vertex_values(const std::string& file, int n);

/// Evaluates the raw density on the mesh V (#V x 3, normalised), F. `input_vertex` (#V) maps each
/// vertex to its index in the input file (for File/Sizing specs); `n_input_vertices` is the
/// input's vertex count. Throws InvalidInput if any value is non-positive, NaN, or the file has
/// the wrong size.
Eigen::VectorXd evaluate_density(const DensitySpec& spec, const Eigen::MatrixXd& V,
                                 const Eigen::MatrixXi& F, const FeatureGraph& features,
                                 const Eigen::VectorXi& input_vertex, int n_input_vertices);

/// Scales r in place so min r = 1 and returns the factor applied.
double scale_to_unit_min(Eigen::VectorXd& r);

/// Approximate geodesic distance from every vertex to the nearest seed vertex (fast marching on
/// the triangle mesh, Dijkstra-ordered, with planar triangle updates). Unreachable vertices get
/// +infinity. V in any units; the result is in the same units.
Eigen::VectorXd geodesic_distance(const Eigen::MatrixXd& V, const Eigen::MatrixXi& F,
                                  const std::vector<int>& seeds);

/// Integral of r over the surface with r linear on each triangle.
double density_integral(const Eigen::MatrixXd& V, const Eigen::MatrixXi& F,
                        const Eigen::VectorXd& r);

/// lambda = -N * pi^2 / integral(r dA) (PIPELINE.md): the wave number that gives about N quads.
double lambda_for_target_quads(double n_quads, const Eigen::MatrixXd& V, const Eigen::MatrixXi& F,
                               const Eigen::VectorXd& r);

}  // namespace specquad::features
