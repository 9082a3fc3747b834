#include "engine/rotorcraft/rotor_quadrature.h"

#include <algorithm>
#include <cmath>

#include "engine/core/demand.h"
#include "engine/core/units.h"
#include "engine/core/vector_math.h"

namespace deckwake::rotorcraft {
namespace {

// Gauss-Legendre nodes x_i and weights w_i on [-1, 1] for n points: the roots of P_n by Newton's
// iteration from Tricomi's estimate cos(pi (i + 3/4) / (n + 1/2)), w_i = 2 / ((1 - x^2) P_n'(x)^2)
// (Abramowitz and Stegun 25.4.29).
void GaussLegendre(int n, double* x, double* w) {
  for (int i = 0; i < n; ++i) {
    double z = std::cos(units::kPi * (i + 0.75) / (n + 0.5)), dp = 0;
    for (int iteration = 0; iteration < 100; ++iteration) {
      double p0 = 1, p1 = z;  // P_0, P_1, then the recurrence (k + 1) P_{k+1} = (2k + 1) z P_k - k P_{k-1}
      for (int k = 1; k < n; ++k) {
        const double p2 = ((2.0 * k + 1.0) * z * p1 - k * p0) / (k + 1.0);
        p0 = p1;
        p1 = p2;
      }
      dp = n * (z * p1 - p0) / (z * z - 1.0);
      const double step = p1 / dp;
      z -= step;
      if (std::abs(step) < 1e-16) break;
    }
    x[i] = -z;  // increasing
    w[i] = 2.0 / ((1.0 - z * z) * dp * dp);
  }
}

}  // namespace

void MakeRotorQuadrature(RotorQuadrature& q, double radius_m, double root_cutout_m, double tip_loss_factor) {
  DECKWAKE_DEMAND(q.azimuth_points >= 4 && q.azimuth_points <= RotorQuadrature::kMaxAzimuthPoints);
  DECKWAKE_DEMAND(q.radial_points >= 1 && q.radial_points <= RotorQuadrature::kMaxRadialNodes - 1);
  DECKWAKE_DEMAND(root_cutout_m < tip_loss_factor * radius_m && tip_loss_factor <= 1);
  // The project's own sine and cosine, as the rotor used before the nodes were tabulated: the
  // default rule's loads are unchanged bit for bit.
  for (int k = 0; k < q.azimuth_points; ++k) {
    const double psi = 2.0 * units::kPi * (k + 0.5) / q.azimuth_points;
    q.cos_psi[k] = math::Cos(psi);
    q.sin_psi[k] = math::Sin(psi);
  }
  const double R = radius_m, tip_loss_m = tip_loss_factor * R;
  if (q.radial_rule == RotorQuadrature::RadialRule::kMidpoint) {
    const double dr = (R - root_cutout_m) / q.radial_points;
    q.radial_nodes = q.radial_points;
    for (int j = 0; j < q.radial_points; ++j) {
      q.r_m[j] = root_cutout_m + (j + 0.5) * dr;
      q.width_m[j] = dr;
      // Tip loss: the element lifts over its share of the lifting span (up to B R), continuous in B.
      q.lifting[j] = std::clamp((tip_loss_m - (q.r_m[j] - 0.5 * dr)) / dr, 0.0, 1.0);
    }
    return;
  }
  double x[RotorQuadrature::kMaxRadialNodes], w[RotorQuadrature::kMaxRadialNodes];
  GaussLegendre(q.radial_points, x, w);
  const double half_span = 0.5 * (tip_loss_m - root_cutout_m), centre = 0.5 * (tip_loss_m + root_cutout_m);
  for (int j = 0; j < q.radial_points; ++j) {
    q.r_m[j] = centre + half_span * x[j];
    q.width_m[j] = half_span * w[j];
    q.lifting[j] = 1;
  }
  q.radial_nodes = q.radial_points;
  if (tip_loss_m < R) {  // the tip beyond B R: profile drag only
    q.r_m[q.radial_nodes] = 0.5 * (tip_loss_m + R);
    q.width_m[q.radial_nodes] = R - tip_loss_m;
    q.lifting[q.radial_nodes] = 0;
    ++q.radial_nodes;
  }
}

std::string RotorQuadratureName(const RotorQuadrature& q) {
  return std::string(q.radial_rule == RotorQuadrature::RadialRule::kGauss ? "gauss " : "midpoint ") + std::to_string(q.azimuth_points) +
         " x " + std::to_string(q.radial_points);
}

}  // namespace deckwake::rotorcraft
