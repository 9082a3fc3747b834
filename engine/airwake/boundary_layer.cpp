#include "engine/airwake/boundary_layer.h"

#include <algorithm>
#include <cmath>

#include "engine/core/demand.h"
#include "engine/core/interpolation.h"
#include "engine/core/vector_math.h"

namespace deckwake::airwake {

BoundaryLayerProfile::BoundaryLayerProfile(std::vector<BoundaryLayerRow> rows) : rows_(std::move(rows)) {
  DECKWAKE_DEMAND(!rows_.empty());
  for (std::size_t i = 1; i < rows_.size(); ++i) DECKWAKE_DEMAND(rows_[i].height_m > rows_[i - 1].height_m);
  for (const BoundaryLayerRow& r : rows_) heights_m_.push_back(r.height_m);
}

BoundaryLayerRow BoundaryLayerProfile::At(double height_m) const {
  if (rows_.size() == 1) return rows_.front();
  const AxisPosition pos = LocateOnAxis(heights_m_, height_m);
  const BoundaryLayerRow& a = rows_[pos.cell];
  const BoundaryLayerRow& b = rows_[pos.cell + 1];
  const double t = pos.fraction;
  BoundaryLayerRow r;
  r.height_m = height_m;
  r.speed_ratio = a.speed_ratio + t * (b.speed_ratio - a.speed_ratio);
  for (int i = 0; i < 3; ++i) {
    r.intensity[i] = a.intensity[i] + t * (b.intensity[i] - a.intensity[i]);
    r.length_m[i] = a.length_m[i] + t * (b.length_m[i] - a.length_m[i]);
  }
  return r;
}

double VonKarmanPsd(int component, double frequency_hz, double sigma_mps, double length_m, double speed_mps) {
  if (frequency_hz <= 0.0 || sigma_mps <= 0.0 || speed_mps <= 0.0) return 0.0;
  const double time_scale_s = length_m / speed_mps;
  const double n = frequency_hz * time_scale_s;
  const double n2 = n * n;
  const double shape = component == 0 ? 4.0 / math::Pow(1.0 + 70.8 * n2, 5.0 / 6.0)
                                       : 4.0 * (1.0 + 755.2 * n2) / math::Pow(1.0 + 283.2 * n2, 11.0 / 6.0);
  return sigma_mps * sigma_mps * time_scale_s * shape;
}

void AtmospherePsdS(const BoundaryLayerRow& row, double wind_mps, double convection_mps, double beta_rad,
                    double frequency_hz, double psd_S[3]) {
  AtmosphereSpectrum(row, wind_mps, convection_mps, beta_rad).At(frequency_hz, psd_S);
}

AtmosphereSpectrum::AtmosphereSpectrum(const BoundaryLayerRow& row_, double wind_mps, double convection_mps_, double beta_rad)
    : row(row_),
      u_mean_mps(row_.speed_ratio * wind_mps),
      convection_mps(std::max(convection_mps_, 0.1)),  // no division by zero in a calm
      cos_beta(math::Cos(beta_rad)),
      sin_beta(math::Sin(beta_rad)) {}

void AtmosphereSpectrum::At(double frequency_hz, double psd_S[3], int first_component, int end_component) const {
  // u and v mix the along- and cross-wind spectra (0 and 1); w is the vertical one (2).
  const bool horizontal = first_component < 2;
  double along_wind[3] = {};
  for (int i = horizontal ? 0 : 2; i < (end_component > 2 ? 3 : 2); ++i)
    along_wind[i] = VonKarmanPsd(i, frequency_hz, row.intensity[i] * u_mean_mps, row.length_m[i], convection_mps);
  const double c = cos_beta, s = sin_beta;
  if (first_component <= 0 && end_component > 0) psd_S[0] = c * c * along_wind[0] + s * s * along_wind[1];
  if (first_component <= 1 && end_component > 1) psd_S[1] = s * s * along_wind[0] + c * c * along_wind[1];
  if (end_component > 2) psd_S[2] = along_wind[2];
}

}  // namespace deckwake::airwake
