#pragma once
// The special functions behind the statistics of PSD estimates: a Welch estimate with nu degrees of
// freedom is S chi2_nu / nu, chi2_nu being Gamma(nu / 2) with scale 2. Own implementations (the series
// and continued fraction of Abramowitz & Stegun 6.5.29 and 6.5.31; the asymptotic series 6.3.18 and
// 6.4.12 with the recurrences 6.3.5 and 6.4.6), accurate to about 1e-12 over the arguments used here.
namespace deckwake::fits {

/// psi(x) = d ln Gamma(x) / dx, x > 0.
double Digamma(double x);
/// psi'(x), x > 0.
double Trigamma(double x);
/// P(a, x) = gamma(a, x) / Gamma(a), a > 0, x >= 0: the chi-square CDF is P(nu / 2, x / 2).
double RegularisedLowerGamma(double a, double x);

}  // namespace deckwake::fits
