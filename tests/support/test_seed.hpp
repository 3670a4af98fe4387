#pragma once
// The seeds of the randomized tests, and a way to draw fresh cases from them.
//
// Every property test seeds its engine through test_seed(base). Unset, or
// with VIABOT_TEST_SEED_OFFSET=0, that is `base` itself: the suite runs the
// cases it was written and checked with, the same on every run and machine.
// With VIABOT_TEST_SEED_OFFSET=K (a whole number), every seed is mixed with
// K, so each test draws other cases of the same kinds, as many as before:
// scripts/soak.sh runs the suite over many offsets to look for the case a
// fixed seed never meets. A failure then reproduces with the same K.
//
// The offset is read once per process; anything but a whole number stops the
// test binary with a message, so that a typo does not silently run the
// default cases.
#include <cstdint>
#include <cstdio>
#include <cstdlib>

namespace viabot::test_support {

namespace detail {
inline std::uint64_t read_seed_offset() {
  const char* text = std::getenv("VIABOT_TEST_SEED_OFFSET");
  if (text == nullptr || *text == '\0') return 0;
  std::uint64_t value = 0;
  for (const char* c = text; *c != '\0'; ++c) {
    const auto digit = static_cast<std::uint64_t>(*c - '0');
    if (*c < '0' || *c > '9' || value > (UINT64_MAX - digit) / 10) {
      std::fprintf(stderr, "VIABOT_TEST_SEED_OFFSET must be a whole number below 2^64 (got '%s')\n", text);
      std::exit(2);
    }
    value = value * 10 + digit;
  }
  if (value != 0) std::fprintf(stderr, "randomized tests: seed offset %llu\n", static_cast<unsigned long long>(value));
  return value;
}
}  // namespace detail

/// The seed a test with seed `base` uses: `base` when no offset is set;
/// otherwise base mixed with the offset (splitmix64's finalizer, so that
/// nearby offsets give unrelated sequences).
inline std::uint64_t test_seed(std::uint64_t base) {
  static const std::uint64_t offset = detail::read_seed_offset();
  if (offset == 0) return base;
  std::uint64_t z = base + offset * 0x9E3779B97F4A7C15ull;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

}  // namespace viabot::test_support
