#pragma once
// The multi-loop pilot's gains, scheduled on the relative wind (docs/pilot_model.md). The
// engine only evaluates them; they are synthesised in fits/pilot_gain_synthesis.h from each
// aircraft's linearised model (DESIGN.md: the engine depends on no other folder).
#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <type_traits>
#include <vector>

#include "engine/core/demand.h"
#include "engine/core/interpolation.h"
#include "engine/core/scalar.h"
#include "engine/core/units.h"
#include "engine/core/vector_math.h"

namespace deckwake::pilot {

/// Indices of the scheduled values. Loop structure (docs/pilot_model.md, block diagram):
///   longitudinal: v_cmd = v_ref + Kp e; theta_cmd = theta_ff - a_ref/g + Kv (v_cmd - v + Ki int + Td (a_ref - a))/g;
///                 stick = stick_ff + Ktheta ((theta_cmd - theta + Ki int) - Tlead q)
///   lateral:      the same with phi, p and the sign of the acceleration feed-forward (+a_ref/g)
///   vertical:     w_cmd = w_ref + Kp e_z; stick = stick_ff + Kw (w_cmd - w + Ki int)
///   heading:      stick = stick_ff + Kpsi ((e_psi + Ki int) - Tlead r)
namespace gain {
enum : int {
  kPositionX,             ///< [1/s] Kp, longitudinal position -> velocity command
  kVelocityX,             ///< [rad/(m/s) x g = 1/s] Kv, velocity error -> pitch command (times 1/g)
  kVelocityIntegralX,     ///< [1/s] Ki, integral of the velocity error
  kVelocityLeadX,         ///< [s] Td on the acceleration error (the PID pilot's derivative)
  kPitch,                 ///< [%/rad] Ktheta, pitch-attitude error -> longitudinal stick
  kPitchLead,             ///< [s] Tlead on the pitch rate q
  kPitchIntegral,         ///< [1/s] Ki, integral of the pitch-attitude error
  kPositionY,             ///< [1/s]
  kVelocityY,             ///< [1/s]
  kVelocityIntegralY,     ///< [1/s]
  kVelocityLeadY,         ///< [s]
  kRoll,                  ///< [%/rad]
  kRollLead,              ///< [s]
  kRollIntegral,          ///< [1/s]
  kPositionZ,             ///< [1/s] Kp, height error -> vertical-speed command
  kVerticalSpeed,         ///< [%/(m/s)] Kw, vertical-speed error -> collective stick
  kVerticalSpeedIntegral, ///< [1/s]
  kHeading,               ///< [%/rad] Kpsi, heading error -> pedal
  kHeadingLead,           ///< [s]
  kHeadingIntegral,       ///< [1/s]
  kTrimPitch,             ///< [rad] free-air trim pitch attitude at this airspeed (feed-forward)
  kTrimRoll,              ///< [rad]
  kTrimStickLateral,      ///< [%] free-air trim sticks at this airspeed (feed-forward), kStickNames order
  kTrimStickLongitudinal,
  kTrimStickCollective,
  kTrimStickPedal,
  /// The acceleration feed-forward: the accelerated trim's change of roll and pitch attitude [rad] and
  /// of the sticks [%, kStickNames order] per m/s^2 of the CG's acceleration along x, y and z of the
  /// heading frame (fits/pilot_loop_analysis.h, AcceleratedTrimSensitivity), 6 outputs x 3 axes: the
  /// value for output o and axis a is at AccelerationFeedForward(o, a).
  kAccelerationFeedForward,
  kCount = kAccelerationFeedForward + 18
};
/// The acceleration feed-forward's outputs.
inline constexpr int kAccelerationRoll = 0, kAccelerationPitch = 1, kAccelerationStick = 2;
/// Index of the feed-forward of `output` (kAccelerationRoll, kAccelerationPitch, or kAccelerationStick
/// plus a stick) per unit acceleration along `axis` (0 x, 1 y, 2 z).
constexpr int AccelerationFeedForward(int output, int axis) { return kAccelerationFeedForward + 3 * output + axis; }
}  // namespace gain

/// The gains over the relative wind a deck pilot meets (docs/pilot_model.md, "Gain schedule"): the
/// aircraft's velocity relative to the local mean air, in polar form in its heading frame (speed, and
/// azimuth from the nose toward the right: 0 forward flight, 90 deg flight to the right, 180 deg
/// rearward). Rays at `azimuth_count` equally spaced azimuths from 0 share the speed axis; its first
/// point, 0, is the hover, the same values on every ray. Values are bilinear in (speed, azimuth),
/// periodic in azimuth and held beyond the last speed, so no value jumps anywhere; below the second
/// speed point the azimuth's weight fades with the speed to none in hover (the blend where the
/// direction is undefined). A ray that ends before the last speed (no trim, or no accepted design)
/// holds its last designed point's gains out to the end, and its feed-forward values (the trims and
/// the acceleration feed-forward) from its last point that trims (fits/pilot_gain_synthesis.cpp). One
/// ray: a schedule on speed alone.
struct PilotGainSchedule {
  std::vector<double> airspeed_mps;  ///< [m/s] ascending speed points, the first 0 (hover)
  int azimuth_count = 1;             ///< rays at azimuths 360 deg x r / azimuth_count, r = 0 .. count - 1
  /// Each (azimuth_count x airspeed_mps.size()), ray by ray: values[i][r * airspeed_mps.size() + s].
  std::array<std::vector<double>, gain::kCount> values;
};

/// [deg] The azimuth of ray `ray` of a schedule with `azimuth_count` rays (from the nose toward the right).
inline double RayAzimuthDeg(int ray, int azimuth_count) { return 360.0 * ray / azimuth_count; }

/// The schedule at one relative wind: the cell is found once (per lane for packs) and serves every
/// value looked up; the interpolation carries the derivative for differentiable scalars. Holds a
/// reference to the schedule; use it while the schedule lives.
template <typename T>
class GainScheduleLookup {
 public:
  /// `forward_mps`, `right_mps`: [m/s] the aircraft's velocity relative to the local mean air, along
  /// its heading and to its right (horizontal).
  GainScheduleLookup(const PilotGainSchedule& g, const T& forward_mps, const T& right_mps) : g_(g) {
    DECKWAKE_DEMAND(g.azimuth_count >= 1 && g.airspeed_mps.size() >= 2 && g.airspeed_mps.front() == 0.0);
    if constexpr (kIsPack<T>) {
      for (int i = 0; i < T::kLanes; ++i) cells_[static_cast<std::size_t>(i)] = Locate<double>(forward_mps.v[i], right_mps.v[i]);
    } else {
      cells_[0] = Locate<T>(forward_mps, right_mps);
    }
  }
  /// Value `index` (gain::) at the relative wind.
  T operator()(int index) const {
    const std::vector<double>& y = g_.values[static_cast<std::size_t>(index)];
    if constexpr (kIsPack<T>) {
      T r;
      for (int i = 0; i < T::kLanes; ++i) r.v[i] = Interpolate(y, cells_[static_cast<std::size_t>(i)]);
      return r;
    } else {
      return Interpolate(y, cells_[0]);
    }
  }

