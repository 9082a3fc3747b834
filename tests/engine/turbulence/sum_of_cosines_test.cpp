// Tests engine/turbulence/sum_of_cosines.h (and the recurrence of cosine_recurrence.h).
#include "engine/turbulence/sum_of_cosines.h"

#include <gtest/gtest.h>

#include <cmath>

#include "engine/core/input_error.h"
#include "engine/core/units.h"
#include "engine/turbulence/cosine_recurrence.h"
#include "tests/support/allocation_counter.h"

namespace deckwake::turbulence {
namespace {

constexpr double kTight = 1e-12;

SynthesisOptions Options(std::size_t terms = 64) {
  SynthesisOptions o;
  o.term_count = terms;
  o.min_frequency_hz = 0.02;
  o.max_frequency_hz = 4.0;
  o.time_step_s = 0.05;
  return o;
}

TEST(TermLayout, JitteredFrequenciesLieInTheirLogBands) {
  const SynthesisOptions o = Options();
  const TermLayout l = MakeTermLayout(o, 7, 3, 5);
  double band_sum = 0;
  const double ratio = std::pow(o.max_frequency_hz / o.min_frequency_hz, 1.0 / o.term_count);
  for (std::size_t i = 0; i < o.term_count; ++i) {
    const double lower = o.min_frequency_hz * std::pow(ratio, static_cast<double>(i));
    EXPECT_GE(l.frequency_hz[i], lower * (1 - kTight));
    EXPECT_LE(l.frequency_hz[i], lower * ratio * (1 + kTight));
    EXPECT_NEAR(l.bandwidth_hz[i], lower * (ratio - 1), 1e-9 * lower);
    EXPECT_GE(l.phase_rad[i], 0.0);
    EXPECT_LT(l.phase_rad[i], 2 * units::kPi);
    band_sum += l.bandwidth_hz[i];
  }
  EXPECT_NEAR(band_sum, o.max_frequency_hz - o.min_frequency_hz, 1e-9);
}

TEST(TermLayout, DependsOnlyOnSeedTrialAndChannel) {
  const SynthesisOptions o = Options();
  const TermLayout a = MakeTermLayout(o, 7, 3, 5), b = MakeTermLayout(o, 7, 3, 5);
  EXPECT_EQ(a.frequency_hz, b.frequency_hz);
  EXPECT_EQ(a.phase_rad, b.phase_rad);
  EXPECT_NE(MakeTermLayout(o, 8, 3, 5).phase_rad, a.phase_rad);  // seed
  EXPECT_NE(MakeTermLayout(o, 7, 4, 5).phase_rad, a.phase_rad);  // trial
  EXPECT_NE(MakeTermLayout(o, 7, 3, 6).phase_rad, a.phase_rad);  // channel
}

TEST(CosineSumAndAdvance, RotationRecurrenceMatchesDirectCosines) {
  const std::size_t n = 3;
  double a[n] = {1.0, 0.5, 2.0}, f[n] = {0.1, 0.77, 3.1}, phase[n] = {0.3, 2.0, 5.0};
  double c[n], s[n], cs[n], ss[n];
  const double dt = 0.01;
  for (std::size_t i = 0; i < n; ++i) {
    c[i] = std::cos(phase[i]);
    s[i] = std::sin(phase[i]);
    cs[i] = std::cos(2 * units::kPi * f[i] * dt);
    ss[i] = std::sin(2 * units::kPi * f[i] * dt);
  }
  for (int k = 0; k < 2000; ++k) {
    double direct = 0;
    for (std::size_t i = 0; i < n; ++i) direct += a[i] * std::cos(2 * units::kPi * f[i] * k * dt + phase[i]);
    ASSERT_NEAR(CosineSumAndAdvance(n, a, c, s, cs, ss), direct, 1e-11) << k;
  }
}

// A minimal pack of four lanes (four trials advanced together), standing in for a SIMD type: the
// templated recurrence must give, lane by lane, exactly what the double instantiation gives
// (-ffp-contract=off: no fused multiply-add in either).
struct Lanes4 {
  double v[4];
  Lanes4() : v{0, 0, 0, 0} {}
  explicit Lanes4(double s) : v{s, s, s, s} {}
  friend Lanes4 operator*(const Lanes4& a, const Lanes4& b) {
    Lanes4 r;
    for (int i = 0; i < 4; ++i) r.v[i] = a.v[i] * b.v[i];
    return r;
  }
  friend Lanes4 operator-(const Lanes4& a, const Lanes4& b) {
    Lanes4 r;
    for (int i = 0; i < 4; ++i) r.v[i] = a.v[i] - b.v[i];
    return r;
  }
  friend Lanes4 operator+(const Lanes4& a, const Lanes4& b) {
    Lanes4 r;
    for (int i = 0; i < 4; ++i) r.v[i] = a.v[i] + b.v[i];
    return r;
  }
  Lanes4& operator+=(const Lanes4& o) { return *this = *this + o; }
};

TEST(CosineSumAndAdvance, PackOfLanesMatchesScalarBitForBit) {
  constexpr std::size_t n = 5;
  Lanes4 a[n], c[n], s[n], cs[n], ss[n];
  double ad[4][n], cd[4][n], sd[4][n], csd[4][n], ssd[4][n];
  for (int lane = 0; lane < 4; ++lane)
    for (std::size_t i = 0; i < n; ++i) {
      const double f = 0.1 * (i + 1) + 0.03 * lane, phase = 0.7 * i + lane;
      ad[lane][i] = a[i].v[lane] = 1.0 + 0.1 * i * lane;
      cd[lane][i] = c[i].v[lane] = std::cos(phase);
      sd[lane][i] = s[i].v[lane] = std::sin(phase);
      csd[lane][i] = cs[i].v[lane] = std::cos(2 * units::kPi * f * 0.05);
      ssd[lane][i] = ss[i].v[lane] = std::sin(2 * units::kPi * f * 0.05);
    }
  for (int step = 0; step < 300; ++step) {
    const Lanes4 packed = CosineSumAndAdvance(n, a, c, s, cs, ss);
    for (int lane = 0; lane < 4; ++lane)
      ASSERT_EQ(packed.v[lane], CosineSumAndAdvance(n, ad[lane], cd[lane], sd[lane], csd[lane], ssd[lane])) << step;
  }
}

TEST(CosineSynthesizer, ValueIsTheSumOfCosinesAtEveryStepAcrossResyncs) {
  SynthesisOptions o = Options(32);
  o.resync_interval = 100;
  const std::uint32_t slots[2] = {0, 1};
  CosineSynthesizer synth(o, 11, 2, slots);
  std::vector<double> psd(o.term_count);
  for (std::size_t i = 0; i < o.term_count; ++i) psd[i] = 1.0 / (1.0 + synth.layout(0).frequency_hz[i]);
  synth.SetPsd(0, psd);
  synth.SetPsd(1, psd);
  double out[2];
  for (int k = 0; k < 1000; ++k) {
    synth.Step(out);
    for (int c = 0; c < 2; ++c) {
      const TermLayout& l = synth.layout(c);
      double direct = 0;
      for (std::size_t i = 0; i < o.term_count; ++i)
        direct += std::sqrt(2 * psd[i] * l.bandwidth_hz[i]) * std::cos(2 * units::kPi * l.frequency_hz[i] * k * o.time_step_s + l.phase_rad[i]);
      ASSERT_NEAR(out[c], direct, 1e-10) << "step " << k << " channel " << c;
    }
  }
}

TEST(CosineSynthesizer, StepsAndResyncsAllocateNothing) {
  if (!testing::AllocationsCounted()) GTEST_SKIP() << "a ThreadSanitizer build keeps no allocation count";
  // A resync runs inside a trial's step loop (every resync_interval steps): 400 steps across 100
  // resyncs, shared and independent slots, allocate nothing.
  SynthesisOptions o = Options(64);
  o.resync_interval = 4;
  const std::uint32_t slots[3] = {0, 1, 0};
  CosineSynthesizer synth(o, 11, 2, slots);
  std::vector<double> psd(o.term_count, 1.0);
  for (std::size_t c = 0; c < 3; ++c) synth.SetPsd(c, psd);
  double out[3];
  const long before = testing::AllocationCount();
  for (int k = 0; k < 400; ++k) synth.Step(out);
  EXPECT_EQ(testing::AllocationCount(), before);
  EXPECT_NE(out[0], 0.0);
}

TEST(CosineSynthesizer, VarianceIsHalfTheSumOfSquaredAmplitudesAndChannelsAreIndependent) {
  // The time average of a sum of cosines at distinct frequencies is sum a_i^2 / 2 = sum S df: the
  // PSD integral (seed 000 sec. 3.1 b). Over a record T the cross terms average to O(1 / (T df)).
  SynthesisOptions o = Options(200);
  o.time_step_s = 0.1;
  o.max_frequency_hz = 5.0;
  const std::uint32_t slots[2] = {0, 1};
  CosineSynthesizer synth(o, 3, 0, slots);
  std::vector<double> psd(o.term_count, 0.4);
  synth.SetPsd(0, psd);
  synth.SetPsd(1, psd);
  double target = 0;
  for (std::size_t i = 0; i < o.term_count; ++i) target += psd[i] * synth.layout(0).bandwidth_hz[i];
  EXPECT_NEAR(target, 0.4 * (5.0 - 0.02), 1e-9);
  const int steps = 200000;  // 20000 s
  double sum0 = 0, sum00 = 0, sum11 = 0, sum01 = 0, out[2];
  for (int k = 0; k < steps; ++k) {
    synth.Step(out);
    sum0 += out[0];
    sum00 += out[0] * out[0];
    sum11 += out[1] * out[1];
    sum01 += out[0] * out[1];
  }
  const double var0 = sum00 / steps, var1 = sum11 / steps;
  // The lowest terms (0.02 Hz) complete ~400 cycles in the record: their share of the variance is
  // small, and the sampling error of the variance is below 2 %.
  EXPECT_NEAR(var0 / target, 1.0, 0.02);
  EXPECT_NEAR(var1 / target, 1.0, 0.02);
  EXPECT_NEAR(sum0 / steps, 0.0, 0.02 * std::sqrt(target));
  // Independent phases: correlation ~ 0 (the slowest term's ~400 cycles bound it at ~0.02).
  EXPECT_LT(std::abs(sum01 / steps / std::sqrt(var0 * var1)), 0.03);
}

TEST(CosineSynthesizer, ChannelsOnOneSlotSharePhasorsAndEachEqualsItsChannelAlone) {
  // Identical phases at three points: slots {0, 1, 0, 1, 0, 1}, each channel its own amplitudes.
  // Every channel's record equals, bit for bit, a synthesiser of that channel alone across resyncs,
  // and the shared phasors make the six channels hold less than six separate ones.
  SynthesisOptions o = Options(64);
  o.resync_interval = 50;
  const std::uint32_t shared[6] = {0, 1, 0, 1, 0, 1};
  CosineSynthesizer synth(o, 5, 3, shared);
  ASSERT_EQ(synth.channel_count(), 6u);
  std::vector<CosineSynthesizer> alone;
  std::vector<double> psd(o.term_count);
  for (std::size_t c = 0; c < 6; ++c) {
    EXPECT_EQ(synth.layout(c).frequency_hz, synth.layout(c % 2).frequency_hz);
    const std::uint32_t slot[1] = {shared[c]};
    alone.emplace_back(o, 5, 3, slot);
    for (std::size_t i = 0; i < o.term_count; ++i) psd[i] = (1.0 + c) / (1.0 + synth.layout(c).frequency_hz[i]);
    synth.SetPsd(c, psd);
    alone.back().SetPsd(0, psd);
  }
  double out[6], one[1];
  for (int k = 0; k < 300; ++k) {
    synth.Step(out);
    for (std::size_t c = 0; c < 6; ++c) {
      alone[c].Step(one);
      ASSERT_EQ(out[c], one[0]) << "step " << k << " channel " << c;
    }
  }
  EXPECT_NE(out[0], out[2]);  // the points differ by their amplitudes
  const std::uint32_t separate[6] = {0, 1, 2, 3, 4, 5};
  EXPECT_LT(synth.HeapBytes(), CosineSynthesizer(o, 5, 3, separate).HeapBytes() / 2);
}

TEST(CosineSynthesizer, SameSeedSameRecord) {
  const SynthesisOptions o = Options();
  const std::uint32_t slots[1] = {4};
  CosineSynthesizer a(o, 5, 9, slots), b(o, 5, 9, slots);
  std::vector<double> psd(o.term_count, 1.0);
  a.SetPsd(0, psd);
  b.SetPsd(0, psd);
  double x[1], y[1];
  for (int k = 0; k < 500; ++k) {
    a.Step(x);
    b.Step(y);
    ASSERT_EQ(x[0], y[0]);
  }
}

TEST(CosineSynthesizer, RejectsInvalidOptions) {
  SynthesisOptions o = Options();
  o.max_frequency_hz = 20.0;  // above Nyquist 1/(2 * 0.05) = 10 Hz
  EXPECT_THROW(ValidateSynthesisOptions(o, ""), InputError);
  o = Options();
  o.min_frequency_hz = 0;
  EXPECT_THROW(ValidateSynthesisOptions(o, ""), InputError);
  o = Options();
  o.term_count = 0;
  EXPECT_THROW(ValidateSynthesisOptions(o, ""), InputError);
  o = Options();
  o.min_frequency_hz = 5.0;
  EXPECT_THROW(ValidateSynthesisOptions(o, ""), InputError);
}

}  // namespace
}  // namespace deckwake::turbulence
