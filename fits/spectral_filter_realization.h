#pragma once
// A rational PSD model (fits/psd_model.h) as the continuous-time shaping filter the engine runs
// (engine/turbulence/spectral_filter.h): S(f) = |H(j 2 pi f)|^2 with H(s) = g N(s) / D(s).
//
// Realisation: controllable canonical form in the normalised variable sigma = s / w_r, w_r the geometric
// mean of the section frequencies, so that the polynomial coefficients stay of order one whatever the
// band (D(w_r sigma) = w_r^n D~(sigma), N(w_r sigma) = w_r^(n-1) N~(sigma)):
//   A~ = companion(D~), B~ = e_n, C~ = (g / w_r) [b~_0 .. b~_(n-1)],
// then back in time: A = w_r A~, B = w_r B~, C = C~ (the system (w_r A~, w_r B~, C~) has the transfer
// C~ (s I - w_r A~)^-1 w_r B~ = H~(s / w_r) = H(s)). The poles of A are those of the model, all in the
// left half-plane by construction.
#include <vector>

#include "engine/turbulence/spectral_filter.h"
#include "fits/psd_model.h"

namespace deckwake::fits {

/// @pre shape.family == kRational and order <= kMaxFilterOrder.
turbulence::ContinuousFilter RealiseRationalFilter(const PsdModelShape& shape, const std::vector<double>& parameters);

}  // namespace deckwake::fits
