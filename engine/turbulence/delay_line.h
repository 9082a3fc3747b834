#pragma once
// A fixed-length history of a sampled vector signal, read back at a delay with linear interpolation
// between samples: the convected turbulence phase between the helicopter's points (a point downstream
// sees the eddies an upstream point saw, a convection time earlier; Taylor's frozen turbulence).
// Memory is allocated at construction; Push and Read allocate nothing.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

#include "engine/core/demand.h"

namespace deckwake::turbulence {

class DelayLine {
 public:
  /// Holds `capacity` samples of `width` values taken every `time_step_s`.
  DelayLine(std::size_t width, std::size_t capacity, double time_step_s)
      : width_(width), capacity_(std::max<std::size_t>(capacity, 2)), dt_(time_step_s), data_(width_ * capacity_, 0.0) {
    DECKWAKE_DEMAND(width_ > 0 && dt_ > 0);
  }

  /// Appends the newest sample (width values).
  void Push(const double* values) {
    std::copy(values, values + width_, &data_[head_ * width_]);
    head_ = (head_ + 1) % capacity_;
    count_ = std::min(count_ + 1, capacity_);
  }

  /// Component `i` of the signal `delay_s` before the newest sample, linearly interpolated; delays
  /// beyond the history (or before the first sample) are clamped to the oldest sample held.
  double Read(std::size_t i, double delay_s) const {
    DECKWAKE_DEMAND(count_ > 0 && i < width_);
    const double steps = std::clamp(delay_s / dt_, 0.0, static_cast<double>(count_ - 1));
    const std::size_t back = static_cast<std::size_t>(std::floor(steps));
    const double fraction = steps - static_cast<double>(back);
    const double newer = At(back, i);
    const double older = back + 1 < count_ ? At(back + 1, i) : newer;
    return newer + fraction * (older - newer);
  }

  std::size_t capacity() const { return capacity_; }
  /// [bytes] the history's heap memory.
  std::size_t HeapBytes() const { return data_.capacity() * sizeof(double); }

 private:
  // The sample `back` steps before the newest.
  double At(std::size_t back, std::size_t i) const {
    const std::size_t index = (head_ + capacity_ - 1 - back) % capacity_;
    return data_[index * width_ + i];
  }
  std::size_t width_, capacity_;
  double dt_;
  std::vector<double> data_;
  std::size_t head_ = 0, count_ = 0;
};

}  // namespace deckwake::turbulence
