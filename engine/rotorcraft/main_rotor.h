#pragma once
// Main rotor: blade-element theory integrated over the disc by a radius x azimuth quadrature
// (rotor_quadrature.h, chosen in the aircraft file), with
// multiblade flapping (second order, hinge offset and flap spring) and Pitt-Peters dynamic inflow
// (seed 001, "Flight Dynamics Simulation Model Overview", eqs. 1-2); the blade section with
// compressibility and stall (blade_section.h), hub and mast drag. Written once on the scalar type.
//
// Frames: H is the non-rotating hub frame, z down along the shaft, x forward. The rotor is computed
// in H' = H for a rotor turning counter-clockwise seen from above, and in the mirror image of H
// (y -> -y) for a clockwise rotor, so that one set of equations serves both senses. Blade azimuth
// psi is measured from the aft position in the direction of rotation; blade radial unit vector
// e_r = (-cos psi, sin psi, 0), its direction of motion e_t = (sin psi, cos psi, 0) (in H').
// Flapping beta(psi) = beta0 + beta1c cos psi + beta1s sin psi, positive up. Blade pitch
// theta(r, psi) = theta0 + theta_tw r/R + theta1s sin psi + theta1c cos psi (Padfield).
// Inflow (positive down through the disc, by Omega R): lambda0 + (r/R)(lambda_s sin psi + lambda_c cos psi),
// the uniform part cut by the ground effect (ground_effect.h) near a deck.
//
// Individual blade (rotating frame), hub rates p, q in H' (Padfield ch. 3):
//   I_b (beta'' + lambda_beta^2 Omega^2 beta) = M_aero + 2 I_b Omega (p cos psi - q sin psi),
//   lambda_beta^2 = 1 + K_beta / (I_b Omega^2) + e M_beta / I_b,
// projected on 1, cos psi, sin psi (multiblade coordinates):
//   beta0''  = -lambda^2 Omega^2 beta0 + <M_a> / I_b
//   beta1c'' = -2 Omega beta1s' - (lambda^2 - 1) Omega^2 beta1c + 2 <M_a cos psi> / I_b + 2 Omega p
//   beta1s'' = +2 Omega beta1c' - (lambda^2 - 1) Omega^2 beta1s + 2 <M_a sin psi> / I_b - 2 Omega q
// Hub moments from flapping: each blade's equivalent spring K = K_beta + e M_beta Omega^2 acts on the
// hub about its flap axis: M_hub = N_b K (-beta1s / 2, -beta1c / 2, 0) in H'.
// Pitt-Peters: [M] d(lambda)/d(Omega t) + [L]^-1 lambda = (C_T, C_s, C_c), with [L] written in hub
// axes without the wake-skew azimuth singularity at hover (docs/rotorcraft_model.md).
#include <algorithm>
#include <cmath>

#include "engine/core/demand.h"
#include "engine/core/scalar.h"
#include "engine/core/units.h"
#include "engine/core/vec3.h"
#include "engine/rotorcraft/aircraft.h"
#include "engine/rotorcraft/blade_section.h"
#include "engine/rotorcraft/quaternion.h"
#include "engine/core/vector_math.h"

