// Tests studies/synth/synthetic_frigate.h: the synthetic database reproduces, feature by feature,
// what seed 000 sec. 2.3-2.5 reports, and lands near the box-frigate CFD figures of
// shared/data/airwake_facts.md. Each feature has its own test with its own numeric criterion.
#include "studies/synth/synthetic_frigate.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>

#include "engine/core/units.h"

namespace deckwake::synth {
namespace {

const SyntheticCase k50b0{50, 0, 0}, k50b15{50, 15, 0}, k25b0{25, 0, 0}, k50b15p10{50, 15, 10};
// Seed 000's measurement planes [m above the deck]; the hangar is 6.6 m high.
const double kPlanes[] = {2.4, 4.4, 6.4, 8.4, 10.9, 13.4, 15.9, 18.4};

Vec3d At(double x, double y, double height) { return {x, y, -height}; }

// n + 1 frequencies log-spaced from lo to hi.
std::vector<double> LogGrid(double lo, double hi, int n) {
  std::vector<double> f(n + 1);
  for (int k = 0; k <= n; ++k) f[k] = lo * std::pow(hi / lo, static_cast<double>(k) / n);
  return f;
}

// Variance of a component: the model PSD integrated over 0.01..8 Hz (log trapezoid).
double Variance(const SyntheticFrigateModel& m, const SyntheticCase& c, const Vec3d& p, int i) {
  const std::vector<double> f = LogGrid(0.01, 8.0, 2000);
  double total = 0;
  for (std::size_t k = 1; k < f.size(); ++k)
    total += 0.5 * (m.NormalisedPsd(c, p, i, f[k - 1]) + m.NormalisedPsd(c, p, i, f[k])) * (f[k] - f[k - 1]);
  return total;
}

// The premultiplied spectrum f S(f) (energy per log frequency, the "energy concentration" of seed
// 000 sec. 2.4) on 0.05..4 Hz.
std::vector<std::pair<double, double>> Premultiplied(const SyntheticFrigateModel& m, const SyntheticCase& c,
                                                     const Vec3d& p, int i) {
  std::vector<std::pair<double, double>> out;
  for (double f : LogGrid(0.05, 4.0, 400)) out.emplace_back(f, f * m.NormalisedPsd(c, p, i, f));
  return out;
}

// Frequency of the maximum of f S(f).
double PremultipliedPeakHz(const SyntheticFrigateModel& m, const SyntheticCase& c, const Vec3d& p, int i) {
  const auto fs = Premultiplied(m, c, p, i);
  return std::max_element(fs.begin(), fs.end(), [](const auto& a, const auto& b) { return a.second < b.second; })->first;
}

// Peak of f S(f) over its mean on a log axis: a flat spectrum gives ~1.
double Prominence(const SyntheticFrigateModel& m, const SyntheticCase& c, const Vec3d& p, int i) {
  double best = 0, sum = 0;
  const auto fs = Premultiplied(m, c, p, i);
  for (const auto& [f, v] : fs) {
    best = std::max(best, v);
    sum += v;
  }
  return best / (sum / static_cast<double>(fs.size()));
}

class SyntheticFrigateTest : public ::testing::Test {
 protected:
  SyntheticFrigateModel model_;
};

TEST_F(SyntheticFrigateTest, DownwashBehindHangarIsStrongestOnTheCentreLine) {
  // Seed 000 sec. 2.3, fig. 6: point A, 4.4 m above the deck, 50 kt, beta 0: "the maximum vertical
  // velocity is reached on the centre line" (w > 0 is downwash in S).
  double best_w = -1, best_y = 99;
  for (double y = -10; y <= 10; y += 0.25) {
    const double w = model_.MeanRatio(k50b0, At(0, y, 4.4)).z;
    if (w > best_w) {
      best_w = w;
      best_y = y;
    }
  }
  EXPECT_NEAR(best_y, 0.0, 0.25);
  EXPECT_GT(best_w, 0.1);
  EXPECT_GT(best_w, 2.0 * model_.MeanRatio(k50b0, At(0, 9, 4.4)).z);
  // ... while the longitudinal velocity has its minimum there.
  const double u_centre = -model_.MeanRatio(k50b0, At(0, 0, 4.4)).x;
  EXPECT_LT(u_centre, -model_.MeanRatio(k50b0, At(0, 5, 4.4)).x);
  EXPECT_LT(u_centre, -model_.MeanRatio(k50b0, At(0, -5, 4.4)).x);
}

TEST_F(SyntheticFrigateTest, LongitudinalDeficitDecreasesWithHeight) {
  // Seed 000 sec. 2.3, fig. 5: the along-wind speed at point A rises plane by plane toward the free stream.
  double previous = -1e9;
  for (double h : kPlanes) {
    const double along = -model_.MeanRatio(k50b0, At(0, 0, h)).x;
    EXPECT_GT(along, previous) << h;
    previous = along;
  }
  EXPECT_GT(previous, 0.9);  // near the free stream at 18.4 m
}

TEST_F(SyntheticFrigateTest, LateralFlowFromBothSidesTowardTheCentre) {
  // Seed 000 sec. 2.3: "the air-wake is deviated from both sides toward the centre" (y > 0 is starboard).
  for (double y : {2.5, 4.5, 7.0}) {
    EXPECT_LT(model_.MeanRatio(k50b0, At(0, y, 4.4)).y, -0.01) << y;
    EXPECT_GT(model_.MeanRatio(k50b0, At(0, -y, 4.4)).y, 0.01) << y;
  }
}

TEST_F(SyntheticFrigateTest, RecirculationReattachmentAndDownwashMatchTheBoxFrigateCfd) {
  // airwake_facts.md: reverse flow just aft of the hangar face, minimum about -0.27 V; reattachment
  // 2-2.4 hangar heights aft of the face; downwash -0.15..-0.2 V at 4-6 m, 10-16 m aft.
  const double face = model_.geometry().hangar_face_x_m, H = model_.geometry().hangar_height_m;
  double minimum = 1e9;
  for (double d = 0.5; d < 10; d += 0.25)
    for (double h = 0.3; h < 5.5; h += 0.1) minimum = std::min(minimum, -model_.MeanRatio(k50b0, At(face - d, 0, h)).x);
  EXPECT_GT(minimum, -0.35);
  EXPECT_LT(minimum, -0.20);
  double reattachment = 0;
  for (double d = 0.5; d < 30; d += 0.05)
    if (-model_.MeanRatio(k50b0, At(face - d, 0, 0.3)).x < 0) reattachment = d;
  EXPECT_GT(reattachment / H, 1.9);
  EXPECT_LT(reattachment / H, 2.5);
  for (double d : {10.0, 13.0, 16.0})
    for (double h : {4.0, 5.0, 6.0}) {
      const double w = model_.MeanRatio(k50b0, At(face - d, 0, h)).z;
      EXPECT_GT(w, 0.13) << d << " " << h;
      EXPECT_LT(w, 0.21) << d << " " << h;
    }
}

TEST_F(SyntheticFrigateTest, TurbulenceIsConcentratedBelowHangarHeight) {
  // Seed 000 sec. 2.4, fig. 16: high turbulence rates below the hangar wall height.
  double below = 0, above = 0;
  for (double h : {2.4, 4.4}) below += Variance(model_, k50b0, At(0, 0, h), 2) / 2;
  for (double h : {13.4, 15.9, 18.4}) above += Variance(model_, k50b0, At(0, 0, h), 2) / 3;
  EXPECT_GT(below, 4.0 * above);
  // CFD: 10-19 % of V per component within 5 m of the deck.
  for (int i = 0; i < 3; ++i) {
    const double sigma = std::sqrt(Variance(model_, k50b0, At(0, 0, 2.4), i));
    EXPECT_GT(sigma, 0.10) << i;
    EXPECT_LT(sigma, 0.20) << i;
  }
}

TEST_F(SyntheticFrigateTest, PsdPeaksNearHalfAHertzBelowTheHangarAt50Knots) {
  // Seed 000 sec. 2.4, fig. 17: planes below the hangar height, "maximum energy concentration
  // approximately around 0.5 Hz"; the maximum decreases with height.
  double previous_peak = 1e9;
  for (double h : {2.4, 4.4, 6.4}) {
    for (int i = 0; i < 3; ++i) {
      const double f = PremultipliedPeakHz(model_, k50b0, At(0, 0, h), i);
      EXPECT_GT(f, 0.35) << h << " " << i;
      EXPECT_LT(f, 0.75) << h << " " << i;
    }
    const double peak = model_.NormalisedPsd(k50b0, At(0, 0, h), 2, model_.WakePeakFrequency(k50b0));
    EXPECT_LT(peak, previous_peak) << h;
    previous_peak = peak;
  }
  EXPECT_NEAR(model_.WakePeakFrequency(k50b0), 0.5, 0.01);
}

TEST_F(SyntheticFrigateTest, SpectraAreFlatterAboveTheHangar) {
  // Seed 000 sec. 2.4: "for the planes above the hangar height, PSDs start getting flat".
  for (int i = 0; i < 3; ++i) {
    const double below = Prominence(model_, k50b0, At(0, 0, 2.4), i);
    const double above = Prominence(model_, k50b0, At(0, 0, 15.9), i);
    EXPECT_GT(below, 1.5 * above) << i;
  }
}

TEST_F(SyntheticFrigateTest, SideslipMakesTheWakeAsymmetric) {
  // Seed 000 sec. 2.3-2.4, fig. 7: 15 deg sideslip, lateral hangar-wall effect, large PSD differences.
  double asym_0 = 0, asym_15 = 0, psd_change = 0;
  for (double x : {-9.0, -3.0, 3.0})
    for (double y : {2.5, 4.5, 7.0})
      for (double h : {2.4, 4.4, 6.4}) {
        const Vec3d a0 = model_.MeanRatio(k50b0, At(x, y, h)), b0 = model_.MeanRatio(k50b0, At(x, -y, h));
        const Vec3d a15 = model_.MeanRatio(k50b15, At(x, y, h)), b15 = model_.MeanRatio(k50b15, At(x, -y, h));
        asym_0 += std::abs(a0.z - b0.z) + std::abs(a0.y + b0.y);
        asym_15 += std::abs(a15.z - b15.z) + std::abs(a15.y + b15.y);
        const double f = 0.5;
        psd_change += std::abs(std::log(model_.NormalisedPsd(k50b15, At(x, y, h), 2, f) /
                                        model_.NormalisedPsd(k50b15, At(x, -y, h), 2, f)));
      }
  EXPECT_LT(asym_0, 1e-12);  // the beta = 0 model is mirror-symmetric
  EXPECT_GT(asym_15, 0.5);   // summed over 27 points: ~0.02 per point and component
  EXPECT_GT(psd_change / 27, 0.1);
}

TEST_F(SyntheticFrigateTest, StrouhalSimilarityBetween25And50KnotsExceptNearTheDeck) {
  // Seed 000 sec. 2.5: PSDs respect Strouhal similarity; normalised mean and PSDs similar except
  // just above the deck. Equal Strouhal number: p_25(f) = (50/25) p_50(f 50/25).
  for (double h : {8.4, 13.4}) {
    for (double f : {0.1, 0.25, 0.5, 1.0}) {
      const double p25 = model_.NormalisedPsd(k25b0, At(0, 0, h), 2, f);
      const double p50 = model_.NormalisedPsd(k50b0, At(0, 0, h), 2, 2 * f);
      EXPECT_NEAR(p25 / (2 * p50), 1.0, 0.02) << h << " " << f;
    }
    const Vec3d m25 = model_.MeanRatio(k25b0, At(0, 0, h)), m50 = model_.MeanRatio(k50b0, At(0, 0, h));
    EXPECT_NEAR(m25.x, m50.x, 0.02) << h;
  }
  // Just above the deck the low-Reynolds-number bubble is longer and the turbulence stronger.
  const double p25 = model_.NormalisedPsd(k25b0, At(-6, 0, 2.4), 2, 0.25);
  const double p50 = model_.NormalisedPsd(k50b0, At(-6, 0, 2.4), 2, 0.5);
  EXPECT_GT(p25 / (2 * p50), 1.05);
  EXPECT_GT(std::abs(model_.MeanRatio(k25b0, At(-6, 0, 2.4)).x - model_.MeanRatio(k50b0, At(-6, 0, 2.4)).x), 0.03);
}

TEST_F(SyntheticFrigateTest, BankCreatesLateralSpeedsThatChangeSign) {
  // Seed 000 sec. 2.3 (figs. 8-13): with 10 deg bank, high lateral speeds that change sign with
  // height and across the deck: vortices.
  auto lateral = [&](double y, double h) { return model_.MeanRatio(k50b15p10, At(0, y, h)).y - model_.MeanRatio(k50b15, At(0, y, h)).y; };
  bool sign_change_with_height = false;
  for (double y : {-2.5, 0.0, 2.5})
    sign_change_with_height |= lateral(y, 2.4) * lateral(y, 10.9) < 0;
  EXPECT_TRUE(sign_change_with_height);
  double max_lateral = 0;
  for (double y = -7; y <= 7; y += 0.5)
    for (double h : kPlanes) max_lateral = std::max(max_lateral, std::abs(lateral(y, h)));
  EXPECT_GT(max_lateral, 0.08);
  // Turbulence moves up: highest between the 3rd and 5th planes (seed 000 fig. 18).
  double best = 0, best_h = 0;
  for (double h : kPlanes) {
    const double v = model_.WakeSigmaRatio(k50b15p10, At(0, 0, h)).x;
    if (v > best) {
      best = v;
      best_h = h;
    }
  }
  EXPECT_GE(best_h, 6.4);
  EXPECT_LE(best_h, 10.9);
}

// The generated database itself, shared by the tests below (generating it takes ~2 s).
const airwake::ShipDatabase& Generated() {
  static const airwake::ShipDatabase db = SynthesizeFrigateDatabase(kShippedDatabaseSeed);
  return db;
}

TEST_F(SyntheticFrigateTest, PsdTablesAreWelchEstimatesWithTheirScatterNotTheModel) {
  // Each bin of a Welch estimate with K = 15 half-overlapping Hann segments is chi-square with
  // dof = 36 K^2 / (19 K - 1) = 28.5 (Percival & Walden), i.e. a relative standard deviation of
  // sqrt(2 / dof) = 0.265 around the model. Tabulated Welch bins 2..63 (bin 1, the first row, is
  // biased by the per-segment mean removal; the Nyquist bin is not tabulated), every component,
  // 40 nodes.
  const airwake::ShipDatabase& db = Generated();
  const double dof = 36.0 * 15 * 15 / (19.0 * 15 - 1);
  const double expected_rel_std = std::sqrt(2.0 / dof);
  for (std::size_t ci = 0; ci < db.configurations.size(); ++ci) {
    const auto& config = db.configurations[ci];
    const SyntheticCase c{config.wind_kt, config.beta_deg, config.phi_deg};
    double sum = 0, sum2 = 0;
    std::size_t n = 0;
    for (std::size_t node = 0; node < db.grid.node_count(); node += 20) {
      const Vec3d p = db.grid.NodePosition(node);
      for (int i = 0; i < 3; ++i)
        for (std::size_t k = 1; k < config.psd.frequency_count(); ++k) {
          const double ratio = config.psd.Row(node, i)[k] / model_.NormalisedPsd(c, p, i, config.psd.frequency_hz[k]);
          sum += ratio;
          sum2 += ratio * ratio;
          ++n;
        }
    }
    const double mean = sum / n, std = std::sqrt(sum2 / n - mean * mean);
    // Mean: 5 sigma of a mean of n bins, neighbours correlated (factor 35/18 for Hann at 50 %),
    // plus 3 % for window leakage where the spectra are steep.
    EXPECT_NEAR(mean, 1.0, 5 * expected_rel_std * std::sqrt(35.0 / 18.0 / n) + 0.03) << config.name;
    EXPECT_GT(std, 0.8 * expected_rel_std) << config.name;  // scattered like a measurement ...
    EXPECT_LT(std, 1.25 * expected_rel_std) << config.name;  // ... and no more
  }
}

TEST_F(SyntheticFrigateTest, MeanTablesCarryMeasurementNoiseAroundTheModel) {
  const airwake::ShipDatabase& db = Generated();
  const auto& config = db.configurations[0];
  double sum2 = 0;
  for (std::size_t node = 0; node < db.grid.node_count(); ++node) {
    const Vec3d d = config.mean_ratio_S[node] - model_.MeanRatio({config.wind_kt, 0, 0}, db.grid.NodePosition(node));
    sum2 += Dot(d, d);
  }
  const double rms = std::sqrt(sum2 / (3.0 * db.grid.node_count()));
  EXPECT_NEAR(rms, 0.008, 0.008 * 5 / std::sqrt(2.0 * 3 * db.grid.node_count()));
}

TEST_F(SyntheticFrigateTest, GenerationIsDeterministicForASeed) {
  const airwake::ShipDatabase again = SynthesizeFrigateDatabase(kShippedDatabaseSeed);
  const airwake::ShipDatabase other = SynthesizeFrigateDatabase(kShippedDatabaseSeed + 1);
  EXPECT_EQ(again.configurations[2].psd.density, Generated().configurations[2].psd.density);
  EXPECT_NE(other.configurations[2].psd.density, Generated().configurations[2].psd.density);
}

}  // namespace
}  // namespace deckwake::synth
