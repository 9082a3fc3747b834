#include "fits/trim.h"

#include <ceres/ceres.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "engine/core/units.h"
#include "engine/rotorcraft/quaternion.h"
#include "engine/rotorcraft/rotorcraft_model.h"

namespace deckwake::fits {
namespace {

using namespace rotorcraft;
constexpr int kUnknowns = kTrimUnknowns;  // 4 controls, roll, pitch, 3 flap, 3 inflow, governor torque

// The velocity of the CG relative to the ground, in W, for the flight condition.
Vec3d GroundVelocity_W(const FlightCondition& c) {
  const double cp = std::cos(c.heading_rad), sp = std::sin(c.heading_rad);
  const double horizontal = std::hypot(c.forward_speed_mps, c.sideways_speed_mps);
  const Vec3d air_relative{c.forward_speed_mps * cp - c.sideways_speed_mps * sp,
                           c.forward_speed_mps * sp + c.sideways_speed_mps * cp, -horizontal * std::tan(c.climb_angle_rad)};
  return air_relative + (c.speeds_relative_to_frame ? c.frame_velocity_W : c.wind_W);
}

template <typename T>
void AssembleState(const Aircraft& a, const FlightCondition& c, const T* z, StateVector<T>& x, ControlVector<T>& u) {
  using namespace state;
  for (T& v : x) v = T(0);
  for (int i = 0; i < 4; ++i) u[i] = z[i];
  QuaternionFromEuler321(z[4], z[5], T(c.heading_rad), &x[kQuaternion]);
  const frames::Rotation<T> R_BW = RotationFromQuaternion(&x[kQuaternion]).Transpose();
  const Vec3d v_W = GroundVelocity_W(c);
  const Vec3<T> v_B = R_BW * Vec3<T>{T(v_W.x), T(v_W.y), T(v_W.z)};
  for (int i = 0; i < 3; ++i) {
    x[kVelocity + i] = v_B[i];
    x[kFlap + i] = z[6 + i];
    x[kInflow + i] = z[9 + i];
  }
  x[kRotorSpeed] = T(a.main_rotor.omega_rad_s);
  x[kGovernor] = z[12];
}

struct TrimResidual {
  const Aircraft& aircraft;
  const FlightCondition& condition;

