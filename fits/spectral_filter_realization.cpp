#include "fits/spectral_filter_realization.h"

#include <cmath>

#include "engine/core/demand.h"

namespace deckwake::fits {
namespace {

// Multiplies the polynomial `poly` (coefficients of sigma^0, sigma^1, ...) by a monic section.
void MultiplyQuadratic(std::vector<double>& poly, double w0, double zeta) {  // sigma^2 + 2 zeta w0 sigma + w0^2
  std::vector<double> out(poly.size() + 2, 0.0);
  for (std::size_t i = 0; i < poly.size(); ++i) {
    out[i] += w0 * w0 * poly[i];
    out[i + 1] += 2.0 * zeta * w0 * poly[i];
    out[i + 2] += poly[i];
  }
  poly = std::move(out);
}
void MultiplyLinear(std::vector<double>& poly, double w0) {  // sigma + w0
  std::vector<double> out(poly.size() + 1, 0.0);
  for (std::size_t i = 0; i < poly.size(); ++i) {
    out[i] += w0 * poly[i];
    out[i + 1] += poly[i];
  }
  poly = std::move(out);
}

}  // namespace

turbulence::ContinuousFilter RealiseRationalFilter(const PsdModelShape& shape, const std::vector<double>& p) {
  DECKWAKE_DEMAND(shape.family == PsdFamily::kRational);
  DECKWAKE_DEMAND(shape.order >= 1 && shape.order <= turbulence::kMaxFilterOrder);
  DECKWAKE_DEMAND(static_cast<int>(p.size()) == shape.ParameterCount());
  const int n = shape.order;
  const double two_pi = 2.0 * units::kPi;
  const std::vector<RationalSection> sections = RationalSections(shape, p);
  // Geometric mean of the section frequencies [rad/s].
  double log_sum = 0;
  for (const RationalSection& section : sections) log_sum += std::log(two_pi * section.f_hz);
  const double w_r = std::exp(log_sum / static_cast<double>(sections.size()));
  std::vector<double> den{1.0}, num{1.0};
  for (const RationalSection& section : sections) {
    std::vector<double>& poly = section.pole ? den : num;
    if (section.quadratic)
      MultiplyQuadratic(poly, two_pi * section.f_hz / w_r, section.zeta);
    else
      MultiplyLinear(poly, two_pi * section.f_hz / w_r);
  }
  DECKWAKE_DEMAND(static_cast<int>(den.size()) == n + 1 && static_cast<int>(num.size()) == n);

  turbulence::ContinuousFilter f;
  f.order = n;
  constexpr int kStride = turbulence::kMaxFilterOrder;
  for (int r = 0; r + 1 < n; ++r) f.A[r * kStride + r + 1] = w_r;  // superdiagonal ones, times w_r
  for (int c = 0; c < n; ++c) f.A[(n - 1) * kStride + c] = -w_r * den[c];
  f.B[n - 1] = w_r;
  const double gain = std::exp(p[0]) / w_r;
  for (int c = 0; c < n; ++c) f.C[c] = gain * num[c];
  return f;
}

}  // namespace deckwake::fits
