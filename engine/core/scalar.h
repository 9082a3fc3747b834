#pragma once
// Helpers for physics templated on the scalar type (double, ceres::Jet, a SIMD pack of trials,
// later CUDA): the value of a scalar for table look-ups, and branch-free comparisons and selections
// that work lane by lane for packs (engine/core/pack.h), so that one source serves every type.
#include <cstddef>
#include <type_traits>

#include "engine/core/interpolation.h"

namespace deckwake {

/// True for SIMD packs (specialised in pack.h).
template <typename T>
inline constexpr bool kIsPack = false;

/// The plain double value of a non-pack scalar (ceres::Jet keeps it in member a).
template <typename T>
double ValueOf(const T& x) {
  static_assert(!kIsPack<T>, "a pack has no single value: use the lane-wise helpers");
  if constexpr (std::is_arithmetic_v<T>) {
    return static_cast<double>(x);
  } else {
    return ValueOf(x.a);
  }
}

/// a < b, lane by lane for packs (a bool otherwise).
template <typename T>
auto LessThan(const T& a, double b) {
  if constexpr (kIsPack<T>) {
    return typename T::Mask{a.v < b};
  } else {
    return ValueOf(a) < b;
  }
}

/// a > b, lane by lane for packs (false for NaN, like LessThan).
template <typename T>
auto GreaterThan(const T& a, double b) {
  if constexpr (kIsPack<T>) {
    return typename T::Mask{a.v > b};
  } else {
    return ValueOf(a) > b;
  }
}

/// a == 0 (either sign), lane by lane for packs (false for NaN).
template <typename T>
auto IsZero(const T& a) {
  if constexpr (kIsPack<T>) {
    return typename T::Mask{a.v == 0.0};
  } else {
    return ValueOf(a) == 0.0;
  }
}

/// a >= b, lane by lane for packs (the negation of LessThan).
template <typename T>
auto AtLeast(const T& a, double b) {
  if constexpr (kIsPack<T>) {
    return typename T::Mask{~LessThan(a, b).v};
  } else {
    return !LessThan(a, b);
  }
}

/// a && b, lane by lane for packs' masks.
template <typename M>
M Both(const M& a, const M& b) {
  if constexpr (std::is_same_v<M, bool>) {
    return a && b;
  } else {
    return M{a.v & b.v};
  }
}

/// mask ? a : b, lane by lane for packs. For ceres::Jet the unselected value, derivatives included,
/// is dropped (no NaN leaks from a guarded branch).
template <typename T, typename M>
T Select(const M& mask, const T& a, const T& b) {
  if constexpr (kIsPack<T>) {
    return T::FromVec(mask.v ? a.v : b.v);
  } else {
    return mask ? a : b;
  }
}

template <typename T>
T MaxOf(const T& a, double b) {
  return Select(LessThan(a, b), T(b), a);
}
template <typename T>
T MinOf(const T& a, const T& b) {
  // a < b lane by lane, comparing values (derivatives follow the selected side).
  if constexpr (kIsPack<T>) {
    return T::FromVec(a.v < b.v ? a.v : b.v);
  } else {
    return ValueOf(a) < ValueOf(b) ? a : b;
  }
}
/// +1 where x >= 0, -1 elsewhere (a constant: no derivative).
template <typename T>
T SignOf(const T& x) {
  return Select(LessThan(x, 0.0), T(-1), T(1));
}

/// Linear interpolation of a table at a (possibly differentiable) abscissa: the segment is chosen on
/// the value (per lane for packs), the interpolation carries the derivative. Clamped at the ends.
template <typename T>
T TableAt(const std::vector<double>& x, const std::vector<double>& y, const T& at) {
  if constexpr (kIsPack<T>) {
    T r;
    for (int i = 0; i < T::kLanes; ++i) r.v[i] = TableAt(x, y, at.v[i]);
    return r;
  } else {
    const double v = ValueOf(at);
    if (v <= x.front()) return T(y.front());
    if (v >= x.back()) return T(y.back());
    const AxisPosition p = LocateOnAxis(x, v);
    const double slope = (y[p.cell + 1] - y[p.cell]) / (x[p.cell + 1] - x[p.cell]);
    return T(y[p.cell]) + T(slope) * (at - T(x[p.cell]));
  }
}

}  // namespace deckwake
