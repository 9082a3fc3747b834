// A realised rational model has the model's PSD, for every order, and stable poles.
#include "fits/spectral_filter_realization.h"

#include <gtest/gtest.h>

#include <cmath>

namespace deckwake::fits {
namespace {

TEST(SpectralFilterRealization, FilterPsdIsTheModelPsdForEveryOrder) {
  for (int n = 1; n <= kMaxRationalOrder; ++n) {
    const PsdModelShape shape{PsdFamily::kRational, n, false};
    std::vector<double> p{std::log(0.03)};
    // Frequencies spread over 0.05 .. 5 Hz, dampings 0.2 .. 1.5.
    for (int i = 1; i < shape.ParameterCount(); ++i) p.push_back(std::log(i % 2 == 1 ? 0.05 * std::pow(1.9, i) : 0.2 + 0.15 * i));
    const turbulence::ContinuousFilter f = RealiseRationalFilter(shape, p);
    EXPECT_EQ(f.order, n);
    for (double fr : {0.01, 0.1, 0.5, 1.0, 3.0, 20.0})
      EXPECT_NEAR(f.Psd(fr) / Psd(shape, p, fr), 1.0, 1e-10) << "order " << n << " at " << fr << " Hz";
    EXPECT_NO_THROW(turbulence::Discretise(f, 0.01));
  }
}

}  // namespace
}  // namespace deckwake::fits
