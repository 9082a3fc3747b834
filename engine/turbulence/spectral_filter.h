#pragma once
// Turbulence as white noise through a spectral filter (seed 001, "Database Implementation Issues":
// "time histories for the turbulent fluctuation velocity components are used to determine an
// equivalent spectral filter"). fits/ identifies each filter as a continuous-time, stable,
// minimum-phase state-space model (A, B, C); here it is discretised exactly for a trial's time step and
// driven by Philox normals (key = seed, counter = (trial, kFilterNoise, channel, draw)).
//
// Continuous model: dx/dt = A x + B w(t), y = C x, with w white of two-sided spectral density 1/2, so
// that y has the one-sided PSD |C (j 2 pi f I - A)^-1 B|^2. Sampled every dt, the state obeys exactly
//   x_{k+1} = Phi x_k + eta_k,  Phi = e^(A dt),  cov(eta) = Qd = int_0^dt e^(A t) B B^T / 2 e^(A^T t) dt
// (Van Loan, "Computing integrals involving the matrix exponential", IEEE TAC 23(3), 1978), so the
// samples have exactly the autocovariance of the continuous process: no discretisation error, only the
// aliasing every sampled record has. The first state is drawn from the stationary covariance P
// (A P + P A^T + B B^T / 2 = 0), so a record is stationary from its first sample.
//
// Strouhal similarity (seed 000 sec. 2.5; engine/airwake/airwake_model.h): a filter fitted to the PSD
// p(f) of u / V_c at the configuration's speed V_c answers speed V as S(f) = V V_c p(f V_c / V), which
// is the filter with its time compressed by kappa = V / V_c (A -> kappa A, B -> kappa B) and its output
// scaled by sqrt(V V_c). Discretise() takes both.
#include <array>
#include <complex>
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "engine/random/philox_stream.h"

namespace deckwake::turbulence {

inline constexpr int kMaxFilterOrder = 6;

/// Continuous-time shaping filter (row-major A).
struct ContinuousFilter {
  int order = 0;                                       ///< n, 1..kMaxFilterOrder
  std::array<double, kMaxFilterOrder * kMaxFilterOrder> A{};  ///< [1/s] (n x n), row-major
  std::array<double, kMaxFilterOrder> B{};             ///< [1/s] (n)
  std::array<double, kMaxFilterOrder> C{};             ///< [unit sqrt(s)] (n): y in the PSD's unit

  /// One-sided PSD |C (j 2 pi f I - A)^-1 B|^2 [unit^2/Hz].
  double Psd(double f_hz) const;
};

/// The filter sampled every dt, time-scaled and output-scaled: ready to step.
struct DiscreteFilter {
  int order = 0;
  std::array<double, kMaxFilterOrder * kMaxFilterOrder> Phi{};         ///< e^(kappa A dt), row-major
  std::array<double, kMaxFilterOrder * kMaxFilterOrder> noise{};       ///< G with G G^T = Qd, row-major
  std::array<double, kMaxFilterOrder * kMaxFilterOrder> stationary{};  ///< F with F F^T = P, row-major
  std::array<double, kMaxFilterOrder> C{};                              ///< output row, output scale included
};

/// Variance C P C^T of the filter's stationary output (the integral of its one-sided PSD), with P the
/// solution of A P + P A^T + B B^T / 2 = 0. @pre A stable.
double StationaryVariance(const ContinuousFilter& filter);

/// The pole of A with the largest real part: the filter is stable when its real part is < 0.
std::complex<double> LeastStablePole(const ContinuousFilter& filter);

/// Exact discretisation for step `time_step_s`, time compression `time_scale` (kappa) and output
/// factor `output_scale`. @throws std::invalid_argument for a non-positive step or scale, or an
/// unstable A (an eigenvalue with real part >= 0), which fits/ never produces.
DiscreteFilter Discretise(const ContinuousFilter& filter, double time_step_s, double time_scale = 1.0,
                          double output_scale = 1.0);

/// The autocovariance R(l) = C Phi^l P C^T of the sampled output at lags l = 0 .. lags - 1 (R(0) is
/// the variance): what Bartlett's formula and exact expected spectra need.
std::vector<double> Autocovariance(const DiscreteFilter& filter, int lags);

/// The output's variance C P C^T (R(0) of Autocovariance).
double OutputVariance(const DiscreteFilter& filter);

/// A state drawn from the stationary distribution: x = F z for `order` standard normals z.
void StationaryState(const DiscreteFilter& filter, const double* normals, double* state);

/// The output y = C x of a state. Templated like the model (DESIGN.md) so the batch kernels run it.
template <typename T>
T FilterOutput(const DiscreteFilter& f, const T* state) {
  T y = T(0);
  for (int i = 0; i < f.order; ++i) y += f.C[i] * state[i];
  return y;
}

/// One step: returns y_k = C x_k and advances x by Phi x + G xi (xi: order standard normals).
template <typename T>
T StepFilter(const DiscreteFilter& f, T* state, const T* normals) {
  const int n = f.order;
  const T y = FilterOutput(f, state);
  T next[kMaxFilterOrder];
  for (int i = 0; i < n; ++i) {
    T sum = T(0);
    for (int j = 0; j < n; ++j) sum += f.Phi[i * kMaxFilterOrder + j] * state[j];
    for (int j = 0; j < n; ++j) sum += f.noise[i * kMaxFilterOrder + j] * normals[j];
    next[i] = sum;
  }
  for (int i = 0; i < n; ++i) state[i] = next[i];
  return y;
}

/// The standard normals of one channel's draw `draw` (order of them), from Philox stream kFilterNoise.
/// Each draw index gives up to two normals per Philox block; block b of a step is counter
/// (trial, kFilterNoise, slot, draw * 4 + b), so steps never overlap whatever the order.
void FilterNormals(std::uint64_t seed, std::uint64_t trial_id, std::uint32_t slot, std::uint32_t draw, int count,
                   double* out);

/// Several filtered channels stepped together, one output per channel per step. Channel c has its own
/// filter and Philox slot; its state starts from the stationary distribution (draw index 0; step k uses
/// draw k + 1). Channels are added at set-up; Step() allocates nothing.
class FilterSynthesizer {
 public:
  FilterSynthesizer(std::uint64_t seed, std::uint64_t trial_id) : seed_(seed), trial_(trial_id) {}

  /// Adds a channel (before the first Step) and returns its index.
  std::size_t AddChannel(std::uint32_t slot, const DiscreteFilter& filter);
  std::size_t channel_count() const { return slots_.size(); }
  /// Values of every channel at the current step into `out` (channel_count()), then advances.
  void Step(std::span<double> out);

 private:
  std::uint64_t seed_, trial_;
  std::vector<std::uint32_t> slots_;
  std::vector<DiscreteFilter> filters_;
  std::vector<double> state_;  // channel-major, kMaxFilterOrder each
  std::uint32_t step_ = 0;
};

}  // namespace deckwake::turbulence
