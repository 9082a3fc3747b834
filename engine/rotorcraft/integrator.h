#pragma once
// Classic fourth-order Runge-Kutta step of the rotorcraft model with controls and air held over the
// step; the attitude quaternion is renormalised after the step. Allocates nothing. The loads of the
// first stage (the state at the start of the step) can be returned, for time histories and metrics.
#include <cmath>

#include "engine/rotorcraft/rotorcraft_model.h"
#include "engine/core/vector_math.h"

namespace deckwake::rotorcraft {

template <typename T>
void StepRungeKutta4(const Aircraft& a, StateVector<T>& x, const ControlVector<T>& u, const AirAtElements<T>& air, double dt_s,
                     RotorcraftOutputs<T>* outputs_at_start = nullptr) {
  StateVector<T> k1, k2, k3, k4, stage;
  const T dt(dt_s), half(0.5 * dt_s);
  EvaluateRotorcraft(a, x, u, air, k1, outputs_at_start);
  for (std::size_t i = 0; i < x.size(); ++i) stage[i] = x[i] + half * k1[i];
  EvaluateRotorcraft(a, stage, u, air, k2);
  for (std::size_t i = 0; i < x.size(); ++i) stage[i] = x[i] + half * k2[i];
  EvaluateRotorcraft(a, stage, u, air, k3);
  for (std::size_t i = 0; i < x.size(); ++i) stage[i] = x[i] + dt * k3[i];
  EvaluateRotorcraft(a, stage, u, air, k4);
  for (std::size_t i = 0; i < x.size(); ++i) x[i] += dt / T(6) * (k1[i] + T(2) * k2[i] + T(2) * k3[i] + k4[i]);
  T* q = &x[state::kQuaternion];
  const T n = math::Sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
  for (int i = 0; i < 4; ++i) q[i] /= n;
}

}  // namespace deckwake::rotorcraft
