#pragma once
// Where the air-wake is sampled on the helicopter (seed 001, "Aerodynamic Model CFD Integration";
// seed 000 sec. 3.2, multi-element model): fuselage centre of pressure, horizontal stabiliser, fin,
// tail-rotor hub, main-rotor hub, and four rotor-disc points at 75 % radius at blade azimuths
// 0 / 90 / 180 / 270 deg (from aft in the direction of rotation) on the tip-path plane (seed 001
// eq. 5: disc -> hub -> body), i.e. lifted by the flapping beta0 + beta1c cos psi + beta1s sin psi;
// all from the CG in B.
#include <array>

#include "engine/core/units.h"
#include "engine/rotorcraft/aircraft.h"
#include "engine/rotorcraft/rotorcraft_model.h"
#include "engine/core/vector_math.h"

namespace deckwake::rotorcraft {

enum ElementPoint { kFuselagePoint = 0, kStabiliserPoint, kFinPoint, kTailRotorPoint, kHubPoint, kDisk0, kDisk90, kDisk180, kDisk270, kElementPointCount };
inline constexpr const char* kElementPointNames[kElementPointCount] = {"fuselage", "stabiliser", "fin", "tail_rotor", "hub",
                                                                       "disk000", "disk090", "disk180", "disk270"};

/// @param flap beta0, beta1c, beta1s [rad] (rotor coordinates, as in the state); zero: the hub plane.
inline std::array<Vec3d, kElementPointCount> ElementPointsB(const Aircraft& a, const double flap[3] = nullptr) {
  std::array<Vec3d, kElementPointCount> p;
  p[kFuselagePoint] = a.fuselage.reference_point_m;
  p[kStabiliserPoint] = a.horizontal_stabiliser.position_m;
  p[kFinPoint] = a.fin.position_m;
  p[kTailRotorPoint] = a.tail_rotor.hub_position_m;
  p[kHubPoint] = a.main_rotor.hub_position_m;
  const frames::Rotation<double> R_BH = HubToBody(a.main_rotor);
  const double s = a.main_rotor.counterclockwise_from_above ? 1.0 : -1.0;  // H' -> H mirrors y
  for (int k = 0; k < 4; ++k) {
    const double psi = units::DegToRad(90.0 * k), r = 0.75 * a.main_rotor.radius_m;
    const double beta = flap ? flap[0] + flap[1] * math::Cos(psi) + flap[2] * math::Sin(psi) : 0.0;
    // r (cos beta e_r - sin beta e_z) in H' (up is -z), mirrored to H.
    const Vec3d in_H{-r * math::Cos(beta) * math::Cos(psi), s * r * math::Cos(beta) * math::Sin(psi), -r * math::Sin(beta)};
    p[kDisk0 + k] = a.main_rotor.hub_position_m + R_BH * in_H;
  }
  return p;
}

/// The multi-element rotor coupling (issue 3, after seed 001): w_i the air velocity along the disc
/// normal at the five disc points (hub and 75 % R at 0/90/180/270 deg), positive down, in m/s;
/// returns (v0_sh, vs_sh, vc_sh) divided by Omega R: v0 = mean(w) - w_hub, vc = (w_0 - w_180) / 1.5,
/// vs = (w_90 - w_270) / 1.5 (the harmonic inflow lambda_c r/R cos psi at r/R = 0.75 either side).
inline std::array<double, 3> RotorInflowPerturbation(const double w_hub, const double w_disk[4], double omega_R) {
  const double mean = (w_hub + w_disk[0] + w_disk[1] + w_disk[2] + w_disk[3]) / 5.0;
  return {(mean - w_hub) / omega_R, (w_disk[1] - w_disk[3]) / 1.5 / omega_R, (w_disk[0] - w_disk[2]) / 1.5 / omega_R};
}

}  // namespace deckwake::rotorcraft
