#pragma once
// The spatial correlation model of the turbulence (seed 001; fitted by fits/spatial_correlation.h): a
// separable exponential per component,
//   rho_c(d) = exp(-|d_x| / L_cx - |d_y| / L_cy - |d_z| / L_cz),
// positive definite for any set of points (a product of one-dimensional exponential kernels, each
// positive definite), so its matrix at a helicopter's element points always has a Cholesky factor.
#include <array>
#include <cmath>

#include "engine/core/vec3.h"

namespace deckwake::turbulence {

struct CorrelationModel {
  std::array<std::array<double, 3>, 3> length_m{};  ///< [m] [component u, v, w in S][axis x, y, z in S], > 0

  double Rho(int component, const Vec3d& d_S) const {
    double exponent = 0;
    for (int a = 0; a < 3; ++a) exponent += std::abs(d_S[a]) / length_m[component][a];
    return std::exp(-exponent);
  }
};

}  // namespace deckwake::turbulence
