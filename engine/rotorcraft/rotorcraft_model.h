#pragma once
// The multi-element rotorcraft model (seed 001 "Flight Dynamics Simulation Model Overview"; seed 000
// sec. 3.2 "Multi-element air-wake model"): rigid body + main rotor (main_rotor.h) + tail rotor
// (tail_rotor.h) + fuselage, horizontal stabiliser and fin (airframe.h) + rotor speed with a
// governor. One function gives the state derivative; it is templated on the scalar type so that
// double, SIMD packs, ceres::Jet (trim, linearisation) and CUDA reuse it, and it allocates nothing.
//
// Frame chain (DESIGN.md, seed 001 eqs. 3-5): the air velocity at each element is given in W; it is
// brought to B with R_BW, the element's own motion (v + w x r) is removed, and rotor quantities go on
// to the hub frame H (shaft tilt) and the rotor's rotating blade frames inside main_rotor.h.
#include <cmath>

#include "engine/core/scalar.h"
#include "engine/core/vec3.h"
#include "engine/frames/rotation.h"
#include "engine/rotorcraft/aircraft.h"
#include "engine/rotorcraft/airframe.h"
#include "engine/rotorcraft/main_rotor.h"
#include "engine/rotorcraft/quaternion.h"
#include "engine/rotorcraft/rotorcraft_state.h"
#include "engine/rotorcraft/tail_rotor.h"
#include "engine/core/vector_math.h"

namespace deckwake::rotorcraft {

inline constexpr double kGravity_mps2 = 9.80665;

/// The air (wind, in W, [m/s]) at each element: the same vector everywhere for the mass-point
/// coupling; the local air-wake for the multi-element coupling.
template <typename T>
struct AirAtElements {
  Vec3<T> fuselage_W, horizontal_stabiliser_W, fin_W, tail_rotor_W, main_rotor_hub_W;
  T rotor_inflow_perturbation[3] = {T(0), T(0), T(0)};  ///< v0_sh, vs_sh, vc_sh by Omega R
  T ground_effect = T(0);  ///< [-] the ground's image term over the main rotor (ground_effect.h); 0 out of ground effect

  static AirAtElements Uniform(const Vec3<T>& wind_W) {
    AirAtElements a;
    a.fuselage_W = a.horizontal_stabiliser_W = a.fin_W = a.tail_rotor_W = a.main_rotor_hub_W = wind_W;
    return a;
  }
};

/// Loads and powers, for time histories and trim reports (all in B, about the CG unless stated).
template <typename T>
struct RotorcraftOutputs {
  Vec3<T> main_rotor_force_B, main_rotor_moment_B, tail_rotor_force_B, fuselage_force_B, fuselage_moment_B,
      stabiliser_force_B, fin_force_B;
  T main_rotor_power_w{}, tail_rotor_power_w{}, engine_torque_nm{}, thrust_coefficient{};
  T main_rotor_thrust_n{};     ///< [N] main-rotor force along the shaft, up
  T main_rotor_hub_moment_nm{};  ///< [N m] the hub's in-plane moment about the hub centre (shaft torque excluded)
};

/// Rotation from the hub frame H to B: the shaft tilted forward and to the right.
inline frames::Rotation<double> HubToBody(const MainRotorParameters& r) {
  return frames::RotationFromEuler321(r.shaft_tilt_lateral_rad, -r.shaft_tilt_forward_rad, 0.0);
}

template <typename T>
Vec3<T> Lift(const Vec3d& v) {
  return {T(v.x), T(v.y), T(v.z)};
}
template <typename T>
Vec3<T> Rotate(const frames::Rotation<double>& R, const Vec3<T>& v) {
  return {T(R.m[0][0]) * v.x + T(R.m[0][1]) * v.y + T(R.m[0][2]) * v.z,
          T(R.m[1][0]) * v.x + T(R.m[1][1]) * v.y + T(R.m[1][2]) * v.z,
          T(R.m[2][0]) * v.x + T(R.m[2][1]) * v.y + T(R.m[2][2]) * v.z};
}

/// The main rotor's spin axis in B (unit): the rotor turns at w_WB_B + Omega k in inertial space.
inline Vec3d MainRotorSpinAxis_B(const MainRotorParameters& r) {
  return HubToBody(r) * Vec3d{0, 0, r.counterclockwise_from_above ? -1.0 : 1.0};  // H: z down the shaft
}

/// [kg m^2] The blades' polar inertia about the shaft, N_b (I_beta + 2 e S_beta) from their flap
/// inertia and first mass moment about the hinge (the blade mass term e^2 m_b is left out: the file
/// does not give m_b; it is 0.7 % of the total for the UH-60A's e = 0.38 m and nil for a centre-spring
/// rotor, e = 0).
inline double BladePolarInertia(const MainRotorParameters& r) {
  return r.blade_count * (r.blade_flap_inertia_kgm2 + 2.0 * r.hinge_offset_m * r.blade_first_mass_moment_kgm);
}

/// The airframe's inertia tensor about the CG in B and its inverse: the aircraft's whole inertia (the
/// aircraft file's, rotor included as a rigid mass, as published data give it) less the blades' polar
/// inertia about the spin axis, whose spin is the rotor-speed state's (docs/rotorcraft_model.md,
/// "Inertia convention").
struct AirframeInertia {
  double I[3][3];        ///< [kg m^2]
  double inverse[3][3];  ///< [1/(kg m^2)]
  double determinant;    ///< [kg^3 m^6] of I

