#pragma once
// Rational approximations of the von Karman spectra (ESDU 85020 / 74031; fits/psd_model.h) so that the
// atmosphere can be synthesised by spectral filters like the wake (engine/turbulence/von_karman_filter.h
// holds the result as constants; its test refits them here). In normalised time T = L / U = 1 s and
// unit variance the shapes are universal:
//   longitudinal S(f) = 4 / (1 + 70.8 f^2)^(5/6),  transverse S(f) = 2 (1 + 188.7 f^2) / (1 + 70.8 f^2)^(11/6),
// fitted as rational models in log space over f in [1e-3, 1e2] Hz (5 decades, 20 points a decade),
// where every flight-dynamics use lies (f L / U from 0.01 Hz x 1 m / 50 m/s to 5 Hz x 500 m / 5 m/s).
#include "fits/psd_fit.h"

namespace deckwake::fits {

inline constexpr double kVonKarmanDesignLowHz = 1e-3;
inline constexpr double kVonKarmanDesignHighHz = 1e2;
inline constexpr int kVonKarmanDesignPointsPerDecade = 20;

/// The exact normalised shape on the design grid (degrees_of_freedom huge: no estimation bias).
MeasuredPsd VonKarmanDesignTarget(bool transverse);

/// The rational fit of `order` to it.
PsdFit FitVonKarmanShape(bool transverse, int order);

/// Largest |10 log10(model / exact)| [dB] over the design grid.
double MaxErrorDb(const PsdFit& fit, const MeasuredPsd& target);

}  // namespace deckwake::fits
