#pragma once
// The atmosphere's von Karman spectra (engine/airwake/boundary_layer.h) as spectral filters, so that
// `--turbulence filters` synthesises the free stream the same way as the wake. In normalised time
// (T = L / U = 1 s, unit variance) the shapes are universal; these are order-4 rational fits to them
// made by fits/von_karman_filter_design.h over 1e-3 .. 1e2 Hz (max error 0.22 dB longitudinal, 0.40 dB
// transverse), realised by fits/spectral_filter_realization.h. tests/fits/von_karman_filter_design_test.cpp
// refits them and checks these numbers and their accuracy.
//
// For a component with standard deviation sigma, integral scale L and convection speed U, the
// transverse form's time scale is 2 L / U (ESDU 74031's n = f L / U in 4 n (1 + 755.2 n^2) /
// (1 + 283.2 n^2)^(11/6) is the design shape at f T with T = 2 L / U), the longitudinal one's L / U:
//   Discretise(VonKarmanFilter(transverse), dt, 1 / T, sigma sqrt(T)).
#include "engine/turbulence/spectral_filter.h"

namespace deckwake::turbulence {

inline ContinuousFilter VonKarmanFilter(bool transverse) {
  ContinuousFilter f;
  f.order = 4;
  const double w = transverse ? 9.8463156785525054 : 21.635010383986835;
  const double a[4] = {transverse ? -1.715721856375009 : -2.4871964489962397, transverse ? -52.523550086121112 : -81.107936426839686,
                       transverse ? -323.63379159491211 : -421.32247668885674, transverse ? -201.08515360299273 : -291.43728240492965};
  const double c[4] = {transverse ? 0.24639084571668055 : 0.22989788666726338, transverse ? 6.9228866803627769 : 1.9918241702422035,
                       transverse ? 7.0008600663777427 : 1.9926943243551332, transverse ? 0.52570823419966739 : 0.2151530384602231};
  for (int r = 0; r < 3; ++r) f.A[r * kMaxFilterOrder + r + 1] = w;
  for (int k = 0; k < 4; ++k) {
    f.A[3 * kMaxFilterOrder + k] = a[k];
    f.C[k] = c[k];
  }
  f.B[3] = w;
  return f;
}

/// Time scale [s] of the design shape for a component of integral scale L [m] convected at U [m/s].
inline double VonKarmanTimeScale(bool transverse, double length_m, double speed_mps) {
  return (transverse ? 2.0 : 1.0) * length_m / speed_mps;
}

}  // namespace deckwake::turbulence