  /// Sylvester's criterion on I's leading minors.
  bool IsPositiveDefinite() const { return I[0][0] > 0 && I[0][0] * I[1][1] - I[0][1] * I[1][0] > 0 && determinant > 0; }
};
/// `k`: the main rotor's spin axis in B (MainRotorSpinAxis_B; the model passes the one it has made).
inline AirframeInertia AirframeInertiaOf(const Aircraft& a, const Vec3d& k) {
  const double Ib = BladePolarInertia(a.main_rotor);
  const double whole[3][3] = {{a.Ixx_kgm2, 0, -a.Ixz_kgm2}, {0, a.Iyy_kgm2, 0}, {-a.Ixz_kgm2, 0, a.Izz_kgm2}};
  AirframeInertia out;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) out.I[i][j] = whole[i][j] - Ib * k[i] * k[j];
  // The blades' flap inertia about the hub's roll and pitch axes (the plane normal to k), when the
  // flapping carries it (FlapInertialTerms::hub_angular_acceleration).
  if (const double J = FlapInertiaOutOfTheAirframe(a.main_rotor); J != 0) {
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) out.I[i][j] -= J * ((i == j ? 1.0 : 0.0) - k[i] * k[j]);
  }
  const auto& m = out.I;
  const double cofactor[3][3] = {{m[1][1] * m[2][2] - m[1][2] * m[2][1], m[0][2] * m[2][1] - m[0][1] * m[2][2], m[0][1] * m[1][2] - m[0][2] * m[1][1]},
                                 {m[1][2] * m[2][0] - m[1][0] * m[2][2], m[0][0] * m[2][2] - m[0][2] * m[2][0], m[0][2] * m[1][0] - m[0][0] * m[1][2]},
                                 {m[1][0] * m[2][1] - m[1][1] * m[2][0], m[0][1] * m[2][0] - m[0][0] * m[2][1], m[0][0] * m[1][1] - m[0][1] * m[1][0]}};
  out.determinant = m[0][0] * cofactor[0][0] + m[0][1] * cofactor[1][0] + m[0][2] * cofactor[2][0];
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) out.inverse[i][j] = cofactor[i][j] / out.determinant;
  return out;
}

/// Governor gains for a critically damped rotor-speed loop with time constant tau, designed on the
/// drive's inertia with the airframe held; with the airframe free in yaw the blades' share of the
/// inertia moves with it (the inertia convention above), the effective inertia is lower (about 0.75-0.8
/// of the drive's for the Lynx) and the loop a little overdamped (damping ratio about 1.1).
struct GovernorGains {
  double proportional, integral;
};
inline GovernorGains Gains(const Aircraft& a) {
  const double tau = a.engine.governor_time_constant_s, I = a.main_rotor.polar_inertia_kgm2;
  return {2.0 * I / tau, I / (tau * tau)};
}

