#pragma once
// Counter-based random numbers: a draw is a pure function of (seed, stream,
// counter), so that results do not depend on the order in which robots,
// threads or processes ask for them.
//
// SplitMix64 (Steele, Lea and Flood, "Fast splittable pseudorandom number
// generators", OOPSLA 2014) finalizer applied to a mix of the three words.
// Doubles take the top 53 bits; normals use the Box–Muller transform on two
// such doubles. No std::*_distribution is used: their outputs differ between
// standard libraries.
#include <cmath>
#include <cstdint>
#include <numbers>

namespace viabot {

inline std::uint64_t splitmix64(std::uint64_t x) {
  x += 0x9E3779B97F4A7C15ull;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  return x ^ (x >> 31);
}

/// The raw 64-bit draw number `counter` of stream `stream` under `seed`.
inline std::uint64_t counter_draw(std::uint64_t seed, std::uint64_t stream, std::uint64_t counter) {
  return splitmix64(splitmix64(splitmix64(seed) ^ stream) ^ counter);
}

/// Uniform in [0, 1).
inline double counter_unit(std::uint64_t seed, std::uint64_t stream, std::uint64_t counter) {
  return static_cast<double>(counter_draw(seed, stream, counter) >> 11) * 0x1.0p-53;
}

/// A pair of independent standard normals for draw `counter`.
inline void counter_normal_pair(std::uint64_t seed, std::uint64_t stream, std::uint64_t counter, double& z0,
                                double& z1) {
  // 1 − u ∈ (0, 1] keeps the logarithm finite.
  const double u1 = 1.0 - counter_unit(seed, stream, 2 * counter);
  const double u2 = counter_unit(seed, stream, 2 * counter + 1);
  const double r = std::sqrt(-2.0 * std::log(u1));
  z0 = r * std::cos(2.0 * std::numbers::pi * u2);
  z1 = r * std::sin(2.0 * std::numbers::pi * u2);
}

}  // namespace viabot
