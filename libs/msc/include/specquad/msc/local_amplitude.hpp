#pragma once
// The local amplitude of a quasi-eigenfunction, for persistence relative to it. A QE's amplitude
// is far from uniform on organic shapes (it gathers where the boundary conditions drive it), so a
// persistence threshold relative to the global range of f removes every critical point where f is
// small and leaves cells many wavelengths wide there (docs/DESIGN.md, "Local persistence").

#include <Eigen/Core>

#include "specquad/msc/discrete_gradient.hpp"

namespace specquad::msc {

/// Per vertex: max |f| over the vertices within `rings` edge rings (a dilation of |f| over about
/// one wavelength), divided by its maximum over the mesh and clamped below at `floor` (in (0, 1]).
/// All ones if f is zero everywhere.
Eigen::VectorXd relative_local_amplitude(const MeshComplex& c, const Eigen::VectorXd& f, int rings,
                                         double floor);

/// The number of edge rings that spans one wavelength 2 pi / sqrt(-lambda) at the mesh's mean edge
/// length (V, the mesh's coordinates), at least 1 and at most `max_rings`.
int wavelength_rings(const MeshComplex& c, const Eigen::MatrixXd& V, double lambda,
                     int max_rings = 64);

}  // namespace specquad::msc
