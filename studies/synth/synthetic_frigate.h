#pragma once
// `deckwake db synth`: a synthetic La Fayette-class frigate air-wake database, generated from a
// documented analytic bluff-body model (docs/synthetic_frigate.md) and written in exactly the format
// users bring their own data in. It is SYNTHETIC: no measured data is claimed. It stands in for the
// ONERA campaign of seed 000 (sec. 2.1): 50 kt at beta 0, 15 and 180 deg; 25 kt at beta 0; 50 kt at
// beta 15 with the ship banked 10 deg, on seed 000's measurement planes.
//
// The model reproduces what seed 000 sec. 2.3-2.5 reports and lands near the box-frigate CFD and
// marine-boundary-layer figures of shared/data/airwake_facts.md. Its PSD tables are what a
// wind-tunnel campaign would deliver: Welch estimates of finite Gaussian records drawn from the
// model spectra (fits/welch.h), with their chi-square scatter, so fitting them is a real task.
#include <cstdint>

#include "engine/airwake/ship_database.h"
#include "engine/core/vec3.h"

namespace deckwake::synth {

/// One configuration of the synthetic campaign.
struct SyntheticCase {
  double wind_kt = 50;
  double beta_deg = 0;
  double phi_deg = 0;
};

/// The analytic model (all velocities normalised by the reference wind speed V, frames as S).
/// Every coefficient and what it is calibrated to is in docs/synthetic_frigate.md.
class SyntheticFrigateModel {
 public:
  SyntheticFrigateModel();

  const airwake::ShipGeometry& geometry() const { return geometry_; }
  const airwake::BoundaryLayerProfile& boundary_layer() const { return boundary_layer_; }
  double reference_height_m() const { return 10.0; }

  /// Um / V at p_S (boundary layer included), in the configuration's S frame.
  Vec3d MeanRatio(const SyntheticCase& c, const Vec3d& p_S) const;
  /// Standard deviation of the ship-wake turbulence / V per S component (atmosphere excluded).
  Vec3d WakeSigmaRatio(const SyntheticCase& c, const Vec3d& p_S) const;
  /// [Hz] peak frequency of the wake turbulence: Strouhal number on hangar height times V / H.
  double WakePeakFrequency(const SyntheticCase& c) const;
  /// Model one-sided PSD of u/V, v/V or w/V [1/Hz] at p_S: atmosphere plus wake.
  double NormalisedPsd(const SyntheticCase& c, const Vec3d& p_S, int component, double frequency_hz) const;

 private:
  struct WakeCoordinates {
    double s = 0;        // [-] downstream distance from the hangar's lee face / hangar height
    double eta = 0;      // [m] across-wind offset from the wake centre line (positive to the right of the flow, z down)
    double half_width = 0;  // [m] wake half width at s
    double ramp = 0;     // [-] 0 upstream of the lee face, 1 downstream (C1 ramp)
    double height = 0;   // [m] above the deck
    Vec3d along, across; // unit vectors in S: air direction and its horizontal normal to the right (z down)
  };
  WakeCoordinates Coordinates(const SyntheticCase& c, const Vec3d& p_S) const;
  double HeightAboveSea(const SyntheticCase& c, const Vec3d& p_S) const;

  airwake::ShipGeometry geometry_;
  airwake::BoundaryLayerProfile boundary_layer_;
};

/// The measured volume's rules of the frigate databases deckwake makes (this synthetic one and the CFD
/// cases' ship descriptions, studies/cfd): the aft face open with a 15 m blend to the free stream, the
/// sides 8 m, the top 10 m, the hangar face (forward) and the flight deck (bottom) held; mirror
/// symmetric, sideslips up to 15 deg apart interpolated, no speed similarity.
void SetFlightDeckVolumeRules(airwake::ShipDatabase& db);

/// The whole database (fields in S, PSD tables as simulated Welch estimates), deterministic for a seed.
airwake::ShipDatabase SynthesizeFrigateDatabase(std::uint64_t seed);

/// The seed the shipped default database was generated with.
inline constexpr std::uint64_t kShippedDatabaseSeed = 1;

}  // namespace deckwake::synth
