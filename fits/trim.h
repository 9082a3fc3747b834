#pragma once
// Trim (Ceres): controls, attitudes and the steady flapping, inflow and engine torque for which every
// acceleration of the rotorcraft model vanishes, in a flight condition given relative to the air
// (seed 000 sec. 4: "trimmed with the local mean air-wake conditions at the starting point"). The
// residual is the model's own derivative function, differentiated exactly by ceres::Jet through the
// same templated code.
#include <array>
#include <memory>
#include <string>

#include "engine/core/vec3.h"
#include "engine/rotorcraft/aircraft.h"
#include "engine/rotorcraft/rotorcraft_model.h"
#include "engine/rotorcraft/rotorcraft_state.h"

namespace ceres {
class CostFunction;
}

namespace deckwake::fits {

struct FlightCondition {
  double forward_speed_mps = 0;   ///< [m/s] airspeed along the heading, relative to the local air
  double sideways_speed_mps = 0;  ///< [m/s] airspeed to the right of the heading
  double climb_angle_rad = 0;     ///< [rad] flight-path angle above the horizontal (relative to the air)
  double heading_rad = 0;         ///< [rad] psi
  Vec3d wind_W;                   ///< [m/s] local mean air velocity at the aircraft, in W (mass-point trim)
  /// When set, the speeds are relative to a frame moving at this velocity in W (the ship's steady
  /// motion: "speeds relative to the ship"), not relative to the local air.
  bool speeds_relative_to_frame = false;
  Vec3d frame_velocity_W;
  /// Multi-element trim: the mean air at each element, in W (overrides wind_W when set).
  bool per_element_air = false;
  rotorcraft::AirAtElements<double> element_air_W;
  /// [-] The ground's image term over the main rotor (engine/rotorcraft/ground_effect.h), for both
  /// couplings (element_air_W's own ground_effect is not read); 0 out of ground effect (free air).
  double rotor_ground_effect = 0;
};

/// The condition's frozen air at the elements, in scalar T: uniform (wind_W) for the mass-point
/// model, each element's own (element_air_W) for the multi-element one. Trim and linearisation
/// both evaluate the model in it.
template <typename T>
rotorcraft::AirAtElements<T> FrozenAir(const FlightCondition& c) {
  using rotorcraft::Lift;
  if (!c.per_element_air) {
    rotorcraft::AirAtElements<T> a = rotorcraft::AirAtElements<T>::Uniform(Lift<T>(c.wind_W));
    a.ground_effect = T(c.rotor_ground_effect);
    return a;
  }
  rotorcraft::AirAtElements<T> a;
  a.ground_effect = T(c.rotor_ground_effect);
  a.fuselage_W = Lift<T>(c.element_air_W.fuselage_W);
  a.horizontal_stabiliser_W = Lift<T>(c.element_air_W.horizontal_stabiliser_W);
  a.fin_W = Lift<T>(c.element_air_W.fin_W);
  a.tail_rotor_W = Lift<T>(c.element_air_W.tail_rotor_W);
  a.main_rotor_hub_W = Lift<T>(c.element_air_W.main_rotor_hub_W);
  for (int i = 0; i < 3; ++i) a.rotor_inflow_perturbation[i] = T(c.element_air_W.rotor_inflow_perturbation[i]);
  return a;
}

/// The trim's unknowns: 4 controls, roll, pitch, 3 flap, 3 inflow, the governor torque.
inline constexpr int kTrimUnknowns = 13;

struct TrimResult {
  bool converged = false;
  std::string failure;             ///< why not, in words (empty when converged)
  double residual = 0;             ///< max-norm of the scaled accelerations at the solution
  int iterations = 0;
  rotorcraft::StateVector<double> state{};
  rotorcraft::ControlVector<double> controls{};
  double pitch_rad = 0, roll_rad = 0;
  double main_rotor_power_w = 0, tail_rotor_power_w = 0, engine_power_w = 0;
  double thrust_coefficient = 0;
  double control_margins_pct[4] = {0, 0, 0, 0};  ///< travel left to the nearer stop, collective/long/lat/pedal
                                                 ///< (of the stick when the aircraft has mixing, else of the blade angle)
  bool has_sticks = false;                       ///< the aircraft has mixing: sticks_pct holds the stick positions
  std::array<double, rotorcraft::kStickCount> sticks_pct{};  ///< [%] lateral, longitudinal, collective, pedal
};

/// The solver's unknowns at a trim's solution (theta0, theta1s, theta1c, theta0T, roll, pitch,
/// beta0, beta1c, beta1s, lambda0, lambda_s, lambda_c, governor torque), read back from its controls,
/// attitude and state: a start for a nearby trim.
std::array<double, kTrimUnknowns> TrimUnknowns(const TrimResult& trim);

/// Residuals below this count as trimmed: the max-norm of the translational accelerations / g, the
/// angular accelerations [rad/s^2], the flap accelerations / Omega^2, and the inflow and rotor-speed
/// rates / Omega.
inline constexpr double kTrimTolerance = 1e-8;
/// The solver stops once the residuals' 2-norm (a bound on the max-norm) is under this, five orders
/// under the tolerance: Levenberg-Marquardt has then converged quadratically, and the further
/// iterations (about 40 % of a cold trim's) only trade rounding noise at 1e-16.
inline constexpr double kTrimStopNorm = 1e-13;

/// Trims the aircraft in the condition, starting from a momentum-theory hover guess or, when `start`
/// is given, from those unknowns (a converged nearby trim's TrimUnknowns: fewer iterations, the same
/// solution within the tolerance).
TrimResult Trim(const rotorcraft::Aircraft& aircraft, const FlightCondition& condition,
                const std::array<double, kTrimUnknowns>* start = nullptr);

/// The trim residual as a Ceres cost function of the 13 unknowns (theta0, theta1s, theta1c, theta0T,
/// roll, pitch, beta0, beta1c, beta1s, lambda0, lambda_s, lambda_c, governor torque), for checking
/// its automatic Jacobian against finite differences. The references must outlive it. It is the
/// residual of `aircraft` as given; Trim minimises that of its low-frequency limit (trim.cpp).
std::unique_ptr<ceres::CostFunction> MakeTrimCostFunction(const rotorcraft::Aircraft& aircraft,
                                                          const FlightCondition& condition);

}  // namespace deckwake::fits
