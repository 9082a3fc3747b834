#pragma once
// The hot loop of the sum-of-cosines synthesis (seed 000 sec. 3.1 b): u(t_k) = sum_i a_i cos(theta_i,k)
// with each term's phasor (cos, sin) advanced one time step by a rotation,
//   (c, s) <- (c cos w dt - s sin w dt,  s cos w dt + c sin w dt),
// instead of one cos call per term per step. Written once on the scalar type so that a SIMD pack of
// trials (lanes = trials, same term index) and CUDA device code reuse it.
#include <cstddef>

namespace deckwake::turbulence {

/// Returns sum_i amplitude[i] * cos_state[i] (the value at the current step), summed in the same
/// order as CosineSumAndAdvance: another channel's value on the same phasors.
template <typename T>
inline T CosineSum(std::size_t term_count, const T* amplitude, const T* cos_state) {
  T sum = T(0);
  for (std::size_t i = 0; i < term_count; ++i) sum += amplitude[i] * cos_state[i];
  return sum;
}

/// Returns sum_i amplitude[i] * cos_state[i] (the value at the current step) and advances every
/// phasor by its rotation (cos_step, sin_step).
template <typename T>
inline T CosineSumAndAdvance(std::size_t term_count, const T* amplitude, T* cos_state, T* sin_state, const T* cos_step,
                             const T* sin_step) {
  // The sum first (a reduction, kept in term order), then the rotation on its own: a loop without
  // a reduction, which the compiler vectorises across terms. The same numbers as one fused loop.
  const T sum = CosineSum(term_count, amplitude, cos_state);
  for (std::size_t i = 0; i < term_count; ++i) {
    const T c = cos_state[i], s = sin_state[i];
    cos_state[i] = c * cos_step[i] - s * sin_step[i];
    sin_state[i] = s * cos_step[i] + c * sin_step[i];
  }
  return sum;
}

}  // namespace deckwake::turbulence
