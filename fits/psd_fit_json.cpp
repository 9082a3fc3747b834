#include "fits/psd_fit_json.h"

#include <cmath>

#include "fits/spectral_filter_realization.h"

namespace deckwake::fits {
namespace {

nlohmann::json Parameters(const PsdFit& fit) {
  const std::vector<double>& p = fit.parameters;
  nlohmann::json j = nlohmann::json::object();
  switch (fit.shape.family) {
    case PsdFamily::kVonKarman:
      j["form"] = fit.shape.transverse ? "transverse" : "longitudinal";
      j["variance"] = std::exp(p[0]);
      j["time_scale_s"] = std::exp(p[1]);
      break;
    case PsdFamily::kRational: {
      j["order"] = fit.shape.order;
      j["gain"] = std::exp(p[0]);
      nlohmann::json poles = nlohmann::json::array(), zeros = nlohmann::json::array();
      for (const RationalSection& s : RationalSections(fit.shape, p)) {
        nlohmann::json section = {{"f_hz", s.f_hz}};
        if (s.quadratic) section["zeta"] = s.zeta;
        (s.pole ? poles : zeros).push_back(section);
      }
      j["poles"] = poles;
      j["zeros"] = zeros;
      break;
    }
    case PsdFamily::kPeaks: {
      j["plateau"] = {{"level_per_hz", std::exp(p[0])}, {"corner_hz", std::exp(p[1])}};
      nlohmann::json peaks = nlohmann::json::array();
      for (int k = 0; k < fit.shape.order; ++k)
        peaks.push_back({{"height_per_hz", std::exp(p[2 + 3 * k])}, {"f_hz", std::exp(p[3 + 3 * k])}, {"zeta", std::exp(p[4 + 3 * k])}});
      j["peaks"] = peaks;
      break;
    }
  }
  j["log_parameters"] = p;
  return j;
}

}  // namespace

nlohmann::json FitToJson(const PsdFit& fit) {
  nlohmann::json j;
  j["model"] = kPsdFamilyNames[static_cast<int>(fit.shape.family)];
  j["parameters"] = Parameters(fit);
  j["within_2db_fraction"] = fit.within_2db_fraction;
  j["within_2db_floor"] = fit.within_2db_floor;
  j["variance_ratio"] = fit.variance_ratio;
  j["rms_db"] = fit.rms_db;
  j["bic"] = fit.bic;
  j["termination"] = fit.termination;
  j["passed"] = fit.passed;
  if (!fit.passed) j["failure"] = fit.failure;
  nlohmann::json bands = nlohmann::json::array();
  for (const BandError& b : fit.bands)
    bands.push_back({{"low_hz", b.low_hz}, {"high_hz", b.high_hz}, {"points", b.points}, {"mean_db", b.mean_db}, {"rms_db", b.rms_db}});
  j["octave_errors"] = bands;
  if (fit.shape.family == PsdFamily::kRational) {
    const turbulence::ContinuousFilter f = RealiseRationalFilter(fit.shape, fit.parameters);
    nlohmann::json a = nlohmann::json::array(), b = nlohmann::json::array(), c = nlohmann::json::array();
    for (int r = 0; r < f.order; ++r) {
      nlohmann::json row = nlohmann::json::array();
      for (int col = 0; col < f.order; ++col) row.push_back(f.A[r * turbulence::kMaxFilterOrder + col]);
      a.push_back(row);
      b.push_back(f.B[r]);
      c.push_back(f.C[r]);
    }
    j["state_space"] = {{"A", a}, {"B", b}, {"C", c}};
  }
  return j;
}

}  // namespace deckwake::fits
