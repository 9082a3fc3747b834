// Tests engine/rotorcraft/rotorcraft_model.h: one templated source for double and ceres::Jet, mirror
// symmetry of the two senses of rotation, no allocation in a step, frame-chain consistency.
#include "engine/rotorcraft/rotorcraft_model.h"

#include <ceres/jet.h>
#include <gtest/gtest.h>

#include <cmath>

#include "engine/core/pack.h"
#include "engine/core/units.h"
#include "engine/rotorcraft/aircraft_mirror.h"
#include "engine/rotorcraft/integrator.h"
#include "tests/support/allocation_counter.h"
#include "tests/support/test_aircraft.h"


namespace deckwake::rotorcraft {
namespace {

constexpr double kTight = 1e-12;

// A forward-flight state with rates, flapping and inflow: every term of the model is active.
StateVector<double> SampleState() {
  StateVector<double> x{};
  QuaternionFromEuler321(0.05, 0.08, 0.3, &x[state::kQuaternion]);
  const double v[3] = {35.0, 2.0, -1.5}, w[3] = {0.05, -0.03, 0.02}, b[3] = {0.06, 0.02, -0.01},
               bd[3] = {0.1, -0.2, 0.05}, l[3] = {0.04, 0.005, 0.01};
  for (int i = 0; i < 3; ++i) {
    x[state::kPosition + i] = 10.0 * i;
    x[state::kVelocity + i] = v[i];
    x[state::kRate + i] = w[i];
    x[state::kFlap + i] = b[i];
    x[state::kFlapRate + i] = bd[i];
    x[state::kInflow + i] = l[i];
  }
  x[state::kRotorSpeed] = 26.5;
  x[state::kGovernor] = 40000;
  return x;
}
const ControlVector<double> kControls = {0.30, -0.05, 0.03, 0.12};
const Vec3d kWind{-3.0, 4.0, 0.5};

TEST(RotorcraftModel, JetInstantiationGivesTheSameValuesAndExactDerivatives) {
  const Aircraft a = testing::MakeTestAircraft();
  const StateVector<double> x = SampleState();
  StateVector<double> f;
  EvaluateRotorcraft(a, x, kControls, AirAtElements<double>::Uniform(kWind), f);
  using Jet = ceres::Jet<double, state::kCount>;
  StateVector<Jet> xj, fj;
  ControlVector<Jet> uj;
  for (std::size_t i = 0; i < state::kCount; ++i) xj[i] = Jet(x[i], static_cast<int>(i));
  for (std::size_t i = 0; i < control::kCount; ++i) uj[i] = Jet(kControls[i]);
  EvaluateRotorcraft(a, xj, uj, AirAtElements<Jet>::Uniform({Jet(kWind.x), Jet(kWind.y), Jet(kWind.z)}), fj);
  // Same values up to round-off: ceres::Jet divides by multiplying with the reciprocal, which can
  // change the last bit of a quotient.
  for (std::size_t i = 0; i < state::kCount; ++i)
    EXPECT_NEAR(fj[i].a, f[i], kTight * (1 + std::abs(f[i]))) << "state derivative " << i;
  // Central differences against the automatic Jacobian (truncation O(h^2), round-off O(eps/h)).
  for (std::size_t j : {state::kVelocity, state::kRate + 1, state::kFlap + 1, state::kInflow, state::kRotorSpeed}) {
    const double h = 1e-6 * std::max(1.0, std::abs(x[j]));
    StateVector<double> xp = x, xm = x, fp, fm;
    xp[j] += h;
    xm[j] -= h;
    EvaluateRotorcraft(a, xp, kControls, AirAtElements<double>::Uniform(kWind), fp);
    EvaluateRotorcraft(a, xm, kControls, AirAtElements<double>::Uniform(kWind), fm);
    for (std::size_t i = 0; i < state::kCount; ++i) {
      const double numeric = (fp[i] - fm[i]) / (2 * h);
      EXPECT_NEAR(fj[i].v[j], numeric, 1e-5 * (1.0 + std::abs(numeric))) << "d f" << i << " / d x" << j;
    }
  }
}

TEST(RotorcraftModel, SimdPackLanesMatchScalarEvaluationsBitForBit) {
  // Four trials in the four lanes of a pack, each in a different state (hover at rest included, which
  // exercises the airframe's zero-airspeed guard), against four double evaluations: identical bits
  // (-ffp-contract=off; the pack applies the same operations lane by lane).
  using Pack = simd::Pack<4>;
  const Aircraft a = testing::MakeTestAircraft();
  StateVector<double> lanes[4] = {SampleState(), SampleState(), SampleState(), SampleState()};
  lanes[1][state::kVelocity] = 0.0;  // at rest in still air (with zero wind below)
  lanes[1][state::kVelocity + 1] = 0.0;
  lanes[1][state::kVelocity + 2] = 0.0;
  lanes[1][state::kRate] = lanes[1][state::kRate + 1] = lanes[1][state::kRate + 2] = 0.0;
  lanes[2][state::kVelocity] = -12.0;  // rearward flight
  lanes[2][state::kRotorSpeed] = 28.0;
  lanes[3][state::kVelocity] = 70.0;  // fast: reverse flow on the retreating side
  lanes[3][state::kGovernor] = 200000;  // at the engine's power limit
  const Vec3d winds[4] = {kWind, {0, 0, 0}, {2, -6, 0}, {-10, 0, 1}};
  StateVector<Pack> xp, fp;
  ControlVector<Pack> up;
  AirAtElements<Pack> air = AirAtElements<Pack>::Uniform({Pack(0), Pack(0), Pack(0)});
  for (std::size_t i = 0; i < state::kCount; ++i)
    for (int l = 0; l < 4; ++l) xp[i].v[l] = lanes[l][i];
  for (std::size_t i = 0; i < control::kCount; ++i) up[i] = Pack(kControls[i]);
  Vec3<Pack> wind;
  for (int c = 0; c < 3; ++c)
    for (int l = 0; l < 4; ++l) wind[c].v[l] = winds[l][c];
  air = AirAtElements<Pack>::Uniform(wind);
  EvaluateRotorcraft(a, xp, up, air, fp);
  for (int l = 0; l < 4; ++l) {
    StateVector<double> f;
    EvaluateRotorcraft(a, lanes[l], kControls, AirAtElements<double>::Uniform(winds[l]), f);
    for (std::size_t i = 0; i < state::kCount; ++i) EXPECT_EQ(fp[i].v[l], f[i]) << "lane " << l << " derivative " << i;
  }
}

TEST(RotorcraftModel, ClockwiseRotorIsTheMirrorImageOfCounterClockwise) {
  // The mirror image (y -> -y) of the aircraft, its state and the wind has the mirrored derivative:
  // vectors (position, velocity) flip y, pseudovectors (rates) flip x and z, the quaternion
  // (w, x, y, z) -> (w, -x, y, -z); rotor states are in each rotor's own coordinates and stay.
  const Aircraft a = testing::MakeTestAircraft(), m = MirrorAircraft(a);
  const StateVector<double> x = SampleState();
  StateVector<double> xm = x, f, fm;
  auto mirror = [](StateVector<double>& s) {
    s[state::kPosition + 1] *= -1;
    s[state::kQuaternion + 1] *= -1;
    s[state::kQuaternion + 3] *= -1;
    s[state::kVelocity + 1] *= -1;
    s[state::kRate] *= -1;
    s[state::kRate + 2] *= -1;
  };
  mirror(xm);
  EvaluateRotorcraft(a, x, kControls, AirAtElements<double>::Uniform(kWind), f);
  EvaluateRotorcraft(m, xm, kControls, AirAtElements<double>::Uniform({kWind.x, -kWind.y, kWind.z}), fm);
  mirror(fm);
  for (std::size_t i = 0; i < state::kCount; ++i) EXPECT_NEAR(fm[i], f[i], 1e-9 * (1 + std::abs(f[i]))) << i;
}

TEST(RotorcraftModel, AStepAllocatesNothing) {
  if (!testing::AllocationsCounted()) GTEST_SKIP() << "a ThreadSanitizer build keeps no allocation count";
  const Aircraft a = testing::MakeTestAircraft();
  StateVector<double> x = SampleState();
  const AirAtElements<double> air = AirAtElements<double>::Uniform(kWind);
  StepRungeKutta4(a, x, kControls, air, 0.01);  // warm-up
  const long before = testing::AllocationCount();
  for (int k = 0; k < 10; ++k) StepRungeKutta4(a, x, kControls, air, 0.01);
  EXPECT_EQ(testing::AllocationCount(), before);
}

TEST(RotorcraftModel, UniformWindIsRelativeMotion) {
  // Galilean invariance of the aerodynamics: flying at v in still air, or hovering relative to the
  // ground in a wind of -v, gives the same accelerations (the frame chain W -> B and back).
  const Aircraft a = testing::MakeTestAircraft();
  StateVector<double> x = SampleState(), still = x, f1, f2;
  const frames::Rotation<double> R_WB = RotationFromQuaternion(&x[state::kQuaternion]);
  const Vec3d v_B{x[state::kVelocity], x[state::kVelocity + 1], x[state::kVelocity + 2]};
  const Vec3d v_W = R_WB * v_B;
  for (int i = 0; i < 3; ++i) still[state::kVelocity + i] = 0;
  EvaluateRotorcraft(a, x, kControls, AirAtElements<double>::Uniform({0, 0, 0}), f1);
  EvaluateRotorcraft(a, still, kControls, AirAtElements<double>::Uniform(-v_W), f2);
  for (std::size_t i = state::kVelocity; i < state::kCount; ++i) {
    // The velocity derivative differs by the w x v transport term only.
    if (i >= state::kVelocity && i < state::kVelocity + 3) continue;
    EXPECT_NEAR(f1[i], f2[i], 1e-9 * (1 + std::abs(f1[i]))) << i;
  }
  const Vec3d w{x[state::kRate], x[state::kRate + 1], x[state::kRate + 2]};
  const Vec3d transport = Cross(w, v_B);
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(f1[state::kVelocity + i] + transport[i], f2[state::kVelocity + i], 1e-9) << i;
}

TEST(RotorcraftModel, EngineTorqueIsInternalAboutTheShaft) {
  // Inertia convention (docs/rotorcraft_model.md): a step dQ in the engine torque (the governor's
  // integral state, below the power limit) turns the airframe one way and spins the rotor up the
  // other, and moves nothing else. With the shaft upright (k = -z_B for a counter-clockwise rotor)
  // and Ixz = 0, by hand: the airframe about z, (Izz - I_b) dr_dot = dQ (the reaction yaws the nose
  // right); the drive, I_drive dOmega_dot = dQ - I_b k.dw_dot = dQ + I_b dr_dot. Both senses.
  for (const bool counterclockwise : {true, false}) {
    Aircraft a = testing::MakeTestAircraft();
    if (!counterclockwise) a = MirrorAircraft(a);
    a.main_rotor.shaft_tilt_forward_rad = 0;
    a.main_rotor.shaft_tilt_lateral_rad = 0;
    a.Ixz_kgm2 = 0;
    const double Ib = BladePolarInertia(a.main_rotor), I_drive = a.main_rotor.polar_inertia_kgm2;
    ASSERT_GT(I_drive, Ib);
    StateVector<double> x = SampleState(), stepped = x, f, fs;
    const double dQ = 500;  // [N m]; the sample state's 40 kN m stays under the power limit (2.19 MW / 26.5 rad/s = 82 kN m)
    stepped[state::kGovernor] += dQ;
    EvaluateRotorcraft(a, x, kControls, AirAtElements<double>::Uniform(kWind), f);
    EvaluateRotorcraft(a, stepped, kControls, AirAtElements<double>::Uniform(kWind), fs);
    const double sense = counterclockwise ? 1.0 : -1.0;  // the reaction's yaw direction
    const double dr_dot = fs[state::kRate + 2] - f[state::kRate + 2];
    EXPECT_NEAR(dr_dot, sense * dQ / (a.Izz_kgm2 - Ib), 1e-9 * dQ / a.Izz_kgm2) << counterclockwise;
    EXPECT_NEAR(fs[state::kRate] - f[state::kRate], 0, 1e-12) << counterclockwise;
    EXPECT_NEAR(fs[state::kRate + 1] - f[state::kRate + 1], 0, 1e-12) << counterclockwise;
    const double dOmega_dot = fs[state::kRotorSpeed] - f[state::kRotorSpeed];
    EXPECT_NEAR(dOmega_dot, (dQ + sense * Ib * dr_dot) / I_drive, 1e-9 * dQ / I_drive) << counterclockwise;
    // Nothing else moves: the flapping, inflow and body velocities do not see the engine.
    for (std::size_t i = state::kVelocity; i < state::kRate; ++i) EXPECT_EQ(fs[i], f[i]) << i;
    for (std::size_t i = state::kFlap; i < state::kRotorSpeed; ++i) EXPECT_EQ(fs[i], f[i]) << i;
  }
}

TEST(RotorcraftModel, HubAngularAccelerationPairsWithTheAirframesFlapInertiaShare) {
  // FlapInertialTerms::hub_angular_acceleration (on in the model; off, as measured against): the
  // cyclic flapping takes (1 + e S/I) q_dot into beta1c'' and (1 + e S/I) p_dot into beta1s'' (a disc
  // with no spring and no air stays put in space), and the airframe gives up the blades' flap
  // inertia about the hub's roll and pitch axes, N_b (I_b + e S) / 2, so that it is counted once.
  Aircraft a = testing::MakeTestAircraft();
  a.main_rotor.shaft_tilt_forward_rad = 0;
  a.main_rotor.shaft_tilt_lateral_rad = 0;
  a.Ixz_kgm2 = 0;
  a.main_rotor.flap_terms.hub_angular_acceleration = false;
  const Vec3d k = MainRotorSpinAxis_B(a.main_rotor);
  const AirframeInertia rigid = AirframeInertiaOf(a, k);
  double flap[3] = {1, 2, 3};
  AddHubAngularAccelerationToFlapping(a.main_rotor, Vec3d{0.4, 0.7, 0.9}, flap);
  EXPECT_EQ(flap[0], 1);  // off: nothing
  EXPECT_EQ(flap[1], 2);
  EXPECT_EQ(flap[2], 3);
  a.main_rotor.flap_terms.hub_angular_acceleration = true;
  const AirframeInertia split = AirframeInertiaOf(a, k);
  const double J = BladeFlapInertiaAboutHubAxes(a.main_rotor), factor = FlapInertialOffsetFactor(a.main_rotor);
  EXPECT_DOUBLE_EQ(J, 0.5 * a.main_rotor.blade_count * (a.main_rotor.blade_flap_inertia_kgm2 +
                                                       a.main_rotor.hinge_offset_m * a.main_rotor.blade_first_mass_moment_kgm));
  EXPECT_NEAR(split.I[0][0], rigid.I[0][0] - J, 1e-9 * J);
  EXPECT_NEAR(split.I[1][1], rigid.I[1][1] - J, 1e-9 * J);
  EXPECT_EQ(split.I[2][2], rigid.I[2][2]);  // the spin axis keeps the polar convention alone
  EXPECT_TRUE(split.IsPositiveDefinite());
  AddHubAngularAccelerationToFlapping(a.main_rotor, Vec3d{0.4, 0.7, 0.9}, flap);
  EXPECT_EQ(flap[0], 1);  // the coning does not see the hub's roll or pitch acceleration
  EXPECT_DOUBLE_EQ(flap[1], 2 + factor * 0.7);
  EXPECT_DOUBLE_EQ(flap[2], 3 + factor * 0.4);
}

}  // namespace
}  // namespace deckwake::rotorcraft
