#include "studies/synth/synthetic_frigate.h"

#include <algorithm>
#include <cmath>
#include <complex>
#include <unsupported/Eigen/FFT>

#include "engine/core/interpolation.h"
#include "engine/core/units.h"
#include "engine/ship/ship_pose.h"
#include "engine/random/philox_stream.h"
#include "fits/welch.h"

namespace deckwake::synth {
namespace {

using units::kPi;

// --- Model coefficients (docs/synthetic_frigate.md explains each and what it is calibrated to) ---
constexpr double kHangarBlockLength_m = 15.0;  // superstructure block ahead of the hangar face (assumed)
constexpr double kRoughness_m = 1.5e-3;        // z0, Charnock at 50 kt (airwake_facts.md)
// Recirculation behind the hangar: deficit D(s) = kDeficitPeak / (1 + (s / kDeficitScale)^kDeficitPower),
// s = distance aft of the lee face in hangar heights. Gives -0.27..-0.28 V reverse flow just aft of the
// face and reattachment (D = 1) 2.2 H aft (box-frigate CFD: -0.27 V, reattachment 2-2.4 H).
constexpr double kDeficitPeak = 1.30;
constexpr double kDeficitScale = 3.27;
constexpr double kDeficitPower = 2.64;
constexpr double kShearLayerGrowth = 0.2;      // deficit height delta = H (1 + 0.2 s)
constexpr double kWakeSpread = 0.08;           // wake half width grows by 8 % of its width per H
constexpr double kDownwashPeak = 0.18;         // -0.15..-0.2 V at 4-6 m, 10-16 m aft (CFD)
constexpr double kDownwashDistance = 2.0;      // [H] peak of the downwash aft of the face
constexpr double kDownwashHeight_m = 5.0;      // peak height of the downwash
constexpr double kInflowPeak = 0.12;           // lateral inflow toward the centre line (seed 000 fig. 6)
constexpr double kBlockagePeak = 0.35;         // deceleration ahead of a windward face
constexpr double kUpwashPeak = 0.15;           // upwash ahead of a windward face
constexpr double kSternDeficit = 0.30;         // separation off the transom edge in a rear wind
constexpr double kVortexStrength_m = 0.79;     // Gamma / (2 pi V) of the bank vortex at phi = 10 deg
constexpr double kVortexCore_m = 3.0;
constexpr double kVortexOffset_m = 2.0;        // centre across the wake, from its centre line
constexpr double kVortexHeight_m = 5.0;
// Wake turbulence: sigma / V per component, peaked spectrum at the shedding frequency.
constexpr double kWakeSigma[3] = {0.15, 0.14, 0.12};  // within 5 m of the deck: 10-19 % V (CFD)
constexpr double kTurbulenceHeight_m = 2.0;    // highest at the lowest plane, falling with height (seed 000)
constexpr double kTurbulenceHeightBanked_m = 7.0;  // between the 3rd and 5th planes when banked (seed 000 fig. 18)
constexpr double kTurbulenceDepth_m = 4.0;
constexpr double kStrouhalOnHangarHeight = 0.128;  // f H / V: 0.5 Hz at 50 kt (seed 000 sec. 2.4)
constexpr double kSpectralDamping = 0.35;      // width of the shedding peak (second-order band-pass)
// Low-Reynolds-number changes near the deck at 25 kt (seed 000 sec. 2.5: similar except near the deck).
constexpr double kLowSpeedBubbleGrowth = 0.12;
constexpr double kLowSpeedTurbulenceGain = 0.10;
constexpr double kLowSpeedDepth_m = 3.0;
constexpr double kMeanNoise = 0.008;           // sigma of the mean "measurement" noise (2.6 % V error bound, seed 000)

// Simulated measurement records: full-scale sampling, segments and record length of the Welch estimate.
constexpr double kSampleRate_Hz = 8.0;
constexpr std::size_t kSegment = 128;          // 0.0625 Hz resolution, tables 0.0625 .. 3.9375 Hz
constexpr std::size_t kRecord = 1024;          // 15 half-overlapping segments, 128 s full scale

// x e^(1 - x): 0 at 0, peak 1 at x = 1, decaying after.
double RiseAndFall(double x) { return x <= 0 ? 0.0 : x * std::exp(1.0 - x); }

double LowSpeedFactor(double wind_kt) { return std::clamp(50.0 / wind_kt - 1.0, 0.0, 1.0); }

}  // namespace

SyntheticFrigateModel::SyntheticFrigateModel() {
  geometry_.length_m = 125.0;
  geometry_.beam_m = 15.4;
  geometry_.hangar_height_m = 6.6;
  geometry_.hangar_width_m = 12.0;
  geometry_.deck_length_m = 25.0;
  geometry_.deck_height_m = 8.0;
  geometry_.hangar_face_x_m = 12.5;
  geometry_.reference_point =
      "deck centre (seed 000 point A) on the flight-deck surface, on the centre line, 12.5 m forward of the stern";
  // Log-law boundary layer with Charnock roughness; I_u = 1 / ln(h / z0) (sigma_u = 2.5 u*, kappa = 0.4);
  // sigma_v / sigma_u = 0.8, sigma_w / sigma_u = 0.5 (neutral surface layer); length scales limited by
  // the wind-tunnel simulation, L_u = 25 (h / 10 m)^0.35 m, L_v = L_u / 3, L_w = L_u / 6 (assumed).
  std::vector<airwake::BoundaryLayerRow> rows;
  for (double h : {0.5, 1.0, 2.0, 5.0, 8.0, 10.0, 12.0, 15.0, 20.0, 25.0, 30.0, 40.0, 60.0, 100.0}) {
    airwake::BoundaryLayerRow r;
    r.height_m = h;
    r.speed_ratio = std::log(h / kRoughness_m) / std::log(reference_height_m() / kRoughness_m);
    const double iu = 1.0 / std::log(h / kRoughness_m);
    r.intensity = {iu, 0.8 * iu, 0.5 * iu};
    const double lu = 25.0 * std::pow(h / 10.0, 0.35);
    r.length_m = {lu, lu / 3.0, lu / 6.0};
    rows.push_back(r);
  }
  boundary_layer_ = airwake::BoundaryLayerProfile(rows);
}

SyntheticFrigateModel::WakeCoordinates SyntheticFrigateModel::Coordinates(const SyntheticCase& c, const Vec3d& p) const {
  WakeCoordinates w;
  const double beta = units::DegToRad(c.beta_deg);
  w.along = airwake::AirDirectionFromSideslip(beta);
  w.across = {-w.along.y, w.along.x, 0.0};
  const double H = geometry_.hangar_height_m;
  const double half_length = 0.5 * kHangarBlockLength_m, half_width = 0.5 * geometry_.hangar_width_m;
  const Vec3d block_centre{geometry_.hangar_face_x_m + half_length, 0.0, 0.0};
  const Vec3d r{p.x - block_centre.x, p.y - block_centre.y, 0.0};
  // The lee face of the block, seen along the wind, and the block's width across it.
  const double lee_distance = half_length * std::abs(w.along.x) + half_width * std::abs(w.along.y);
  const double downstream_m = Dot(r, w.along) - lee_distance;
  w.s = downstream_m / H;
  w.ramp = SmoothStep((downstream_m + 3.0) / 3.0);
  w.half_width = (half_width * std::abs(w.along.x) + half_length * std::abs(w.along.y)) *
                 (1.0 + kWakeSpread * std::max(w.s, 0.0));
  w.eta = Dot(r, w.across);
  w.height = -p.z;
  return w;
}

double SyntheticFrigateModel::HeightAboveSea(const SyntheticCase& c, const Vec3d& p) const {
  return ship::ShipPose::AtRest(geometry_.deck_height_m, units::DegToRad(c.phi_deg)).HeightAboveSea(p);
}

Vec3d SyntheticFrigateModel::MeanRatio(const SyntheticCase& c, const Vec3d& p) const {
  const WakeCoordinates w = Coordinates(c, p);
  const double H = geometry_.hangar_height_m;
  const double f = boundary_layer_.SpeedRatio(HeightAboveSea(c, p));
  const double s_plus = std::max(w.s, 0.0);
  const double eta_n = w.eta / w.half_width;
  const double lateral = 1.0 / (1.0 + eta_n * eta_n * eta_n * eta_n);  // plateau across the hangar width
  const double zeta = std::max(w.height, 0.0);
  const double near_deck = std::exp(-zeta / kLowSpeedDepth_m);
  const double low_speed = LowSpeedFactor(c.wind_kt);

  // Streamwise deficit: recirculation and recovery downstream, blockage upstream of a windward face.
  const double scale = kDeficitScale * (1.0 + kLowSpeedBubbleGrowth * low_speed * near_deck);
  const double deficit_depth = H * (1.0 + kShearLayerGrowth * s_plus);
  const double height_profile = 1.0 / (1.0 + std::pow(zeta / deficit_depth, 4));
  double deficit = w.ramp * kDeficitPeak / (1.0 + std::pow(s_plus / scale, kDeficitPower)) * lateral * height_profile;
  const double upstream = (1.0 - w.ramp) * std::exp(std::min(w.s, 0.0) / 0.8);
  deficit += upstream * kBlockagePeak * lateral / (1.0 + std::pow(zeta / H, 4));
  // Rear wind: separation off the transom edge, a thin slow layer over the deck.
  const double from_astern = std::max(w.along.x, 0.0);
  if (from_astern > 0) {
    const double stern_x = geometry_.hangar_face_x_m - geometry_.deck_length_m;
    const double past_stern_m = (p.x - stern_x) * w.along.x;
    deficit += from_astern * from_astern * kSternDeficit * std::exp(-zeta / 1.5) * SmoothStep(past_stern_m / 2.0) *
               std::exp(-std::max(past_stern_m, 0.0) / 12.0);
  }
  // Downwash into the wake and lateral inflow toward its centre line (seed 000 figs. 5-6).
  const double entrain = w.ramp * RiseAndFall(s_plus / kDownwashDistance) * RiseAndFall(zeta / kDownwashHeight_m);
  double down = kDownwashPeak * lateral * entrain;
  down -= upstream * kUpwashPeak * lateral * RiseAndFall(zeta / H);
  double across = -kInflowPeak * eta_n * std::exp(0.5 * (1.0 - eta_n * eta_n)) * entrain;
  // Bank: a streamwise vortex over the deck (seed 000 sec. 2.3: 3D vortices, lateral speeds that change
  // sign with height and across the deck), Lamb-Oseen, strength proportional to the bank.
  if (c.phi_deg != 0.0) {
    const double d_eta = w.eta - kVortexOffset_m, d_zeta = zeta - kVortexHeight_m;
    const double r2 = d_eta * d_eta + d_zeta * d_zeta;
    if (r2 > 0) {
      const double r = std::sqrt(r2);
      const double swirl = (c.phi_deg / 10.0) * kVortexStrength_m * (1.0 - std::exp(-r2 / (kVortexCore_m * kVortexCore_m))) / r *
                           w.ramp * std::exp(-s_plus / 6.0);
      across += -swirl * d_zeta / r;
      down += -swirl * d_eta / r;  // up-going on the +eta side
    }
  }
  // Free stream in the configuration's (banked) S frame plus the ship's effect.
  const auto R_SW = ship::ShipPose::AtRest(geometry_.deck_height_m, units::DegToRad(c.phi_deg)).R_WS.Transpose();
  const Vec3d e_S = R_SW * w.along;
  return f * e_S + f * (-deficit * w.along + across * w.across + Vec3d{0.0, 0.0, down});
}

Vec3d SyntheticFrigateModel::WakeSigmaRatio(const SyntheticCase& c, const Vec3d& p) const {
  const WakeCoordinates w = Coordinates(c, p);
  const double s_plus = std::max(w.s, 0.0);
  const double eta_n = w.eta / w.half_width;
  const double lateral = 1.0 / (1.0 + eta_n * eta_n * eta_n * eta_n);
  const double zeta = std::max(w.height, 0.0);
  const double bank = std::abs(c.phi_deg) / 10.0;
  const double centre = kTurbulenceHeight_m + bank * (kTurbulenceHeightBanked_m - kTurbulenceHeight_m);
  const double dz = (zeta - centre) / kTurbulenceDepth_m;
  const double height_profile = 1.0 / (1.0 + dz * dz * dz * dz);
  const double streamwise = 0.4 + 0.6 * RiseAndFall(s_plus / 2.0);  // the shear layer grows to reattachment
  const double gain = (1.0 + 0.2 * bank) *
                      (1.0 + kLowSpeedTurbulenceGain * LowSpeedFactor(c.wind_kt) * std::exp(-zeta / kLowSpeedDepth_m));
  double level = w.ramp * lateral * height_profile * streamwise * gain;
  // Rear wind: the transom's separated layer is the only wake turbulence on the deck.
  const double from_astern = std::max(w.along.x, 0.0);
  level += from_astern * from_astern * 0.5 * std::exp(-zeta / 2.0);
  return {kWakeSigma[0] * level, kWakeSigma[1] * level, kWakeSigma[2] * level};
}

double SyntheticFrigateModel::WakePeakFrequency(const SyntheticCase& c) const {
  return kStrouhalOnHangarHeight * units::KnotsToMps(c.wind_kt) / geometry_.hangar_height_m;
}

double SyntheticFrigateModel::NormalisedPsd(const SyntheticCase& c, const Vec3d& p, int component, double f) const {
  if (f <= 0) return 0.0;
  const double v_mps = units::KnotsToMps(c.wind_kt);
  // Atmosphere, as the engine evaluates it (tunnel: the ship is still, V_rel = V_wind).
  const airwake::BoundaryLayerRow row = boundary_layer_.At(HeightAboveSea(c, p));
  double atmosphere[3];
  airwake::AtmospherePsdS(row, v_mps, row.speed_ratio * v_mps, units::DegToRad(c.beta_deg), f, atmosphere);
  // Wake: a second-order band-pass spectrum with unit integral at the shedding frequency,
  // Phi(f) = (4 zeta / (pi f_p)) x^2 / ((1 - x^2)^2 + 4 zeta^2 x^2), x = f / f_p.
  const double f_p = WakePeakFrequency(c);
  const double x = f / f_p, z = kSpectralDamping;
  const double shape = 4.0 * z / (kPi * f_p) * x * x / ((1.0 - x * x) * (1.0 - x * x) + 4.0 * z * z * x * x);
  const double sigma = WakeSigmaRatio(c, p)[component];
  return atmosphere[component] / (v_mps * v_mps) + sigma * sigma * shape;
}

void SetFlightDeckVolumeRules(airwake::ShipDatabase& db) {
  using airwake::FaceId;
  db.faces[static_cast<int>(FaceId::kAft)] = {false, 15.0};
  db.faces[static_cast<int>(FaceId::kForward)] = {true, 0.0};   // hangar face
  db.faces[static_cast<int>(FaceId::kPort)] = {false, 8.0};
  db.faces[static_cast<int>(FaceId::kStarboard)] = {false, 8.0};
  db.faces[static_cast<int>(FaceId::kTop)] = {false, 10.0};
  db.faces[static_cast<int>(FaceId::kBottom)] = {true, 0.0};    // flight deck
  db.validity.mirror_symmetric = true;
  db.validity.max_interpolation_gap_deg = 15.0;
  db.validity.speed_similarity = false;
}

airwake::ShipDatabase SynthesizeFrigateDatabase(std::uint64_t seed) {
  const SyntheticFrigateModel model;
  airwake::ShipDatabase db;
  db.name = "La Fayette-class frigate (SYNTHETIC)";
  db.description =
      "SYNTHETIC database generated by `deckwake db synth --seed " + std::to_string(seed) +
      "` from the analytic bluff-body model of docs/synthetic_frigate.md, calibrated to what seed 000 (ONERA, La Fayette, "
      "1/50 wind tunnel) reports qualitatively and to the box-frigate CFD and marine boundary-layer figures of "
      "shared/data/airwake_facts.md. No measured data: the PSD tables are Welch estimates of simulated Gaussian records.";
  db.synthetic = true;
  db.geometry = model.geometry();
  // Seed 000's frigate axes: X aft, Z up (Y starboard for a right-handed set), origin at the stern on the
  // centre line at deck level.
  const double stern_x = db.geometry.hangar_face_x_m - db.geometry.deck_length_m;
  db.data_axes = frames::DataAxes::FromSpec({"-x_S", "+y_S", "-z_S"}, {stern_x, 0.0, 0.0}, "synthetic data_axes");
  db.model_scale = 50.0;
  db.frequency_scaling =
      "full-scale frequency = wind-tunnel frequency / 50 at equal wind speed (seed 000 sec. 2.2); simulated records are "
      "sampled at 8 Hz full scale";
  db.reference_height_m = model.reference_height_m();
  // Measured volume: 20 m aft of point A (7.5 m behind the stern) to 1.5 m short of the hangar face,
  // 10 m either side of the centre line, seed 000's eight planes (8.4 m assumed).
  db.grid = airwake::RectilinearGrid({-20.0, -16.0, -12.5, -9.0, -6.0, -3.0, 0.0, 3.0, 6.0, 8.5, 11.0},
                                     {-10.0, -7.0, -4.5, -2.5, 0.0, 2.5, 4.5, 7.0, 10.0},
                                     {-18.4, -15.9, -13.4, -10.9, -8.4, -6.4, -4.4, -2.4});
  SetFlightDeckVolumeRules(db);
  db.boundary_layer = model.boundary_layer();

  struct CaseSpec {
    const char* name;
    SyntheticCase c;
    double reach_deg;
  };
  const CaseSpec cases[] = {{"v50_b0", {50, 0, 0}, 15},
                            {"v50_b15", {50, 15, 0}, 15},
                            {"v50_b180", {50, 180, 0}, 30},
                            {"v25_b0", {25, 0, 0}, 15},
                            {"v50_b15_p10", {50, 15, 10}, 15}};

  Eigen::FFT<double> fft;
  fft.SetFlag(Eigen::FFT<double>::HalfSpectrum);
  fits::WelchOptions welch;
  welch.sample_rate_hz = kSampleRate_Hz;
  welch.segment_length = kSegment;
  welch.overlap_fraction = 0.5;
  std::vector<std::complex<double>> spectrum(kRecord / 2 + 1);
  std::vector<double> record(kRecord);
  const std::size_t nodes = db.grid.node_count();
  for (std::uint32_t ci = 0; ci < std::size(cases); ++ci) {
    const CaseSpec& cs = cases[ci];
    airwake::Configuration config;
    config.name = cs.name;
    config.wind_kt = cs.c.wind_kt;
    config.beta_deg = cs.c.beta_deg;
    config.phi_deg = cs.c.phi_deg;
    config.sideslip_reach_deg = cs.reach_deg;
    config.mean_csv = std::string("mean_") + cs.name + ".csv";
    config.psd_csv = std::string("psd_") + cs.name + ".csv";
    config.mean_ratio_S.resize(nodes);
    // Welch bins 1 .. N/2 - 1: the mean-removed DC bin and the Nyquist bin (not doubled in a
    // one-sided estimate, half the dof) are not tabulated.
    for (std::size_t k = 1; k < kSegment / 2; ++k) config.psd.frequency_hz.push_back(k * kSampleRate_Hz / kSegment);
    const std::size_t nf = config.psd.frequency_hz.size();
    config.psd.density.assign(nodes * 3 * nf, 0.0);
    for (std::size_t node = 0; node < nodes; ++node) {
      const Vec3d p = db.grid.NodePosition(node);
      const random::Words noise = random::PhiloxWords(seed, ci, random::Stream::kSyntheticDatabase,
                                                      static_cast<std::uint32_t>(node), 0xFFFFFFFFu);
      const random::NormalPair n01 = random::NormalsFromWords(noise);
      const random::NormalPair n2 = random::NormalsFromWords(
          random::PhiloxWords(seed, ci, random::Stream::kSyntheticDatabase, static_cast<std::uint32_t>(node), 0xFFFFFFFEu));
      config.mean_ratio_S[node] = model.MeanRatio(cs.c, p) + kMeanNoise * Vec3d{n01.first, n01.second, n2.first};
      for (int i = 0; i < 3; ++i) {
        // A Gaussian record with the model spectrum: random complex amplitudes with
        // E|X_k|^2 = S(f_k) fs N / 2, so that 2 |X_k|^2 / (fs N) estimates S(f_k).
        const std::uint32_t slot = static_cast<std::uint32_t>(node * 3 + i);
        spectrum.front() = spectrum.back() = 0.0;
        for (std::size_t k = 1; k < kRecord / 2; ++k) {
          const double f = k * kSampleRate_Hz / kRecord;
          const double amplitude = std::sqrt(model.NormalisedPsd(cs.c, p, i, f) * kSampleRate_Hz * kRecord / 4.0);
          const random::NormalPair g = random::NormalsFromWords(
              random::PhiloxWords(seed, ci, random::Stream::kSyntheticDatabase, slot, static_cast<std::uint32_t>(k)));
          spectrum[k] = {amplitude * g.first, amplitude * g.second};
        }
        // x_n = (1/N) sum_k X_k e^(2 pi i k n / N) over both Hermitian halves, so var(x) = sum S df.
        fft.inv(record, spectrum);
        const fits::PsdEstimate estimate = fits::EstimatePsdWelch(record, welch);
        double* row = config.psd.density.data() + (node * 3 + static_cast<std::size_t>(i)) * nf;
        for (std::size_t k = 0; k < nf; ++k) row[k] = estimate.density[k + 1];
      }
    }
    db.configurations.push_back(std::move(config));
  }
  return db;
}

}  // namespace deckwake::synth
