#pragma once
// Tail rotor: a teetering rotor without cyclic, quasi-static (its flapping is much faster than the
// main rotor's, seed 001), with uniform inflow from momentum theory and the closed-form blade-element
// thrust (Padfield ch. 3, Bramwell): with sigma a / 2 and advance ratio mu,
//   C_T = (a sigma / 2) [theta0 (B^3/3 + B mu^2/2) + theta_tw (B^4/4 + B^2 mu^2/4) - (lambda_c + lambda_i) B^2/2]
//   lambda_i = C_T / (2 sqrt(mu^2 + (lambda_c + lambda_i)^2)),
// solved by a fixed number of Newton steps from the hover closed form (deterministic, and
// differentiable as written).
// Power C_P = (lambda_c + lambda_i) C_T + sigma d0 (1 + 3 mu^2) / 8.
#include <cmath>

#include "engine/core/scalar.h"
#include "engine/core/units.h"
#include "engine/core/vec3.h"
#include "engine/rotorcraft/aircraft.h"
#include "engine/rotorcraft/main_rotor.h"
#include "engine/core/vector_math.h"

namespace deckwake::rotorcraft {

template <typename T>
struct TailRotorOutput {
  Vec3<T> force_B;   ///< [N]
  Vec3<T> torque_B;  ///< [N m] reaction of the drive torque on the airframe (about the hub)
  T power;           ///< [W] drawn from the drive
  T thrust;          ///< [N] along the thrust axis
};

/// Unit thrust axis of the tail rotor in B: lateral toward the thrust side, canted up.
inline Vec3d TailRotorThrustAxis(const TailRotorParameters& t) {
  const double side = t.thrust_to_starboard ? 1.0 : -1.0;
  return {0.0, side * math::Cos(t.cant_rad), -math::Sin(t.cant_rad)};
}

/// Unit rotation vector of the tail rotor in B (right-hand rule): along the shaft, with a positive y
/// component when the top blade moves aft.
inline Vec3d TailRotorSpinAxis(const TailRotorParameters& t) {
  const Vec3d thrust = TailRotorThrustAxis(t);
  const double sign = (thrust.y > 0) == t.top_blade_aft ? 1.0 : -1.0;
  return sign * thrust;
}

/// @param air_B  air velocity relative to the tail-rotor hub, in B
template <typename T>
TailRotorOutput<T> EvaluateTailRotor(const TailRotorParameters& tp, const Vec3<T>& air_B, const T& omega_tr,
                                     const T& theta0) {
  const double rho = kSeaLevelDensity_kg_m3, R = tp.radius_m, B = tp.tip_loss_factor;
  const double sigma = tp.blade_count * tp.chord_m / (units::kPi * R);
  const Vec3d axis_d = TailRotorThrustAxis(tp);
  const Vec3<T> axis{T(axis_d.x), T(axis_d.y), T(axis_d.z)};
  const T omega_R = omega_tr * T(R);
  // Air flowing through the disc against the thrust (positive) is inflow.
  const T lambda_c = -Dot(air_B, axis) / omega_R;
  const Vec3<T> in_plane = air_B + (lambda_c * omega_R) * axis;
  const T mu2 = Dot(in_plane, in_plane) / (omega_R * omega_R);
  const T a_sigma_2 = T(tp.lift_slope_per_rad * sigma / 2.0);
  const T pitch_terms = theta0 * (T(B * B * B / 3.0) + T(B / 2.0) * mu2) +
                        T(tp.twist_rad) * (T(B * B * B * B / 4.0) + T(B * B / 4.0) * mu2);
  // Momentum balance g(lambda_i) = 2 lambda_i sqrt(mu^2 + lambda^2) - C_T(lambda_i) = 0, lambda =
  // lambda_c + lambda_i, solved by Newton from the hover closed form (which also covers reversed thrust).
  const T thrust_at_zero_inflow = a_sigma_2 * pitch_terms;
  const T inflow_slope = a_sigma_2 * T(B * B / 2.0);  // -dC_T/dlambda
  const T sign = SignOf(thrust_at_zero_inflow);
  const T magnitude = math::Sqrt(inflow_slope * inflow_slope + T(8) * sign * thrust_at_zero_inflow);
  T lambda_i = sign * (magnitude - inflow_slope) / T(4);
  for (int iteration = 0; iteration < 12; ++iteration) {
    const T lambda = lambda_c + lambda_i;
    const T root = math::Sqrt(mu2 + lambda * lambda + T(1e-10));
    const T g = T(2) * lambda_i * root - (thrust_at_zero_inflow - inflow_slope * lambda);
    using std::abs;
    T dg = T(2) * root + T(2) * lambda_i * lambda / root + inflow_slope;
    dg = Select(LessThan(abs(dg), 1e-6), SignOf(dg) * T(1e-6), dg);  // never a division by zero
    lambda_i = lambda_i - g / dg;
  }
  const T c_t = thrust_at_zero_inflow - inflow_slope * (lambda_c + lambda_i);
  const T scale = T(rho * units::kPi * R * R) * omega_R * omega_R;
  TailRotorOutput<T> out;
  out.thrust = T(tp.fin_blockage_factor) * c_t * scale;
  out.force_B = out.thrust * axis;
  const T c_p = (lambda_c + lambda_i) * c_t + T(sigma * tp.profile_drag.d0 / 8.0) * (T(1) + T(3) * mu2);
  out.power = c_p * scale * omega_R;
  // The drive turns the rotor against its air torque P / Omega; the airframe takes the reaction.
  const Vec3d spin = TailRotorSpinAxis(tp);
  out.torque_B = (-out.power / omega_tr) * Vec3<T>{T(spin.x), T(spin.y), T(spin.z)};
  return out;
}

}  // namespace deckwake::rotorcraft
