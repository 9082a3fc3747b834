#pragma once
// Turbulence from spectral filters (seed 001, "Database Implementation Issues"), the alternative to the
// sum of cosines (engine/turbulence/sum_of_cosines.h) for a database fitted by `deckwake db fit`.
//
// Blending rule. The cosine method synthesises the point's target PSD, a weighted sum of node PSDs
// (configuration weight x ship share x trilinear weight, Strouhal-scaled) plus the atmosphere's share.
// Filter outputs cannot be mixed like densities, but independent processes can: with y_g independent
// processes of PSD S_g, sum_g sqrt(W_g) y_g has the PSD sum_g W_g S_g exactly, for W_g >= 0. So:
// - every (configuration, mirror image, shared filter) is one process, Strouhal-scaled for the trial's
//   relative wind (time compressed by V / V_c, output scaled by sqrt(V V_c));
// - a point's weight on a process is the sum over the cell nodes using that filter of
//   configuration weight x ship share x trilinear weight x node gain^2 (nodes whose spectra are alike
//   share a filter, so a point moving between cells keeps its processes and its signal stays continuous);
// - the atmosphere's share drives von Karman filters (engine/turbulence/von_karman_filter.h) with the
//   boundary layer's sigma, L and U at the point's height, split onto the S axes as the cosine method
//   splits the spectra (c^2 and s^2 of the relative wind's sideslip);
// - extrapolation can make weights negative, which no combination of independent processes can do:
//   negative weights are dropped and the others scaled by one factor so that the variance equals the
//   target's (sum of W_g times each process's variance); the spectral shape then follows the positive
//   contributions only. A target variance <= 0 gives no turbulence, as the cosine method clips it.
// Correlated phases (seed 001's spatial correlation): every point has its own processes, as with
// independent phases, but the white noise driving one (configuration, mirror, filter) at the points is
// correlated by the configuration's model, rho_c(p_q - p_r) for the filter's component c at the points'
// current positions, through the Cholesky factor of that matrix (positive definite by construction,
// engine/turbulence/correlation_model.h). Equal filters driven by noises of correlation rho have
// outputs of correlation rho, so neighbouring points see partly coherent turbulence. The atmosphere's
// processes stay independent between points.
// Processes start from their stationary state the first step they are used and are advanced every step
// after that. Philox slots: (point slot << 20) | process key; with identical phases every point uses point
// slot 0 and so shares the processes (each point keeps its own weights), with independent phases each
// point has its own.
//
// Both methods reproduce the same target PSD inside the tables' band; outside it the filters continue the
// fitted model where the tables (and so the cosines) stop.
//
// A moving point: the atmosphere's sigma and L change with height. Its filter is discretised for the
// point's height when first used and again whenever sigma or the time scale L / U has drifted by more
// than kAtmosphereRetune (5 %) from the values it was discretised for (a process shared by several
// points, with identical phases, follows the first point that uses it in a step); the state is rescaled by
// sqrt(T_old / T_new), which keeps it stationary (the state covariance of the time-scaled filter is
// P_1 / T), so the signal stays continuous. Discretising allocates: a step allocates only when a
// process is first used or the atmosphere is retuned, not in steady flight.
#include <cstdint>
#include <span>
#include <vector>

#include "engine/airwake/airwake_model.h"
#include "engine/turbulence/high_frequency_correction.h"
#include "engine/turbulence/spectral_filter.h"

namespace deckwake::airwake {

class FilterTurbulence {
 public:
  struct Options {
    double time_step_s = 0.05;
    std::uint64_t seed = 1, trial_id = 0;
    int point_count = 1;
    bool identical_phases = false;  ///< every point draws from the same processes
    bool correlated = false;        ///< points have their own processes, their noise correlated by the
                                    ///< configurations' spatial correlation models (not with identical_phases)
    turbulence::HighFrequencyCorrection high_frequency;  ///< seed 001's band-pass correction, when enabled
  };

  /// @throws InputError naming the configuration if one that answers `state` has no fitted filters
  ///   (or, for correlated phases, no correlation model).
  FilterTurbulence(const AirwakeModel& model, const WakeState& state, const Options& options);

  /// The fluctuation [m/s, S axes] at each point for the current step, then advances every process.
  /// @throws InputError naming the node, component and configuration when a point's cell holds a node
  ///   whose fit failed (its filter is not trusted) and that node has weight.
  void Step(const WakeState& state, std::span<const Vec3d> p_S, std::span<const PointStencil> stencils,
            const ship::ShipPose& pose, std::span<Vec3d> out);

  /// The target variance [(m/s)^2] of u, v, w at a point (sum of weight x process variance, as Step
  /// combines them), without stepping or activating anything: for scaling convected turbulence.
  Vec3d TargetVariance(const WakeState& state, const Vec3d& p_S, const PointStencil& stencil, const ship::ShipPose& pose);

  std::size_t active_process_count() const { return processes_.size(); }

  static constexpr double kAtmosphereRetune = 0.05;

 private:
  struct Process {
    turbulence::DiscreteFilter filter;
    double state[turbulence::kMaxFilterOrder] = {};
    double variance = 0;  ///< C P C^T
    std::uint32_t slot = 0;
    double output = 0;    ///< this step's value
    double sigma_mps = 0, time_scale_s = 0;  ///< atmosphere processes: what the filter was discretised for
    std::uint32_t checked_step = 0;          ///< step (+1) at which its retune was last decided
  };
  // One weighted process (or, for TargetVariance, one weighted variance) of a point's component.
  struct Term {
    int process;      ///< -1 when only the variance is asked
    double weight;
    double variance;  ///< of the process [(m/s)^2]
  };
  static constexpr int kMaxTerms = 8 * DomainAnswer::kMaxWeights + 2;
  // The terms of component i at a point; with `activate` the processes are activated, and with `retune`
  // the atmosphere's retuned to the point's height.
  int GatherTerms(const WakeState& state, const Vec3d& p_S, const PointStencil& stencil, const ship::ShipPose& pose,
                  int point_slot, int component, bool activate, bool retune, Term (&terms)[kMaxTerms]);
  // The process of `key` for a point slot, activated (stationary start) if it is not yet.
  template <typename MakeFilter>
  Process& Use(int point_slot, std::uint32_t key, const MakeFilter& make_filter);

  const AirwakeModel& model_;
  Options options_;
  std::vector<std::uint32_t> config_offset_;  // first process key of each configuration (x 2 for mirrors)
  std::uint32_t wake_keys_ = 0;               // keys below this are wake processes; then 5 atmosphere keys
  std::vector<int> index_;                    // (point slot x key) -> process, -1 if not yet active
  std::vector<Process> processes_;
  std::uint32_t step_ = 0;
  // Correlated phases: each wake key's configuration and filter component, the keys in use, and the
  // points' positions at this step.
  std::vector<std::uint32_t> key_configuration_;
  std::vector<int> key_component_;
  std::vector<std::uint32_t> active_keys_;
  std::vector<char> key_active_;
  std::vector<Vec3d> positions_S_;
  void AdvanceCorrelated(std::uint32_t key);
};

}  // namespace deckwake::airwake