  template <typename T>
  bool operator()(const T* z, T* residual) const {
    using namespace state;
    StateVector<T> x, x_dot;
    ControlVector<T> u;
    AssembleState(aircraft, condition, z, x, u);
    EvaluateRotorcraft(aircraft, x, u, FrozenAir<T>(condition), x_dot);
    const double omega = aircraft.main_rotor.omega_rad_s;
    for (int i = 0; i < 3; ++i) {
      residual[i] = x_dot[kVelocity + i] / T(kGravity_mps2);
      residual[3 + i] = x_dot[kRate + i];
      residual[6 + i] = x_dot[kFlapRate + i] / T(omega * omega);
      residual[9 + i] = x_dot[kInflow + i] / T(omega);
    }
    residual[12] = x_dot[kRotorSpeed] / T(omega);
    return true;
  }
};

// Ends the solve once the residuals are under kTrimStopNorm (a successful termination).
class StopWhenConverged : public ceres::IterationCallback {
 public:
  ceres::CallbackReturnType operator()(const ceres::IterationSummary& s) override {
    return std::sqrt(2.0 * s.cost) < kTrimStopNorm ? ceres::SOLVER_TERMINATE_SUCCESSFULLY : ceres::SOLVER_CONTINUE;
  }
};

double MarginPct(const ControlRange& r, double value) {
  return 100.0 * std::min(value - r.min_rad, r.max_rad - value) / (r.max_rad - r.min_rad);
}

}  // namespace

std::unique_ptr<ceres::CostFunction> MakeTrimCostFunction(const Aircraft& a, const FlightCondition& c) {
  return std::make_unique<ceres::AutoDiffCostFunction<TrimResidual, kUnknowns, kUnknowns>>(new TrimResidual{a, c});
}

std::array<double, kTrimUnknowns> TrimUnknowns(const TrimResult& t) {
  // The inverse of AssembleState: the controls, the attitude's roll and pitch, then state.
  std::array<double, kTrimUnknowns> z{};
  for (int i = 0; i < 4; ++i) z[i] = t.controls[i];
  z[4] = t.roll_rad;
  z[5] = t.pitch_rad;
  for (int i = 0; i < 3; ++i) {
    z[6 + i] = t.state[state::kFlap + i];
    z[9 + i] = t.state[state::kInflow + i];
  }
  z[12] = t.state[state::kGovernor];
  return z;
}

TrimResult Trim(const Aircraft& a, const FlightCondition& c, const std::array<double, kTrimUnknowns>* start) {
  double z[kUnknowns] = {0};
  if (start) {
    std::copy(start->begin(), start->end(), z);
  } else {
    // Initial guess: momentum-theory hover inflow, a mid collective, level attitude.
    const double R = a.main_rotor.radius_m, omega_R = a.main_rotor.omega_rad_s * R;
    const double weight = a.mass_kg * kGravity_mps2;
    const double c_t = weight / (kSeaLevelDensity_kg_m3 * units::kPi * R * R * omega_R * omega_R);
    z[0] = 0.5 * (a.controls.collective.min_rad + a.controls.collective.max_rad);
    z[3] = 0.5 * (a.controls.pedal.min_rad + a.controls.pedal.max_rad);
    z[6] = 0.05;
    z[9] = std::sqrt(c_t / 2.0);
    z[12] = 1.2 * weight * z[9] * omega_R / a.main_rotor.omega_rad_s;
  }

  // Solved on the model's low-frequency limit, whose residuals are the plain ones: the body rates are
  // zero here (AssembleState) and the angular acceleration is a residual, so the hub's angular
  // accelerations in the flapping add nothing at the solution, but away from it they mix the moment
  // residuals into the flapping's and change the solver's path (7 of the approach study's dispersed
  // starts failed to trim with them, 5 without). The trim is then checked on the model as it flies.
  const Aircraft solved = LowFrequencyLimit(a);
  ceres::Problem problem;
  problem.AddResidualBlock(new ceres::AutoDiffCostFunction<TrimResidual, kUnknowns, kUnknowns>(new TrimResidual{solved, c}),
                           nullptr, z);
  ceres::Solver::Options options;
  options.linear_solver_type = ceres::DENSE_QR;
  options.max_num_iterations = 200;
  options.function_tolerance = 1e-20;
  options.gradient_tolerance = 1e-20;
  options.parameter_tolerance = 1e-16;
  options.num_threads = 1;
  StopWhenConverged stop;
  options.callbacks.push_back(&stop);
  ceres::Solver::Summary summary;
  ceres::Solve(options, &problem, &summary);

  TrimResult result;
  result.iterations = std::max(0, static_cast<int>(summary.iterations.size()) - 1);
  double residual[kUnknowns];
  TrimResidual{a, c}(z, residual);
  bool finite = true;
  for (double r : residual) {
    finite = finite && std::isfinite(r);
    result.residual = std::max(result.residual, std::abs(r));
  }
  // A model that cannot be evaluated there (a non-finite residual: Ceres then stops at once) has no
  // trim; its residual is reported as infinite, never as a small number (std::max drops a NaN).
  if (!finite) result.residual = std::numeric_limits<double>::infinity();
  ControlVector<double> u;
  AssembleState(a, c, z, result.state, u);
  result.controls = u;
  result.roll_rad = z[4];
  result.pitch_rad = z[5];
  RotorcraftOutputs<double> out;
  StateVector<double> x_dot;
  EvaluateRotorcraft(a, result.state, u, FrozenAir<double>(c), x_dot, &out);
  result.main_rotor_power_w = out.main_rotor_power_w;
  result.tail_rotor_power_w = out.tail_rotor_power_w;
  result.engine_power_w = out.engine_torque_nm * a.main_rotor.omega_rad_s / a.engine.transmission_efficiency;
  result.thrust_coefficient = out.thrust_coefficient;
  const ControlRange ranges[4] = {a.controls.collective, a.controls.longitudinal_cyclic, a.controls.lateral_cyclic,
                                  a.controls.pedal};
  if (a.controls.has_mixing) {
    // Margins of the pilot's sticks, through the mixing (each stick 0 .. 100 %).
    result.has_sticks = true;
    result.sticks_pct = SticksFromBladeAngles(a.controls, {u[0], u[1], u[2], u[3]});
    const int stick_of_control[4] = {2, 1, 0, 3};  // collective, longitudinal, lateral, pedal
    for (int i = 0; i < 4; ++i) {
      const double s = result.sticks_pct[stick_of_control[i]];
      result.control_margins_pct[i] = std::min(s, 100.0 - s);
    }
  } else {
    for (int i = 0; i < 4; ++i) result.control_margins_pct[i] = MarginPct(ranges[i], u[i]);
  }

  result.converged = finite && summary.IsSolutionUsable() && result.residual < kTrimTolerance;
  static const char* kControlNames[4] = {"collective", "longitudinal cyclic", "lateral cyclic", "pedal"};
  if (!result.converged) {
    const double torque_limit = a.engine.max_power_w * a.engine.transmission_efficiency / a.main_rotor.omega_rad_s;
    if (!finite) result.failure = "the model cannot be evaluated in this condition (a non-finite residual)";
    else if (out.engine_torque_nm >= torque_limit * (1 - 1e-9)) result.failure = "no power margin: the engine is at its power limit";
    else result.failure = "no trim found (residual " + std::to_string(result.residual) + " after " + std::to_string(result.iterations) + " iterations)";
  }
  for (int i = 0; i < 4 && result.failure.empty(); ++i)
    if (result.control_margins_pct[i] < 0) {
      result.converged = false;
      result.failure = std::string(kControlNames[i]) + " beyond its stop: the condition cannot be trimmed within the control travel";
    }
  return result;
}

}  // namespace deckwake::fits
