#pragma once
// The air-wake seen by the helicopter at one instant (seed 001 eqs. 3-5): the frame chain B -> W -> S
// for the sampled points, the wake's mean and synthesised turbulence in S, and S -> W for the
// velocities; mass point (the CG) or multi-element (engine/rotorcraft/element_points.h), with the
// turbulence phase identical, independent or convected between the points (trial_spec.h).
#include <array>
#include <optional>
#include <vector>

#include "engine/airwake/airwake_model.h"
#include "engine/airwake/filter_turbulence.h"
#include "engine/airwake/spectrum_refresh.h"
#include "engine/rotorcraft/aircraft.h"
#include "engine/rotorcraft/element_points.h"
#include "engine/rotorcraft/ground_effect.h"
#include "engine/rotorcraft/rotorcraft_model.h"
#include "engine/ship/ship_pose.h"
#include "engine/turbulence/delay_line.h"
#include "engine/core/units.h"
#include "engine/turbulence/sum_of_cosines.h"
#include "studies/trial/trial_spec.h"

namespace deckwake::trial {

class AirSampler {
 public:
  AirSampler(const TrialSpec& spec, const airwake::AirwakeModel& wake, const rotorcraft::Aircraft& aircraft);

  ship::ShipPose Pose(double t) const {
    if (fixed_pose_) return *fixed_pose_;
    return spec_.ship_motion.PoseAt(t, wake_.database().geometry.deck_height_m, units::DegToRad(spec_.phi_deg));
  }
  /// The deck's mean pose (no ship motion; the static bank kept): the frame a pilot holds station in.
  const ship::ShipPose& MeanPose() const { return mean_pose_; }
  /// Deck reference point in W, the ship's steady travel included.
  Vec3d ShipOrigin_W(double t, const ship::ShipPose& pose) const {
    return Vec3d{condition_.ship_speed_mps * t, 0, 0} + pose.p_WS_W;
  }
  Vec3d ShipVelocity_W() const { return {condition_.ship_speed_mps, 0, 0}; }

  /// Mean air (no turbulence) at the elements for a CG position and attitude: for trim.
  rotorcraft::AirAtElements<double> MeanAir(double t, const Vec3d& p_WB_W, const frames::Rotation<double>& R_WB, double omega,
                                            const double flap[3]) const;

  /// Air at the elements for the current step (advances the turbulence by one step); `mean_air_W`
  /// and `domain` (optional) receive the mean air at the first sampled point (the CG, or the
  /// fuselage point) and how the wake there was answered.
  rotorcraft::AirAtElements<double> Step(double t, const Vec3d& p_WB_W, const Vec3d& v_WB_W, const frames::Rotation<double>& R_WB,
                                         double omega, const double flap[3], Vec3d* mean_air_W = nullptr,
                                         airwake::Domain* domain = nullptr);

  /// [m] The main-rotor hub's height above the deck plane (along the deck's normal) at the last
  /// Step: what the rotor's ground effect was computed from.
  double RotorHeightDeck_m() const { return rotor_height_deck_m_; }

  /// [bytes] the heap memory the sampler holds for its trial (synthesiser, delay line, work arrays);
  /// empty with filter turbulence (its processes are allocated as the trial meets them).
  std::optional<std::size_t> HeapBytes() const;

  /// The cosine synthesiser (null with filters or without turbulence): its amplitudes, for tests.
  const turbulence::CosineSynthesizer* synthesizer() const { return synth_ ? &*synth_ : nullptr; }

 private:
  /// The wake's mean at the sampled points, with what the turbulence needs to look up their PSDs.
  struct SampledMean {
    double t_s = 0;
    ship::ShipPose pose;
    airwake::WakeState state;
    std::array<Vec3d, rotorcraft::kElementPointCount> points_B, p_S, air_W;
    std::array<airwake::PointStencil, rotorcraft::kElementPointCount> stencil;
    airwake::Domain domain = airwake::Domain::kMeasured;  ///< at the first point
    double rotor_height_deck_m = 0;  ///< [m] the hub above the deck plane
    double ground_effect = 0;        ///< [-] the ground's image term over the rotor (ground_effect.h)
  };

  /// The wake state for the ship at `pose` (its bank and yaw set the configuration weights).
  airwake::WakeState State(const ship::ShipPose& pose) const { return fixed_state_ ? *fixed_state_ : Resolve(pose); }
  /// The wake state at `pose`; in the free stream alone (TrialSpec::air) without any configuration,
  /// so that every point is answered by the boundary layer and the atmosphere.
  airwake::WakeState Resolve(const ship::ShipPose& pose) const;
  /// `near` (optional): the points' stencil cells a step ago, where each search starts.
  SampledMean SampleMean(double t, const Vec3d& p_WB_W, const frames::Rotation<double>& R_WB, const double flap[3],
                         const std::array<airwake::AirwakeModel::StencilCells, rotorcraft::kElementPointCount>* near = nullptr) const;
  // Identical or independent phases: one synthesiser channel per point and component (identical
  // phases share their slots, see the constructor).
  void AddTurbulence(SampledMean& m);
  // Convected: the air flows past the helicopter at the hub's mean relative velocity; a point's eddies
  // are the most upstream point's, one convection time (along-flow distance / speed) later, scaled to
  // the point's own turbulence level (the square root of its PSD integral over the terms; with filters,
  // of its target variance).
  void AddConvectedTurbulence(const Vec3d& v_WB_W, const frames::Rotation<double>& R_WB, SampledMean& m);
  // True when point p's spectra are due a new evaluation (spectrum_refresh.h).
  bool SpectrumDue(int p, const SampledMean& m);
  // The element air velocities, and the five rotor-disk points turned into the inflow perturbation.
  rotorcraft::AirAtElements<double> Assemble(const SampledMean& m, const frames::Rotation<double>& R_WB, double omega) const;

  const TrialSpec& spec_;
  const airwake::AirwakeModel& wake_;
  const rotorcraft::Aircraft& aircraft_;
  airwake::WindCondition condition_;
  ship::ShipPose mean_pose_;                  ///< MeanPose(), computed once
  std::optional<ship::ShipPose> fixed_pose_;  ///< the pose at every time, when the trial has no ship motion
  std::optional<airwake::WakeState> fixed_state_;  ///< the wake state for it
  Vec3d shaft_down_B_;                         ///< the main rotor's shaft, down, in B
  rotorcraft::DeckOutline deck_;               ///< the flight deck's outline in S (ground effect)
  double rotor_height_deck_m_ = 0;             ///< RotorHeightDeck_m()
  int point_count_ = 1;
  std::optional<turbulence::CosineSynthesizer> synth_;
  std::optional<airwake::FilterTurbulence> filters_;  ///< turbulence.method "filters" instead of synth_
  bool convected_ = false;
  std::optional<turbulence::DelayLine> history_;
  std::vector<double> psd_, turbulence_;
  std::array<airwake::SpectrumRefresh, rotorcraft::kElementPointCount> refresh_;
  double variance_[rotorcraft::kElementPointCount][3] = {};  ///< [(m/s)^2] convected: each point's, as last evaluated
  int upstream_ = -1;  ///< convected: the point whose spectra drive the synthesiser
  std::array<airwake::AirwakeModel::StencilCells, rotorcraft::kElementPointCount> last_cells_;  ///< the points' stencil cells of the last step
  bool has_last_cells_ = false;
};

}  // namespace deckwake::trial