 private:
  using Lane = std::conditional_t<kIsPack<T>, double, T>;
  struct Cell {
    std::size_t ray_a = 0, ray_b = 0, speed = 0;  ///< the two rays around the azimuth, the speed segment
    Lane azimuth_fraction{}, speed_fraction{};     ///< [0, 1] toward ray_b, toward the next speed point
  };
  static constexpr std::size_t kLanes = [] {
    if constexpr (kIsPack<T>) return static_cast<std::size_t>(T::kLanes);
    else return std::size_t{1};
  }();

  template <typename S>
  Cell Locate(const S& forward, const S& right) const {
    Cell c;
    const std::vector<double>& x = g_.airspeed_mps;
    const S speed = math::Hypot(forward, right);
    const AxisPosition at = LocateOnAxis(x, ValueOf(speed));
    c.speed = at.cell;
    if (ValueOf(speed) >= x.back()) {
      c.speed_fraction = S(1.0);  // held beyond the last point
    } else {
      c.speed_fraction = (speed - S(x[at.cell])) * S(1.0 / (x[at.cell + 1] - x[at.cell]));
    }
    if (g_.azimuth_count == 1 || !(ValueOf(speed) > 0.0)) return c;  // one ray, or hover: no direction
    const double rays_per_rad = g_.azimuth_count / (2.0 * units::kPi);
    S azimuth = math::Atan2(right, forward);  // (-pi, pi]
    if (ValueOf(azimuth) < 0) azimuth = azimuth + S(2.0 * units::kPi);
    const S u = azimuth * S(rays_per_rad);
    // The ray below, held inside 0 .. count - 1 (a non-finite wind, which a trial ends on, reads ray 0).
    const double below = std::floor(ValueOf(u));
    const std::size_t ray = below >= 1 ? std::min(static_cast<std::size_t>(below), static_cast<std::size_t>(g_.azimuth_count - 1)) : 0;
    c.ray_a = ray;
    c.ray_b = (ray + 1) % static_cast<std::size_t>(g_.azimuth_count);
    c.azimuth_fraction = u - S(static_cast<double>(ray));
    return c;
  }
  Lane Interpolate(const std::vector<double>& y, const Cell& c) const {
    const std::size_t n = g_.airspeed_mps.size();
    auto along = [&](std::size_t ray) {
      const double y0 = y[ray * n + c.speed], y1 = y[ray * n + c.speed + 1];
      return Lane(y0) + c.speed_fraction * Lane(y1 - y0);
    };
    const Lane a = along(c.ray_a);
    if (c.ray_a == c.ray_b) return a;
    return a + c.azimuth_fraction * (along(c.ray_b) - a);
  }

  const PilotGainSchedule& g_;
  std::array<Cell, kLanes> cells_{};
};

}  // namespace deckwake::pilot
