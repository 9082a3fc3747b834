#pragma once
// Small numerical helpers shared by the tables (grid axes, frequency axes, profiles, time
// histories) and the blends of the air-wake model.
#include <algorithm>
#include <cstddef>
#include <vector>

namespace deckwake {

/// Position of `value` on a strictly increasing axis of at least two points: the segment index i
/// (0 .. n-2) and the fraction t in [0, 1] with value = axis[i] + t (axis[i+1] - axis[i]). Values
/// beyond the ends are clamped to them; NaN goes to the first point (never an index off the axis).
struct AxisPosition {
  std::size_t cell = 0;
  double fraction = 0.0;
};
inline AxisPosition LocateOnAxis(const std::vector<double>& axis, double value) {
  if (!(value > axis.front())) return {0, 0.0};
  if (value >= axis.back()) return {axis.size() - 2, 1.0};
  const auto upper = std::upper_bound(axis.begin(), axis.end(), value);  // first point above value
  const std::size_t cell = static_cast<std::size_t>(upper - axis.begin()) - 1;
  return {cell, (value - axis[cell]) / (axis[cell + 1] - axis[cell])};
}

/// LocateOnAxis, trying the cell `guess` first (a point that moves a little stays in its cell): the
/// same cell and fraction, without the search when the guess holds.
inline AxisPosition LocateOnAxisNear(const std::vector<double>& axis, double value, std::size_t guess) {
  if (guess + 1 < axis.size() && value > axis.front() && value < axis.back() && axis[guess] <= value && value < axis[guess + 1])
    return {guess, (value - axis[guess]) / (axis[guess + 1] - axis[guess])};
  return LocateOnAxis(axis, value);
}

/// Linear interpolation of y(axis) at `value`, held constant beyond the ends.
inline double InterpolateOnAxis(const std::vector<double>& axis, const double* y, double value) {
  const AxisPosition p = LocateOnAxis(axis, value);
  return y[p.cell] + p.fraction * (y[p.cell + 1] - y[p.cell]);
}

/// C1 blend from 0 to 1 over s in [0, 1] (3 s^2 - 2 s^3), clamped outside: no jump and no kink.
/// Trapezoid-rule integral of y over the increasing abscissae x (same sizes; 0 for fewer than two).
inline double TrapezoidIntegral(const std::vector<double>& x, const std::vector<double>& y) {
  double sum = 0;
  for (std::size_t k = 1; k < x.size(); ++k) sum += 0.5 * (y[k] + y[k - 1]) * (x[k] - x[k - 1]);
  return sum;
}

inline double SmoothStep(double s) {
  s = std::clamp(s, 0.0, 1.0);
  return s * s * (3.0 - 2.0 * s);
}

}  // namespace deckwake
