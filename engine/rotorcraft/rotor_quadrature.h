#pragma once
// The main rotor's quadrature over the disc (issue 9: a cheaper rule than 16 x 10 midpoints, chosen in
// the aircraft file). main_rotor.h integrates blade-element loads as
//   sum_k sum_j (N_b / N_psi) dF(r_j, psi_k) w_j,
// the azimuth sum being the disc average of the blades' loads (exact for harmonics below N_psi per
// rev, so 8 points already integrate the 0..7/rev content of the products of the 1/rev flapping,
// pitch and inflow exactly), the radial sum a midpoint or a Gauss-Legendre rule (exact for
// polynomials in r of degree 2 n - 1: the loads are close to polynomials of low degree inside the
// lifting span). The tip-loss edge B R is a kink in the radial integrand: the midpoint rule lets the
// element across it lift over its share; the Gauss rule puts its nodes inside the lifting span and
// one drag-only midpoint beyond it, so that no node straddles the kink.
#include <string>

namespace deckwake::rotorcraft {

/// How the main rotor's blade-element loads are integrated over the disc (main_rotor.h; aircraft file
/// `main_rotor.quadrature`, docs/aircraft_format.md). Azimuth: `azimuth_points` equally spaced
/// midpoints, exact for the disc average of harmonics below azimuth_points per rev. Radius:
/// `radial_points` midpoints over root cutout to tip, the element at the tip-loss radius B R lifting
/// over its share (the default, 16 x 10), or Gauss-Legendre points over the lifting span (root to
/// B R) plus one drag-only midpoint over B R to R when B < 1. The nodes are computed once at load.
struct RotorQuadrature {
  enum class RadialRule { kMidpoint, kGauss };
  static constexpr int kMaxAzimuthPoints = 64, kMaxRadialNodes = 17;
  RadialRule radial_rule = RadialRule::kMidpoint;
  int azimuth_points = 16, radial_points = 10;
  // Derived (MakeRotorQuadrature): the nodes the rotor loop visits.
  int radial_nodes = 0;                     ///< radial_points, plus the drag-only tip node (Gauss, B < 1)
  double cos_psi[kMaxAzimuthPoints] = {}, sin_psi[kMaxAzimuthPoints] = {};  ///< at psi_k = 2 pi (k + 1/2) / azimuth_points
  double r_m[kMaxRadialNodes] = {};         ///< [m] node radius from the hub centre
  double width_m[kMaxRadialNodes] = {};     ///< [m] span the node stands for (its weight)
  double lifting[kMaxRadialNodes] = {};     ///< [-] share of the node's span that carries lift (tip loss)
};

/// Fills the nodes of `q` from its rule and counts for a blade lifting from `root_cutout_m` to
/// `tip_loss_factor` x `radius_m` (set-up only). Counts: azimuth 4..64, radial 1..16 (the aircraft
/// loader checks them with the file's field names).
void MakeRotorQuadrature(RotorQuadrature& q, double radius_m, double root_cutout_m, double tip_loss_factor);

/// "midpoint 16 x 10" / "gauss 8 x 5": the rule and point counts (azimuth x radial), as the benchmark names them.
std::string RotorQuadratureName(const RotorQuadrature& q);

}  // namespace deckwake::rotorcraft
