#pragma once
// Linearisation about a trim point: the A and B matrices of the full model, differentiated exactly
// by ceres::Jet through the same templated model, in Euler-angle attitude (as published derivatives
// are); the classic 8-state rigid-body model with the rotor states (flapping, inflow, rotor speed,
// governor) residualised (quasi-steady rotor, Padfield ch. 4); the stability and control derivatives
// by name, per unit mass or inertia, SI; and the eigenvalues of both.
#include <complex>
#include <map>
#include <string>
#include <vector>

#include "engine/rotorcraft/aircraft.h"
#include "fits/trim.h"

namespace deckwake::fits {

struct Linearization {
  std::vector<std::string> state_names;    ///< full model: u v w p q r phi theta psi, then the rotor states
  std::vector<std::string> control_names;  ///< theta0 theta1s theta1c theta0T
  std::vector<std::vector<double>> A, B;   ///< full model, SI and radians
  // The rigid-body model and the derivatives below are residualised from the full model's
  // low-frequency limit, in which the blades' flap inertia rides with the airframe (the hub's
  // angular accelerations out of the flapping, linearization.cpp); A, B and eigenvalues_full are of
  // the full model as it flies.
  std::vector<std::string> rigid_state_names;  ///< u w q theta v p phi r (Padfield's order)
  std::vector<std::vector<double>> A_rigid, B_rigid;
  std::vector<std::complex<double>> eigenvalues_rigid, eigenvalues_full;  ///< sorted by real part
  /// Mode shapes: the eigenvector of each eigenvalue above (same order), scaled so that its largest
  /// component is 1 (rigid: over u w q theta v p phi r; full: over state_names).
  std::vector<std::vector<std::complex<double>>> modes_rigid, modes_full;
  /// Xu, Xw, Xq, Zu, ..., and control derivatives X_theta0, ...: the model's own basis, every rotor
  /// state (flapping, the three inflow states, rotor speed, governor) residualised. A_rigid, B_rigid
  /// and eigenvalues_rigid are on this basis.
  std::map<std::string, double> derivatives;
  /// The same derivatives with the inflow harmonics lambda_s, lambda_c held at trim and the other
  /// rotor states residualised: the basis of published Helisim and GenHel derivative sets, whose
  /// quasi-steady rotor has no harmonic inflow dynamics to residualise (issue 10; in hover the
  /// residualised harmonics lower the effective Lock number, Padfield ch. 4).
  std::map<std::string, double> derivatives_harmonics_held;
};

/// The nonlinear model in the linear state's coordinates (state_names order, Euler attitude), for
/// checking A and B against finite differences. x_euler: 20 values, u: 4, x_dot: 20.
void EvaluateEulerStateModel(const rotorcraft::Aircraft& aircraft, const FlightCondition& condition, const double* x_euler,
                             const double* u, double* x_dot);

/// The trim state in the linear state's coordinates (20 values, state_names order).
void EulerStateOfTrim(const TrimResult& trim, double* x_euler);

/// @param trim a converged trim of `aircraft` in `condition`.
Linearization Linearize(const rotorcraft::Aircraft& aircraft, const FlightCondition& condition, const TrimResult& trim);

}  // namespace deckwake::fits
