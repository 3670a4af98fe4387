#pragma once
// Raw numbers for the fuzz targets: doubles are taken bit for bit from the
// input (every NaN, ±Inf, subnormal and huge value is reachable), small
// integers and choices from single bytes. Running out of input gives zeros,
// so every input is a valid case.
#include <bit>
#include <cstddef>
#include <cstdint>
#include <cstring>

namespace viabot::fuzz {

class RawInput {
 public:
  RawInput(const std::uint8_t* data, std::size_t size) : data_(data), size_(size) {}

  double real() {
    std::uint64_t bits = 0;
    take(&bits, sizeof bits);
    return std::bit_cast<double>(bits);
  }
  /// A byte, 0…255.
  int byte() {
    std::uint8_t b = 0;
    take(&b, 1);
    return b;
  }
  /// An integer in [lo, hi] from one or two bytes.
  int integer(int lo, int hi) {
    const unsigned span = static_cast<unsigned>(hi - lo) + 1u;
    unsigned v = static_cast<unsigned>(byte());
    if (span > 256u) v = (v << 8) | static_cast<unsigned>(byte());
    return lo + static_cast<int>(v % span);
  }
  /// A finite double in [lo, hi]: the raw bits' fraction of the interval.
  double in_range(double lo, double hi) {
    std::uint64_t bits = 0;
    take(&bits, sizeof bits);
    const double f = static_cast<double>(bits >> 11) * 0x1.0p-53;  // [0, 1)
    return lo + (hi - lo) * f;
  }
  bool empty() const { return size_ == 0; }

 private:
  void take(void* out, std::size_t n) {
    const std::size_t k = n < size_ ? n : size_;
    if (k > 0) std::memcpy(out, data_, k);
    data_ += k;
    size_ -= k;
  }
  const std::uint8_t* data_;
  std::size_t size_;
};

}  // namespace viabot::fuzz
