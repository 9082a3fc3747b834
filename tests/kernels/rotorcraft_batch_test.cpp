// Tests kernels/rotorcraft_batch.h: the SIMD path and the scalar reference build agree bit for bit on
// every lane, each lane is exactly the scalar trial code's RK4 step of that trial, the result of a
// trial does not depend on the batch it flies in, and padding lanes fly the last trial.
#include "kernels/rotorcraft_batch.h"

#include <gtest/gtest.h>

#include <bit>
#include <cstdint>

#include "engine/core/pack.h"
#include "engine/rotorcraft/aircraft_io.h"
#include "engine/rotorcraft/integrator.h"
#include "fits/trim.h"

namespace deckwake::kernels {
namespace {

using namespace rotorcraft;
const std::string kRoot = DECKWAKE_SOURCE_DIR;

class RotorcraftBatchTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    aircraft_ = new Aircraft(LoadAircraft(kRoot + "/studies/aircraft/lynx.json"));
    fits::FlightCondition c;
    c.forward_speed_mps = 20;
    trim_ = new fits::TrimResult(fits::Trim(*aircraft_, c));
  }
  static void TearDownTestSuite() {
    delete aircraft_;
    delete trim_;
  }
  // Trial t: the trim with its own air (different per element) and a collective offset.
  static void FillTrial(RotorcraftBatch& b, std::size_t lane, int t) {
    for (std::size_t i = 0; i < state::kCount; ++i) b.state[i * b.lanes + lane] = trim_->state[i];
    for (std::size_t i = 0; i < 4; ++i) b.controls[i * b.lanes + lane] = trim_->controls[i] + (i == 0 ? 0.001 * t : 0.0);
    AirAtElements<double> air;
    Vec3d* v[5] = {&air.fuselage_W, &air.horizontal_stabiliser_W, &air.fin_W, &air.tail_rotor_W, &air.main_rotor_hub_W};
    for (int e = 0; e < 5; ++e)
      for (int c = 0; c < 3; ++c) (*v[e])[c] = 0.5 * std::sin(0.7 * t + 3 * e + c);
    air.rotor_inflow_perturbation[0] = 0.001 * t;
    SetTrialAir(b, lane, air);
  }
  static Aircraft* aircraft_;
  static fits::TrimResult* trim_;
};
Aircraft* RotorcraftBatchTest::aircraft_ = nullptr;
fits::TrimResult* RotorcraftBatchTest::trim_ = nullptr;

std::uint64_t Bits(double x) { return std::bit_cast<std::uint64_t>(x); }

TEST_F(RotorcraftBatchTest, SimdPathEqualsTheScalarBuildBitForBitAndPaddingFliesTheLastTrial) {
  const int width = RotorcraftBatchWidth();
  const std::size_t trials = static_cast<std::size_t>(2 * width + 3);  // not a multiple of the width
  RotorcraftBatch scalar = MakeRotorcraftBatch(trials, width);
  ASSERT_EQ(scalar.lanes % static_cast<std::size_t>(width), 0u);
  ASSERT_GE(scalar.lanes, trials);
  for (std::size_t l = 0; l < trials; ++l) FillTrial(scalar, l, static_cast<int>(l));
  PadRotorcraftBatch(scalar);
  RotorcraftBatch packed = scalar;
  AdvanceRotorcraftBatch(*aircraft_, scalar, 0.01, 50, /*scalar=*/true);
  AdvanceRotorcraftBatch(*aircraft_, packed, 0.01, 50, /*scalar=*/false);
  for (std::size_t i = 0; i < scalar.state.size(); ++i) ASSERT_EQ(Bits(scalar.state[i]), Bits(packed.state[i])) << "state value " << i;
  for (std::size_t i = 0; i < scalar.loads.size(); ++i) ASSERT_EQ(Bits(scalar.loads[i]), Bits(packed.loads[i])) << "load value " << i;
  // The flight moved (not a trivially equal pair of untouched arrays) and padding copies the last trial.
  EXPECT_NE(scalar.state[state::kVelocity * scalar.lanes], trim_->state[state::kVelocity]);
  for (std::size_t l = trials; l < scalar.lanes; ++l)
    for (std::size_t i = 0; i < state::kCount; ++i)
      ASSERT_EQ(Bits(packed.state[i * packed.lanes + l]), Bits(packed.state[i * packed.lanes + trials - 1]));
}

TEST_F(RotorcraftBatchTest, EachLaneIsTheTrialCodesStepAndDoesNotDependOnItsBatch) {
  const int width = RotorcraftBatchWidth();
  RotorcraftBatch batch = MakeRotorcraftBatch(static_cast<std::size_t>(width + 1), width);
  for (std::size_t l = 0; l < batch.trials; ++l) FillTrial(batch, l, static_cast<int>(l) + 3);
  PadRotorcraftBatch(batch);
  AdvanceRotorcraftBatch(*aircraft_, batch, 0.01, 20, false);
  for (std::size_t l = 0; l < batch.trials; ++l) {
    // The same trial alone in a batch of one (padded to a full pack).
    RotorcraftBatch alone = MakeRotorcraftBatch(1, width);
    FillTrial(alone, 0, static_cast<int>(l) + 3);
    PadRotorcraftBatch(alone);
    AdvanceRotorcraftBatch(*aircraft_, alone, 0.01, 20, false);
    // And the scalar trial code: StepRungeKutta4<double> with the lane's inputs.
    StateVector<double> x;
    ControlVector<double> u;
    for (std::size_t i = 0; i < state::kCount; ++i) x[i] = trim_->state[i];
    for (std::size_t i = 0; i < 4; ++i) u[i] = batch.controls[i * batch.lanes + l];
    const AirAtElements<double> air = TrialAir(batch, l);
    EXPECT_EQ(air.rotor_inflow_perturbation[0], 0.001 * (static_cast<double>(l) + 3));
    RotorcraftOutputs<double> loads;
    for (int k = 0; k < 20; ++k) StepRungeKutta4(*aircraft_, x, u, air, 0.01, &loads);
    for (std::size_t i = 0; i < state::kCount; ++i) {
      ASSERT_EQ(Bits(batch.state[i * batch.lanes + l]), Bits(alone.state[i * alone.lanes])) << "lane " << l << " state " << i;
      ASSERT_EQ(Bits(batch.state[i * batch.lanes + l]), Bits(x[i])) << "lane " << l << " state " << i;
    }
    const rotorcraft::RotorcraftOutputs<double> kept = kernels::TrialLoads(batch, l);
    EXPECT_EQ(Bits(kept.main_rotor_thrust_n), Bits(loads.main_rotor_thrust_n));
    EXPECT_EQ(Bits(kept.main_rotor_power_w), Bits(loads.main_rotor_power_w));
    EXPECT_EQ(Bits(kept.main_rotor_hub_moment_nm), Bits(loads.main_rotor_hub_moment_nm));
    EXPECT_EQ(Bits(kept.engine_torque_nm), Bits(loads.engine_torque_nm));
    for (int c = 0; c < 3; ++c) {
      EXPECT_EQ(Bits(kept.main_rotor_force_B[c]), Bits(loads.main_rotor_force_B[c]));
      EXPECT_EQ(Bits(kept.fin_force_B[c]), Bits(loads.fin_force_B[c]));
    }
  }
}

}  // namespace
}  // namespace deckwake::kernels