namespace deckwake::rotorcraft {

inline constexpr double kSeaLevelDensity_kg_m3 = 1.225;  ///< ISA sea level

/// What the rotor sees and is given, in H' (see above).
template <typename T>
struct RotorInput {
  Vec3<T> air_velocity_H;   ///< [m/s] air relative to the hub centre (wind minus hub motion)
  Vec3<T> hub_rate_H;       ///< [rad/s] angular velocity of the hub frame
  T omega;                  ///< [rad/s] rotor speed
  T flap[3], flap_rate[3];  ///< beta0, beta1c, beta1s [rad] and rates [rad/s]
  T inflow[3];              ///< lambda0, lambda_s, lambda_c
  T inflow_perturbation[3]; ///< v_sh from the air-wake (by Omega R), added to the blades' inflow only
  T ground_effect = T(0);   ///< the ground's image term G (ground_effect.h); 0 out of ground effect
  T theta0, theta1s, theta1c;  ///< [rad]
};

template <typename T>
struct RotorOutput {
  Vec3<T> force_H;          ///< [N] on the hub, in H'
  Vec3<T> moment_H;         ///< [N m] flapping hub moments (roll, pitch), in H'
  T aero_torque;            ///< [N m] torque the air opposes to the rotation (power = torque x Omega)
  T flap_acceleration[3];   ///< [rad/s^2]
  T inflow_rate[3];         ///< [1/s]
  T thrust_coefficient;     ///< C_T along the shaft
};

template <typename T>
T RotorFlapFrequencySquared(const MainRotorParameters& r, const T& omega) {
  return T(1) + T(r.flap_spring_Nm_per_rad) / (T(r.blade_flap_inertia_kgm2) * omega * omega) +
         T(r.hinge_offset_m * r.blade_first_mass_moment_kgm / r.blade_flap_inertia_kgm2);
}

/// (I_b + e S_beta) / I_b: the blade's inertial flap moments about an offset hinge per unit of its
/// flap inertia (the gyroscopic and hub-acceleration terms; 1 without a hinge offset).
inline double FlapInertialOffsetFactor(const MainRotorParameters& r) {
  return 1.0 + r.hinge_offset_m * r.blade_first_mass_moment_kgm / r.blade_flap_inertia_kgm2;
}

/// The factor the flapping's gyroscopic and hub-acceleration terms carry: FlapInertialOffsetFactor,
/// or 1 with flap_terms.offset_in_gyroscopic_terms off (to measure it).
inline double InertialTermsOffsetFactor(const MainRotorParameters& r) {
  return r.flap_terms.offset_in_gyroscopic_terms ? FlapInertialOffsetFactor(r) : 1.0;
}

/// The coning equation's blade weight and hub heave (issue 10's minor terms), added once the
/// airframe's accelerations are known (the model's hub loads do not depend on the flap
/// accelerations, so there is no implicit loop): the apparent gravity along the shaft, g_z = (g -
/// a_hub).z_H (weight less the hub's heave acceleration, z down), pulls each blade down with the
/// moment S_beta g_z: beta0'' -= S_beta g_z / I_b. Off (for measuring its size) with
/// `flap_terms.blade_weight_and_heave` false.
///
template <typename T>
void AddApparentGravityToConing(const MainRotorParameters& rp, const T& apparent_gravity_z_H, T (&flap_acceleration)[3]) {
  if (!rp.flap_terms.blade_weight_and_heave) return;
  flap_acceleration[0] -= T(rp.blade_first_mass_moment_kgm / rp.blade_flap_inertia_kgm2) * apparent_gravity_z_H;
}

/// [kg m^2] The blades' flap inertia about each of the hub's roll and pitch axes, N_b (I_beta + e
/// S_beta) / 2: what reaches the hub through the flap hinges (spring and centrifugal offset moment)
/// when the hub turns the disc; the rest of their inertia there, N_b (e S_beta + e^2 m_b) / 2, rides
/// with the hub as a rigid mass. Without the offset's factor in the flapping's inertial terms
/// (InertialTermsOffsetFactor) the hub's acceleration reaches the flapping without it too, and the
/// share that pairs with it is N_b I_beta / 2.
inline double BladeFlapInertiaAboutHubAxes(const MainRotorParameters& r) {
  return 0.5 * r.blade_count * r.blade_flap_inertia_kgm2 * InertialTermsOffsetFactor(r);
}

/// [kg m^2] What the airframe gives up about each of the hub's roll and pitch axes: the blades' flap
/// inertia when the flapping carries it (flap_terms.hub_angular_acceleration), else nothing.
inline double FlapInertiaOutOfTheAirframe(const MainRotorParameters& r) {
  return r.flap_terms.hub_angular_acceleration ? BladeFlapInertiaAboutHubAxes(r) : 0.0;
}

/// The hub's angular acceleration in the cyclic flapping (issue 10's minor terms), added once the
/// airframe's accelerations are known, like the apparent gravity: a blade at azimuth psi feels (1 +
/// e S/I)(p_dot sin psi + q_dot cos psi) / 1 per unit flap inertia, so beta1c'' += (1 + e S/I) q_dot
/// and beta1s'' += (1 + e S/I) p_dot (a disc with no spring and no air stays put in space while the
/// hub rolls or pitches under it). `hub_acceleration_H`: [rad/s^2] in H', the mirror applied as to
/// the hub rate. Off with `flap_terms.hub_angular_acceleration` false, together with the airframe
/// inertia's share it pairs with (AirframeInertiaOf).
template <typename T>
void AddHubAngularAccelerationToFlapping(const MainRotorParameters& rp, const Vec3<T>& hub_acceleration_H, T (&flap_acceleration)[3]) {
  if (!rp.flap_terms.hub_angular_acceleration) return;
  const double factor = InertialTermsOffsetFactor(rp);
  flap_acceleration[1] += T(factor) * hub_acceleration_H.y;
  flap_acceleration[2] += T(factor) * hub_acceleration_H.x;
}

template <typename T>
RotorOutput<T> EvaluateMainRotor(const MainRotorParameters& rp, const RotorInput<T>& in) {
  const double rho = kSeaLevelDensity_kg_m3;
  const double R = rp.radius_m, e = rp.hinge_offset_m;
  const T omega = in.omega, omega_R = in.omega * T(R);
  const double area = units::kPi * R * R;
  const T load_scale = T(rho * area) * omega_R * omega_R;  // rho pi R^2 (Omega R)^2
  const RotorQuadrature& quad = rp.quadrature;
  DECKWAKE_DEMAND_MSG(quad.radial_nodes > 0, "the rotor's quadrature nodes are not made (MakeRotorQuadrature)");
  const double blades_per_sample = static_cast<double>(rp.blade_count) / quad.azimuth_points;
  const Vec3<T> e_z{T(0), T(0), T(1)};
  // The hub's rotation as the blade elements feel it: without the shaft rate (RotorCouplingTerms) the
  // blades turn at Omega through the air whatever the yaw rate.
  const Vec3<T> hub_rate_seen{in.hub_rate_H.x, in.hub_rate_H.y, rp.coupling_terms.shaft_rate_in_blade_speed ? in.hub_rate_H.z : T(0)};

  RotorOutput<T> out{};
  // Ground effect (ground_effect.h, Cheeseman-Bennett): the blades see the uniform induced inflow
  // cut by 1 - G / (1 + mu^2 / lambda0^2), the speed term from the rotor's own airspeed; the inflow
  // state itself stays the out-of-ground-effect one that the thrust drives.
  const T mu2_air = (in.air_velocity_H.x * in.air_velocity_H.x + in.air_velocity_H.y * in.air_velocity_H.y) / (omega_R * omega_R);
  const T ground_factor = T(1) - in.ground_effect / (T(1) + mu2_air / (in.inflow[0] * in.inflow[0] + T(1e-8)));
  const T lambda0_seen = ground_factor * in.inflow[0] + in.inflow_perturbation[0];
  T flap_moment[3] = {T(0), T(0), T(0)};  // <M_a>, <M_a cos>, <M_a sin> summed over samples
  T load[3] = {T(0), T(0), T(0)};         // C_T, C_s, C_c before normalisation
  for (int k = 0; k < quad.azimuth_points; ++k) {
    const double c = quad.cos_psi[k], s = quad.sin_psi[k];
    const Vec3<T> e_r{T(-c), T(s), T(0)}, e_t{T(s), T(c), T(0)};
    const T beta = in.flap[0] + in.flap[1] * c + in.flap[2] * s;
    const T beta_dot = in.flap_rate[0] + in.flap_rate[1] * c + in.flap_rate[2] * s +
                       omega * (in.flap[2] * c - in.flap[1] * s);
    const T cb = math::Cos(beta), sb = math::Sin(beta);
    const Vec3<T> blade = cb * e_r - sb * e_z;  // along the flapped blade (up is -z)
    const Vec3<T> normal = sb * e_r + cb * e_z; // blade's flap normal, pointing down
    const T pitch_root = in.theta0 + in.theta1s * s + in.theta1c * c;
    const T inflow_harmonic = (in.inflow[1] + in.inflow_perturbation[1]) * s + (in.inflow[2] + in.inflow_perturbation[2]) * c;
    for (int j = 0; j < quad.radial_nodes; ++j) {
      const double r = quad.r_m[j];
      const Vec3<T> x_e = T(e) * e_r + T(r - e) * blade;  // element from the hub centre
      // Element velocity: rotation (about -z: Omega r e_t), flapping, hub rotation.
      const Vec3<T> spin{T(0), T(0), -omega};
      const Vec3<T> v_element = Cross(spin, x_e) - T(r - e) * beta_dot * normal + Cross(hub_rate_seen, x_e);
      const T induced = omega_R * (lambda0_seen + T(r / R) * inflow_harmonic);
      const Vec3<T> w = in.air_velocity_H + induced * e_z - v_element;  // air relative to the element
      const T u_t = -Dot(w, e_t), u_p = Dot(w, normal);
      const T speed2 = u_t * u_t + u_p * u_p;
      const T speed = math::Sqrt(speed2 + T(1e-12));
      // Inflow angle atan(U_P / U_T): continuous through the reverse-flow region (U_T < 0), where the
      // element then lifts downward for positive pitch, as in blade-element theory; atan2 would jump
      // by 2 pi where U_P changes sign in reversed flow.
      using std::abs;
      const T u_t_safe = Select(LessThan(abs(u_t), 1e-9), SignOf(u_t) * T(1e-9), u_t);
      const T alpha = pitch_root + T(rp.twist_rad * r / R) - math::Atan(u_p / u_t_safe);
      const T q_dyn = T(0.5 * rho * rp.chord_m * quad.width_m[j]) * speed2;
      // Section coefficients with compressibility and stall (blade_section.h) at the element's Mach
      // number in the blade's cross-flow plane (the radial flow does not count: independence principle).
      const SectionCoefficients<T> section = BladeSectionCoefficients(
          rp.airfoil, rp.lift_slope_per_rad, rp.profile_drag, alpha, speed * T(1.0 / kSeaLevelSpeedOfSound_m_s));
      // Tip loss: the node lifts over its share of the lifting span (up to B R), rotor_quadrature.h.
      const T lift = q_dyn * T(quad.lifting[j]) * section.lift;
      const T drag = q_dyn * section.drag;
      // Lift perpendicular, drag along the relative air velocity in the (e_t, normal) plane.
      const T f_t = (-lift * u_p - drag * u_t) / speed, f_n = (-lift * u_t + drag * u_p) / speed;
      const Vec3<T> f = f_t * e_t + f_n * normal;
      out.force_H += T(blades_per_sample) * f;
      out.aero_torque += T(blades_per_sample) * Dot(Cross(x_e, f), e_z);
      const T up_load = -f_n;
      const T hinge_moment = T(r - e) * up_load;
      flap_moment[0] += hinge_moment;
      flap_moment[1] += hinge_moment * c;
      flap_moment[2] += hinge_moment * s;
      load[0] += T(blades_per_sample) * up_load;
      load[1] += T(blades_per_sample) * up_load * T(r / R) * s;
      load[2] += T(blades_per_sample) * up_load * T(r / R) * c;
    }
  }
  // Hub and mast drag (D/q = hub_drag_area_m2) along the edgewise air velocity at the hub; the
  // published areas are for edgewise flow, so the flow along the shaft adds none.
  const T hub_speed = math::Sqrt(in.air_velocity_H.x * in.air_velocity_H.x + in.air_velocity_H.y * in.air_velocity_H.y + T(1e-12));
  const T hub_drag_per_speed = T(0.5 * rho * rp.hub_drag_area_m2) * hub_speed;
  out.force_H.x += hub_drag_per_speed * in.air_velocity_H.x;
  out.force_H.y += hub_drag_per_speed * in.air_velocity_H.y;
  const T inv_samples = T(1.0 / quad.azimuth_points);
  for (T& m : flap_moment) m *= inv_samples;

  // Flapping in multiblade coordinates. The rotating-frame stiffness K_beta / I_b + (1 + e S_beta /
  // I_b) Omega_i^2 takes its centrifugal part from the blades' spin in inertial space, Omega_i =
  // Omega - r_H (the spin is about -z in H'; Omega itself is relative to the hub), and the
  // gyroscopic terms carry (I_b + e S_beta) / I_b with a hinge offset (issue 10's minor terms); the
  // blade weight and hub heave are added by AddApparentGravityToConing. With r_H = 0 and e = 0 this
  // is the equation above.
  const double Ib = rp.blade_flap_inertia_kgm2;
  const double offset_factor = InertialTermsOffsetFactor(rp);
  const T omega_i = rp.flap_terms.inertial_spin_in_stiffness ? omega - in.hub_rate_H.z : omega;
  const T w2 = omega * omega, wi2 = omega_i * omega_i;
  const T stiffness = T(rp.flap_spring_Nm_per_rad / Ib) + T(FlapInertialOffsetFactor(rp)) * wi2;  // [1/s^2], rotating frame
  out.flap_acceleration[0] = -stiffness * in.flap[0] + flap_moment[0] / T(Ib);
  out.flap_acceleration[1] = T(-2) * omega * in.flap_rate[2] - (stiffness - w2) * in.flap[1] + T(2) * flap_moment[1] / T(Ib) +
                             T(2 * offset_factor) * omega * in.hub_rate_H.x;
  out.flap_acceleration[2] = T(2) * omega * in.flap_rate[1] - (stiffness - w2) * in.flap[2] + T(2) * flap_moment[2] / T(Ib) -
                             T(2 * offset_factor) * omega * in.hub_rate_H.y;
  const T spring = T(rp.flap_spring_Nm_per_rad) + T(e * rp.blade_first_mass_moment_kgm) * wi2;
  out.moment_H = T(rp.blade_count) * spring * Vec3<T>{-in.flap[2] / T(2), -in.flap[1] / T(2), T(0)};

  // Pitt-Peters dynamic inflow in hub axes.
  // Thrust and first-harmonic load coefficients: C_s = sum(dT (r/R) sin psi) / (rho pi R^2 (Omega R)^2), etc.
  const T c_t = load[0] / load_scale, c_s = load[1] / load_scale, c_c = load[2] / load_scale;
  out.thrust_coefficient = c_t;
  const T mu_x = in.air_velocity_H.x / omega_R, mu_y = in.air_velocity_H.y / omega_R;
  const T mu2 = mu_x * mu_x + mu_y * mu_y;
  const T lambda_t = in.inflow[0] + in.air_velocity_H.z / omega_R;  // total inflow through the disc, down +
  const T v_total = math::Sqrt(mu2 + lambda_t * lambda_t + T(1e-14));  // regulariser: finite derivatives at zero flow
  // Floored: in the vortex-ring region (descent between v_i and 2 v_i) it would reach zero.
  const T v_mass = MaxOf((mu2 + lambda_t * (lambda_t + in.inflow[0])) / v_total, 1e-3);
  // tan(chi/2) times cos / sin of the downwind azimuth, without the azimuth itself (finite at hover).
  const T denominator = MaxOf(v_total + lambda_t, 1e-4);
  const T tau_c = -mu_x / denominator, tau_s = mu_y / denominator;
  const T k = T(15.0 * units::kPi / 64.0);
  // L (column-scaled by the mass-flow parameters): rows/cols (0, s, c). Pitt and Peters write the
  // coupling symmetric for the aerodynamic roll and pitch moments C_L, C_M; those are -C_s and -C_c
  // here (lift on the right side rolls left, lift at the rear pitches nose down), so in these
  // variables the coupling of the first row changes sign: lambda0 = C_T / 2 - K tau_c C_c ...,
  // lambda_c = K tau_c C_T + ... (more inflow at the rear of the disc, Glauert).
  T L[3][3] = {{T(0.5), -k * tau_s, -k * tau_c},
               {k * tau_s, T(2) + T(2) * tau_c * tau_c - T(2) * tau_s * tau_s, T(-4) * tau_c * tau_s},
               {k * tau_c, T(-4) * tau_c * tau_s, T(2) - T(2) * tau_c * tau_c + T(2) * tau_s * tau_s}};
  for (int i = 0; i < 3; ++i) {
    L[i][0] /= v_total;
    L[i][1] /= v_mass;
    L[i][2] /= v_mass;
  }
  // lambda_dot = Omega M^-1 (C - L^-1 lambda) = Omega M^-1 L^-1 (L C - lambda).
  const T loads[3] = {c_t, c_s, c_c};
  T target[3];
  for (int i = 0; i < 3; ++i) target[i] = L[i][0] * loads[0] + L[i][1] * loads[1] + L[i][2] * loads[2] - in.inflow[i];
  // Solve L y = target (3 x 3, Cramer).
  const T det = L[0][0] * (L[1][1] * L[2][2] - L[1][2] * L[2][1]) - L[0][1] * (L[1][0] * L[2][2] - L[1][2] * L[2][0]) +
                L[0][2] * (L[1][0] * L[2][1] - L[1][1] * L[2][0]);
  T y[3];
  for (int i = 0; i < 3; ++i) {
    T m[3][3];
    for (int r = 0; r < 3; ++r)
      for (int cc = 0; cc < 3; ++cc) m[r][cc] = cc == i ? target[r] : L[r][cc];
    y[i] = (m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) - m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
            m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0])) / det;
  }
  const double apparent_mass[3] = {8.0 / (3.0 * units::kPi), 16.0 / (45.0 * units::kPi), 16.0 / (45.0 * units::kPi)};
  for (int i = 0; i < 3; ++i) out.inflow_rate[i] = omega * y[i] / T(apparent_mass[i]);
  if (!rp.coupling_terms.moment_driven_inflow_harmonics) {
    // The harmonics driven by the thrust alone (RotorCouplingTerms): L's first column, the wake
    // skew's, approached with Pitt-Peters' own diagonal time constants M_ii L_ii / Omega.
    for (int i = 1; i < 3; ++i)
      out.inflow_rate[i] = omega * (L[i][0] * c_t - in.inflow[i]) / (T(apparent_mass[i]) * L[i][i]);
  }
  return out;
}

}  // namespace deckwake::rotorcraft
