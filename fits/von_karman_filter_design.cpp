#include "fits/von_karman_filter_design.h"

#include <algorithm>
#include <cmath>

namespace deckwake::fits {

MeasuredPsd VonKarmanDesignTarget(bool transverse) {
  const PsdModelShape shape{PsdFamily::kVonKarman, 1, transverse};
  const std::vector<double> unit{0.0, 0.0};  // ln variance = 0, ln T = 0
  MeasuredPsd t;
  t.degrees_of_freedom = 1e9;
  const int decades = static_cast<int>(std::lround(std::log10(kVonKarmanDesignHighHz / kVonKarmanDesignLowHz)));
  for (int i = 0; i <= decades * kVonKarmanDesignPointsPerDecade; ++i) {
    const double f = kVonKarmanDesignLowHz * std::pow(10.0, static_cast<double>(i) / kVonKarmanDesignPointsPerDecade);
    t.frequency_hz.push_back(f);
    t.density.push_back(Psd(shape, unit, f));
  }
  return t;
}

PsdFit FitVonKarmanShape(bool transverse, int order) {
  return FitPsdShape(VonKarmanDesignTarget(transverse), {PsdFamily::kRational, order, false});
}

double MaxErrorDb(const PsdFit& fit, const MeasuredPsd& target) {
  double worst = 0;
  for (std::size_t k = 0; k < target.frequency_hz.size(); ++k)
    worst = std::max(worst, std::abs(10.0 * std::log10(Psd(fit.shape, fit.parameters, target.frequency_hz[k]) / target.density[k])));
  return worst;
}

}  // namespace deckwake::fits