/// [N m] The most torque the engine gives at rotor speed omega [rad/s]: its maximum power through
/// the transmission (the governor's demand is clamped to it).
template <typename T>
T EngineTorqueLimit(const Aircraft& a, const T& omega) {
  return T(a.engine.max_power_w * a.engine.transmission_efficiency) / MaxOf(omega, 1.0);
}

template <typename T>
void EvaluateRotorcraft(const Aircraft& a, const StateVector<T>& x, const ControlVector<T>& u, const AirAtElements<T>& air,
                        StateVector<T>& x_dot, RotorcraftOutputs<T>* outputs = nullptr) {
  using namespace state;
  const frames::Rotation<T> R_WB = RotationFromQuaternion(&x[kQuaternion]);
  const frames::Rotation<T> R_BW = R_WB.Transpose();
  const Vec3<T> v{x[kVelocity], x[kVelocity + 1], x[kVelocity + 2]};
  const Vec3<T> w{x[kRate], x[kRate + 1], x[kRate + 2]};
  // Air velocity relative to a point r of the body, in B.
  auto air_at = [&](const Vec3<T>& wind_W, const Vec3d& r) { return R_BW * wind_W - (v + Cross(w, Lift<T>(r))); };

  const MainRotorParameters& mr = a.main_rotor;
  const T omega = x[kRotorSpeed];
  // --- Main rotor, computed counter-clockwise in H' (mirror y for a clockwise rotor) ---
  const double s = mr.counterclockwise_from_above ? 1.0 : -1.0;
  const frames::Rotation<double> R_BH = HubToBody(mr), R_HB = R_BH.Transpose();
  const Vec3<T> air_hub_H = Rotate(R_HB, air_at(air.main_rotor_hub_W, mr.hub_position_m));
  // A body angular rate (or acceleration) in H', a pseudovector under the mirror; without the yaw
  // rate's tilt share (a reference model's omission, see RotorCouplingTerms) the roll and pitch
  // components are the body's and only the shaft component is rotated.
  auto to_hub = [&](const Vec3<T>& body) {
    const Vec3<T> h = Rotate(R_HB, body);
    const Vec3<T> hub = mr.coupling_terms.yaw_rate_through_shaft_tilt ? h : Vec3<T>{body.x, body.y, h.z};
    return Vec3<T>{T(s) * hub.x, hub.y, T(s) * hub.z};
  };
  RotorInput<T> in;
  in.air_velocity_H = {air_hub_H.x, T(s) * air_hub_H.y, air_hub_H.z};
  in.hub_rate_H = to_hub(w);
  in.omega = omega;
  for (int i = 0; i < 3; ++i) {
    in.flap[i] = x[kFlap + i];
    in.flap_rate[i] = x[kFlapRate + i];
    in.inflow[i] = x[kInflow + i];
    in.inflow_perturbation[i] = air.rotor_inflow_perturbation[i];
  }
  in.ground_effect = air.ground_effect;
  in.theta0 = u[control::kCollective];
  in.theta1s = u[control::kLongitudinalCyclic];
  in.theta1c = u[control::kLateralCyclic];
  const RotorOutput<T> rotor = EvaluateMainRotor(mr, in);
  // Engine: governor torque at the rotor shaft, limited by the available power.
  const GovernorGains gains = Gains(a);
  T engine_torque = x[kGovernor] + T(gains.proportional) * (T(mr.omega_rad_s) - omega);
  const T torque_limit = EngineTorqueLimit(a, omega);
  const auto saturated = LessThan(torque_limit - engine_torque, 0.0);
  engine_torque = MinOf(engine_torque, torque_limit);
  engine_torque = MaxOf(engine_torque, 0.0);  // a freewheel: the engine cannot absorb power
  // --- Tail rotor, in the main rotor's downwash (rotor-wash factor of the fin, at the tail) ---
  const T v0 = x[kInflow] * omega * T(mr.radius_m);  // uniform induced velocity, down
  const TailRotorParameters& tr = a.tail_rotor;
  Vec3<T> air_tr = air_at(air.tail_rotor_W, tr.hub_position_m);
  air_tr.z += T(a.fin.rotor_wash_factor) * v0;
  const T omega_tr = omega * T(tr.omega_rad_s / mr.omega_rad_s);
  const TailRotorOutput<T> tail = EvaluateTailRotor(tr, air_tr, omega_tr, u[control::kPedal]);
  const Vec3<T> tr_moment_B = Cross(Lift<T>(tr.hub_position_m), tail.force_B) + tail.torque_B;

  // Hub loads back to H (undo the mirror: force is a vector, moment a pseudovector), reaction of the
  // drive torque on the fuselage (about +z_H for a counter-clockwise rotor), then to B.
  const Vec3<T> force_H{rotor.force_H.x, T(s) * rotor.force_H.y, rotor.force_H.z};
  // The engine's torque drives the main rotor and, through the tail drive, the tail rotor, whose own
  // reaction is tail.torque_B: about the main shaft the airframe takes engine torque less the tail's share.
  const Vec3<T> moment_H{T(s) * rotor.moment_H.x, rotor.moment_H.y, T(s) * (rotor.moment_H.z + engine_torque - tail.power / omega)};
  const Vec3<T> mr_force_B = Rotate(R_BH, force_H);
  const Vec3<T> mr_moment_B = Cross(Lift<T>(mr.hub_position_m), mr_force_B) + Rotate(R_BH, moment_H);

  // --- Airframe ---
  Vec3<T> air_fuselage = air_at(air.fuselage_W, a.fuselage.reference_point_m);
  air_fuselage.z += T(a.fuselage.rotor_wash_factor) * v0;  // the rotor's downwash on the fuselage
  const ElementLoads<T> fuselage = EvaluateFuselage(a.fuselage, air_fuselage);
  Vec3<T> air_stab = air_at(air.horizontal_stabiliser_W, a.horizontal_stabiliser.position_m);
  air_stab.z += T(a.horizontal_stabiliser.rotor_wash_factor) * v0;
  const ElementLoads<T> stab = EvaluateSurface(a.horizontal_stabiliser, air_stab, false);
  Vec3<T> air_fin = air_at(air.fin_W, a.fin.position_m);
  air_fin.z += T(a.fin.rotor_wash_factor) * v0;
  const ElementLoads<T> fin = EvaluateSurface(a.fin, air_fin, true);

  // --- Rigid body (Newton-Euler in B) ---
  const Vec3<T> gravity_B = R_BW * Vec3<T>{T(0), T(0), T(a.mass_kg * kGravity_mps2)};
  const Vec3<T> force = mr_force_B + tail.force_B + fuselage.force_B + stab.force_B + fin.force_B + gravity_B;
  const Vec3<T> moment = mr_moment_B + tr_moment_B + fuselage.moment_B + Cross(Lift<T>(a.fuselage.reference_point_m), fuselage.force_B) +
                         Cross(Lift<T>(a.horizontal_stabiliser.position_m), stab.force_B) + Cross(Lift<T>(a.fin.position_m), fin.force_B);
  const Vec3<T> v_dot = (T(1.0 / a.mass_kg)) * force - Cross(w, v);
  // I_f w_dot = M - w x (I_f w) with the airframe's inertia I_f (AirframeInertiaOf: the whole
  // aircraft's less the blades' spin about the shaft, which the rotor-speed equation carries, and
  // their flap inertia about the hub's roll and pitch axes, which the flapping carries).
  const Vec3d k = R_BH * Vec3d{0, 0, -s};  // the spin axis in B (MainRotorSpinAxis_B), from the rotation made above
  const AirframeInertia inertia = AirframeInertiaOf(a, k);
  auto times = [](const double (&m)[3][3], const Vec3<T>& v) {
    return Vec3<T>{T(m[0][0]) * v.x + T(m[0][1]) * v.y + T(m[0][2]) * v.z, T(m[1][0]) * v.x + T(m[1][1]) * v.y + T(m[1][2]) * v.z,
                   T(m[2][0]) * v.x + T(m[2][1]) * v.y + T(m[2][2]) * v.z};
  };
  const Vec3<T> rhs = moment - Cross(w, times(inertia.I, w));
  const Vec3<T> w_dot = times(inertia.inverse, rhs);

  // The coning equation's blade weight and hub heave (main_rotor.h AddApparentGravityToConing): the
  // apparent gravity at the hub, g - a_hub = -(F - W) / m - w_dot x r - w x (w x r), along the shaft
  // (z is kept by the mirror).
  const Vec3<T> r_hub = Lift<T>(mr.hub_position_m);
  const Vec3<T> apparent_gravity_B = T(-1.0 / a.mass_kg) * (force - gravity_B) - Cross(w_dot, r_hub) - Cross(w, Cross(w, r_hub));
  T flap_acceleration[3] = {rotor.flap_acceleration[0], rotor.flap_acceleration[1], rotor.flap_acceleration[2]};
  AddApparentGravityToConing(mr, Rotate(R_HB, apparent_gravity_B).z, flap_acceleration);
  // Only when the term is on: the rotation stays off the step otherwise.
  if (mr.flap_terms.hub_angular_acceleration) AddHubAngularAccelerationToFlapping(mr, to_hub(w_dot), flap_acceleration);

  const Vec3<T> p_dot = R_WB * v;
  for (int i = 0; i < 3; ++i) {
    x_dot[kPosition + i] = p_dot[i];
    x_dot[kVelocity + i] = v_dot[i];
    x_dot[kRate + i] = w_dot[i];
    x_dot[kFlap + i] = x[kFlapRate + i];
    x_dot[kFlapRate + i] = flap_acceleration[i];
    x_dot[kInflow + i] = rotor.inflow_rate[i];
  }
  QuaternionRate(&x[kQuaternion], w, &x_dot[kQuaternion]);
  // Rotor speed (relative to the airframe): the drive torque against the main rotor's aerodynamic
  // torque and the tail rotor's power spins up the drive, and the blades' inertial spin about the
  // shaft, Omega + k.w, takes the airframe's angular acceleration along k with it:
  // I_drive Omega_dot + I_blades k.w_dot = Q_engine - Q_aero - P_tail / Omega.
  const T shaft_acceleration = Dot(Lift<T>(k), w_dot);
  x_dot[kRotorSpeed] = (engine_torque - rotor.aero_torque - tail.power / omega - T(BladePolarInertia(mr)) * shaft_acceleration) /
                       T(mr.polar_inertia_kgm2);
  // No integration while the engine is at its power limit (anti-windup).
  x_dot[kGovernor] = Select(saturated, T(0), T(gains.integral) * (T(mr.omega_rad_s) - omega));

  if (outputs) {
    outputs->main_rotor_force_B = mr_force_B;
    outputs->main_rotor_moment_B = mr_moment_B;
    outputs->tail_rotor_force_B = tail.force_B;
    outputs->fuselage_force_B = fuselage.force_B;
    outputs->fuselage_moment_B = fuselage.moment_B;
    outputs->stabiliser_force_B = stab.force_B;
    outputs->fin_force_B = fin.force_B;
    outputs->main_rotor_power_w = rotor.aero_torque * omega;
    outputs->tail_rotor_power_w = tail.power;
    outputs->engine_torque_nm = engine_torque;
    outputs->thrust_coefficient = rotor.thrust_coefficient;
    outputs->main_rotor_thrust_n = -rotor.force_H.z;
    outputs->main_rotor_hub_moment_nm = math::Sqrt(rotor.moment_H.x * rotor.moment_H.x + rotor.moment_H.y * rotor.moment_H.y);
  }
}

}  // namespace deckwake::rotorcraft
