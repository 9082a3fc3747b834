#pragma once
// Spatial correlation of the turbulence (seed 001, "Database Implementation Issues": "spatial
// correlation effects are represented by correlation coefficients that are determined from turbulent
// fluctuation time histories between neighbouring spatial locations").
//
// Coefficients: for every grid node and each axis with a neighbour on its + side, the correlation
// coefficient rho = cov(a, b) / (sigma_a sigma_b) of the simultaneous fluctuations of each component.
// Model: engine/turbulence/correlation_model.h, a separable exponential per component. Each length is
// fitted by Ceres to the coefficients of the pairs along its axis (least squares on rho).
#include <array>
#include <memory>
#include <string>
#include <vector>

#include "engine/airwake/ship_database.h"
#include "engine/turbulence/correlation_model.h"

namespace ceres {
class CostFunction;
}

namespace deckwake::fits {

/// The sample correlation coefficient of two equally long records (their means removed). Returns 0
/// when either has no variance.
double CorrelationCoefficient(const std::vector<double>& a, const std::vector<double>& b);

/// The cost function of one pair in the fit of a length (one residual exp(-d / L) - rho, one parameter
/// ln L). Exposed for its derivative test.
std::unique_ptr<ceres::CostFunction> MakeCorrelationCostFunction(double separation_m, double rho);

/// L per component and axis, fitted to the pairs (lengths bounded to [1e-3, 1e4] m; an axis without a
/// positive coefficient gets the lower bound: no correlation at the grid's spacing). `where` names the
/// data in the message of a failed solve. @throws InputError if Ceres does not converge.
turbulence::CorrelationModel FitCorrelationModel(const std::vector<airwake::CorrelationPair>& pairs, const std::string& where);

}  // namespace deckwake::fits
