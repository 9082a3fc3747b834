#pragma once
// Helpers for physics templated on the scalar type (double, ceres::Jet, a SIMD pack of trials,
// later CUDA): the value of a scalar for table look-ups, and branch-free comparisons and selections
// that work lane by lane for packs (engine/core/pack.h), so that one source serves every type.
#include <array>
#include <cstddef>
#include <type_traits>
#include <vector>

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

/// Linear interpolation of tables that share one axis x at one (possibly differentiable) abscissa
/// `at`: the segment is found once, on the value (per lane for packs), and serves every table looked
/// up (a gain schedule's many gains); the interpolation carries the derivative. Clamped at the ends.
/// Holds references to x and copies at; use it while x lives.
template <typename T>
class TableLookup {
 public:
  TableLookup(std::vector<double>&& x, const T& at) = delete;  // x is kept by reference: no temporaries
  TableLookup(const std::vector<double>& x, const T& at) : x_(x), at_(at) {
    if constexpr (kIsPack<T>) {
      for (int i = 0; i < T::kLanes; ++i) segment_[static_cast<std::size_t>(i)] = Segment(at.v[i]);
    } else {
      segment_[0] = Segment(ValueOf(at));
    }
  }
  /// y at `at` (y has x's length).
  T operator()(const std::vector<double>& y) const {
    if constexpr (kIsPack<T>) {
      T r;
      for (int i = 0; i < T::kLanes; ++i) r.v[i] = Interpolate(y, segment_[static_cast<std::size_t>(i)], at_.v[i]);
      return r;
    } else {
      return Interpolate(y, segment_[0], at_);
    }
  }

 private:
  static constexpr std::size_t kLanes = [] {
    if constexpr (kIsPack<T>) return static_cast<std::size_t>(T::kLanes);
    else return std::size_t{1};
  }();
  static constexpr std::ptrdiff_t kBelow = -1, kAbove = -2;  // clamped to the first or last value
  std::ptrdiff_t Segment(double v) const {
    if (v <= x_.front()) return kBelow;
    if (v >= x_.back()) return kAbove;
    return static_cast<std::ptrdiff_t>(LocateOnAxis(x_, v).cell);
  }
  template <typename S>
  S Interpolate(const std::vector<double>& y, std::ptrdiff_t segment, const S& at) const {
    if (segment == kBelow) return S(y.front());
    if (segment == kAbove) return S(y.back());
    const auto c = static_cast<std::size_t>(segment);
    const double slope = (y[c + 1] - y[c]) / (x_[c + 1] - x_[c]);
    return S(y[c]) + S(slope) * (at - S(x_[c]));
  }
  const std::vector<double>& x_;
  T at_;
  std::array<std::ptrdiff_t, kLanes> segment_{};
};

/// One table's value at `at` (TableLookup for a single table).
template <typename T>
T TableAt(const std::vector<double>& x, const std::vector<double>& y, const T& at) {
  return TableLookup<T>(x, at)(y);
}

}  // namespace deckwake
