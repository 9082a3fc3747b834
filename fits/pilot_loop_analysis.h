#pragma once
// The linear model of aircraft plus multi-loop pilot (docs/pilot_model.md, "Gain synthesis"): the
// aircraft's linearisation at a trim point, with the CG position added and the controls in stick
// percent, closed by the pilot's nine loops (engine/pilot/multi_loop_pilot.h) with the human
// operator's delay and neuromuscular lag exact in the frequency domain (e^{-j w tau} / (1 + j w T_N)).
// Each loop is broken at its own output with every other loop closed, the usual way of measuring
// one loop of a multi-loop system: its loop transfer L(j w) (negative-feedback convention: the closed
// loop is 1 / (1 + L)), its crossover frequency (|L| = 1) and phase margin (180 deg + arg L).
#include <array>
#include <complex>
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "engine/pilot/human_operator.h"
#include "engine/pilot/pilot_gains.h"
#include "engine/rotorcraft/aircraft.h"
#include "fits/linearization.h"

namespace deckwake::fits {

/// The pilot's loops, each broken at its own output signal.
enum class PilotLoop : int {
  kPitchAttitude,          ///< at the longitudinal stick
  kRollAttitude,           ///< at the lateral stick
  kVerticalSpeed,          ///< at the collective stick
  kHeading,                ///< at the pedal
  kLongitudinalVelocity,   ///< at the pitch-attitude command
  kLateralVelocity,        ///< at the roll-attitude command
  kLongitudinalPosition,   ///< at the longitudinal velocity command
  kLateralPosition,        ///< at the lateral velocity command
  kHeight,                 ///< at the vertical-speed command
};
inline constexpr int kPilotLoopCount = 9;
inline constexpr const char* kPilotLoopNames[kPilotLoopCount] = {
    "pitch_attitude", "roll_attitude", "vertical_speed", "heading", "longitudinal_velocity",
    "lateral_velocity", "longitudinal_position", "lateral_position", "height"};

/// One schedule point's gains (a column of PilotGainSchedule::values).
using PilotGainPoint = std::array<double, pilot::gain::kCount>;

/// The aircraft's linear model with positions and sticks: x' = A x + B sticks, y = C x with outputs
/// (x, y, z of the CG in the trim heading's frame [m], their rates [m/s], phi, theta, psi [rad],
/// p, q, r [rad/s]).
struct LinearPilotPlant {
  Eigen::MatrixXd A, B, C;  ///< (23 x 23), (23 x 4, per % of stick, kStickNames order), (12 x 23)
  /// (8 x 4) the rigid-body control derivatives per % of stick with the rotor states residualised
  /// (quasi-steady rotor; rows u w q theta v p phi r): the sense in which each stick moves the aircraft.
  Eigen::MatrixXd B_quasi_steady;
  double airspeed_mps = 0;
  /// The same model in Hessenberg coordinates, A = Q H Q^T (H upper Hessenberg), for PlantResponse:
  /// H, Q^T B and C Q (Laub 1981, "Efficient multivariable frequency response computations").
  Eigen::MatrixXd hessenberg_A, hessenberg_B, hessenberg_C;
};
inline constexpr int kPlantOutputCount = 12;

/// @param linearization of `aircraft` at a trim with heading 0 (fits/linearization.h).
LinearPilotPlant MakeLinearPilotPlant(const rotorcraft::Aircraft& aircraft, const Linearization& linearization,
                                      const TrimResult& trim, double airspeed_mps);

/// The plant's frequency response P(j w) = C (j w I - A)^-1 B (outputs x sticks), solved in the
/// plant's Hessenberg coordinates: O(n^2) per frequency instead of a dense factorisation's O(n^3).
using PlantResponseMatrix = Eigen::Matrix<std::complex<double>, kPlantOutputCount, rotorcraft::kStickCount>;
PlantResponseMatrix PlantResponse(const LinearPilotPlant& plant, double omega_rad_s);

/// The quasi-steady accelerated trim (docs/pilot_model.md, "Feed-forward"): the change of
/// roll and pitch attitude [rad] and of the sticks [%] that holds a constant acceleration of the CG
/// [m/s^2] along x, y, z of the trim heading's frame W, starting from the trim: body rates zero, the
/// rotor states in equilibrium, the heading held and the CG's velocity in W its trim value at that
/// instant (Padfield ch. 4's trim equations with an inertial acceleration on the right-hand side). For
/// a rigid body in hover it is pitch = -a_x / g, roll = a_y / g; at speed the aircraft's own
/// aerodynamics (the angle of attack an attitude change makes, the force each stick gives) move it
/// from there. Rows: roll, pitch, then the sticks in kStickNames order; columns a_x, a_y, a_z.
using AccelerationSensitivity = Eigen::Matrix<double, 2 + rotorcraft::kStickCount, 3>;
AccelerationSensitivity AcceleratedTrimSensitivity(const LinearPilotPlant& plant);

/// L(j w) of `loop`, broken at its output, every other loop closed; `response` is PlantResponse at w.
std::complex<double> LoopTransfer(const PlantResponseMatrix& response, const PilotGainPoint& gains,
                                  const pilot::HumanOperatorParameters& human, PilotLoop loop, double omega_rad_s);
/// L(j w) of `loop` for two gain sets that differ only in that loop's own values (its gain, lead and
/// integral: its own row of the pilot's laws, which the loop broken at its output does not feed back),
/// from one factorisation.
std::array<std::complex<double>, 2> LoopTransferPair(const PlantResponseMatrix& response, const PilotGainPoint& gains,
                                                     const PilotGainPoint& other_own_gains, const pilot::HumanOperatorParameters& human,
                                                     PilotLoop loop, double omega_rad_s);
/// L(j w) of every loop at once, PilotLoop order (the pilot's laws built once for the nine).
std::array<std::complex<double>, kPilotLoopCount> LoopTransfers(const PlantResponseMatrix& response, const PilotGainPoint& gains,
                                                                const pilot::HumanOperatorParameters& human, double omega_rad_s);
std::complex<double> LoopTransfer(const LinearPilotPlant& plant, const PilotGainPoint& gains,
                                  const pilot::HumanOperatorParameters& human, PilotLoop loop, double omega_rad_s);

struct LoopMeasurement {
  /// [rad/s] the gain crossover: the lowest frequency where |L| falls through 1 (0: none in 0.01..50 rad/s)
  double crossover_rad_s = 0;
  double phase_margin_deg = 0;        ///< 180 + arg L there, in (-180, 180]
  int crossings = 0;                  ///< how often |L| passes through 1 (a resonance can add crossings)
  std::vector<double> falling_rad_s;  ///< [rad/s] every frequency where |L| falls through 1, ascending
  double worst_phase_margin_deg = 0;  ///< the smallest phase margin over every crossing
};
/// The plant's response at MeasureLoops' scan frequencies (0.01..50 rad/s, 400 log-spaced points):
/// fixed for a plant, so a design that measures its loops again after each regression computes it once.
struct PlantScan {
  std::vector<double> log_w;                 ///< [log(rad/s)]
  std::vector<PlantResponseMatrix> response;  ///< PlantResponse at each
};
PlantScan ScanPlant(const LinearPilotPlant& plant);

/// Every loop's crossover and phase margins: a scan of 0.01..50 rad/s (400 log-spaced points), each
/// crossing then refined (regula falsi) to 1e-12 in log|L|. `scan` is ScanPlant(plant).
std::array<LoopMeasurement, kPilotLoopCount> MeasureLoops(const LinearPilotPlant& plant, const PlantScan& scan, const PilotGainPoint& gains,
                                                          const pilot::HumanOperatorParameters& human);
std::array<LoopMeasurement, kPilotLoopCount> MeasureLoops(const LinearPilotPlant& plant, const PilotGainPoint& gains,
                                                          const pilot::HumanOperatorParameters& human);

/// The eigenvalues of aircraft plus pilot with every loop closed, as a state-space model: the plant,
/// the pilot's six integrators, each stick's neuromuscular lag and its delay as `delay_sections`
/// first-order Pade sections in cascade (a rational stand-in for e^{-s tau}, its phase error about
/// (w tau)^3 / (12 n^2)). All real parts negative: the closed loop is stable.
/// The state matrix of that closed loop (plant states, integrators, then per stick its delay sections and lag).
Eigen::MatrixXd ClosedLoopMatrix(const LinearPilotPlant& plant, const PilotGainPoint& gains, const pilot::HumanOperatorParameters& human,
                                 int delay_sections = 8);
std::vector<std::complex<double>> ClosedLoopEigenvalues(const LinearPilotPlant& plant, const PilotGainPoint& gains,
                                                        const pilot::HumanOperatorParameters& human, int delay_sections = 8);
/// How many of them have a real part above `tolerance` [1/s].
int UnstableCount(const std::vector<std::complex<double>>& eigenvalues, double tolerance = 1e-7);

/// One closed-loop mode: an eigenvalue (the upper one of a complex pair), its natural frequency and
/// damping ratio (a stable real mode has damping 1, an unstable one below 0).
struct ClosedLoopMode {
  std::complex<double> eigenvalue;
  double frequency_rad_s = 0;  ///< [rad/s] |lambda|
  double damping_ratio = 1;    ///< [-] -Re(lambda) / |lambda|
};
/// The closed loop's damping criterion (docs/pilot_model.md, "Damping"): the modes of aircraft plus
/// pilot slower than this must be damped at least kMinClosedLoopDamping. The delay's Pade sections
/// have their own poles near 2 n / tau (107 rad/s for 8 sections and 0.15 s), far above it.
inline constexpr double kDampingCheckFrequencyRadS = 10;
inline constexpr double kMinClosedLoopDamping = 0.35;
/// [rad/s] Poles this close to the origin are integrators with no gain, left out of the check.
inline constexpr double kUnusedIntegratorPole_rad_s = 1e-6;
/// The modes below `max_frequency_rad_s`, in the eigenvalues' order (poles within
/// kUnusedIntegratorPole_rad_s of the origin left out).
std::vector<ClosedLoopMode> ModesBelow(const std::vector<std::complex<double>>& eigenvalues,
                                       double max_frequency_rad_s = kDampingCheckFrequencyRadS);
/// The least damped of the modes below `max_frequency_rad_s` (a default mode of damping 1 when none is).
ClosedLoopMode LeastDampedMode(const std::vector<std::complex<double>>& eigenvalues,
                               double max_frequency_rad_s = kDampingCheckFrequencyRadS);

}  // namespace deckwake::fits
