#pragma once
// Identification of a PSD model (fits/psd_model.h) from a measured one-sided PSD with Ceres (seed 000
// sec. 3.1 b, step b), with the quality figures that say whether the model may stand for the data.
//
// The fit is in log space: residual r_k = ln S_model(f_k) + b(nu) - ln S_measured(f_k), where
// b(nu) = psi(nu / 2) - ln(nu / 2) is the mean of ln(chi2_nu / nu): a Welch estimate with nu degrees of
// freedom is S chi2_nu / nu, so its logarithm is biased low by b (-0.15 dB at nu = 28) and the model is
// compared with the data on the same footing. The loss is Huber's with its corner at two standard
// deviations of ln(chi2_nu / nu), sqrt(psi'(nu / 2)), so a few outlying bins cannot pull the fit.
// Starting values come from the data (variance, low-frequency level, the peak of f S(f)); every
// rational or peaks order is started from two layouts and the better solution kept. Among the orders of a
// family the one with the least Bayesian information criterion BIC = N ln(RSS / N) + k ln N is chosen
// (N points, k parameters, RSS the plain sum of squared log residuals), among converged fits; orders are
// tried upward and the search stops once two successive orders have not lowered the least BIC.
//
// A fit passes when Ceres converged, the variance ratio (model over data, both integrated over the
// table's band by the trapezoid rule) lies in [0.8, 1.25], and the fraction of points within +/- 2 dB is
// at least the floor the data's own scatter allows (Within2dbFloor). A failed fit says why.
#include <cstddef>
#include <memory>
#include <string>
#include <vector>

#include "fits/psd_model.h"

namespace ceres {
class CostFunction;
}

namespace deckwake::fits {

/// A measured PSD: strictly increasing frequencies, densities >= 0 (zeros are not fitted and count as
/// outside 2 dB), and the chi-square degrees of freedom of each estimate.
struct MeasuredPsd {
  std::vector<double> frequency_hz;  ///< [Hz] > 0, strictly increasing, >= 2 of them
  std::vector<double> density;       ///< [unit^2/Hz] >= 0
  double degrees_of_freedom = 0;     ///< [-] > 0 (PsdEstimate::equivalent_degrees_of_freedom for Welch)
};

/// Which model to fit: one family (its order chosen by BIC) or every family (the passing fit with the
/// least BIC, or the least BIC of all when none passes).
enum class PsdModelChoice { kVonKarman = 0, kRational, kPeaks, kAuto };
inline constexpr const char* kPsdModelChoiceNames[4] = {"vonkarman", "rational", "peaks", "auto"};

/// dB error of the model against the data over one octave of the table.
struct BandError {
  double low_hz = 0, high_hz = 0;  ///< [Hz] [low, high)
  std::size_t points = 0;
  double mean_db = 0;              ///< [dB] mean of 10 log10(model / data)
  double rms_db = 0;               ///< [dB]
};

struct PsdFit {
  PsdModelShape shape;
  std::vector<double> parameters;     ///< the unconstrained (log) parameters of LogPsd
  double within_2db_fraction = 0;     ///< [-] of all table points
  double within_2db_floor = 0;        ///< [-] the pass mark (Within2dbFloor)
  double variance_ratio = 0;          ///< [-] integral of the model over integral of the data
  double rms_db = 0;                  ///< [dB] over the fitted points
  double bic = 0;                     ///< [-] N ln(RSS / N) + k ln N
  std::vector<BandError> bands;       ///< octaves from the lowest table frequency
  std::string termination;            ///< Ceres' termination type, e.g. "CONVERGENCE"
  bool converged = false;
  bool passed = false;
  std::string failure;                ///< empty when passed: why the fit failed
};

/// The expected fraction of a perfect model's points within +/- 2 dB of estimates distributed as
/// S chi2_nu / nu: P(10^-0.2 nu < chi2_nu < 10^0.2 nu). 0.909 at nu = 28.
double Within2dbExpectedFraction(double degrees_of_freedom);

/// The pass mark: the expected fraction p less three standard deviations of a fraction over n points,
/// with n halved because neighbouring Hann-windowed bins are correlated (variance factor
/// 1 + 2 (4/9 + 1/36) = 1.94): p - 3 sqrt(p (1 - p) / (n / 2)). 0.755 for nu = 28 and 63 points.
double Within2dbFloor(double degrees_of_freedom, std::size_t points);

/// Checks a measured PSD (@throws InputError naming `where`, the index and the rule).
void ValidateMeasuredPsd(const MeasuredPsd& psd, const std::string& where);

/// Fits one model shape from the automatic starting values.
PsdFit FitPsdShape(const MeasuredPsd& psd, const PsdModelShape& shape);

/// Fits a family (or all of them) and chooses the order by BIC. `transverse` selects the von Karman
/// form (v and w components).
PsdFit FitPsd(const MeasuredPsd& psd, PsdModelChoice choice, bool transverse);

/// The cost function of one point of the fit (one residual, one parameter block of
/// shape.ParameterCount()): r = ln S_model(f) + bias - ln(measured). Exposed for its derivative test.
std::unique_ptr<ceres::CostFunction> MakeLogPsdCostFunction(const PsdModelShape& shape, double f_hz, double measured,
                                                            double bias);

/// The model's quality figures against the data (everything but the Ceres fields), for parameters
/// obtained elsewhere.
void EvaluateFitQuality(const MeasuredPsd& psd, PsdFit& fit);

}  // namespace deckwake::fits
