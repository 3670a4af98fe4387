// Fuzz target: the output files' hand-written number and record encoders,
// each against an independent reference.
//
// Properties:
//  - write_seventeen_digits(x) (trajectory.csv's %.17g) is, byte for byte,
//    std::to_chars(x, chars_format::general, 17), and append_double() writes
//    the same; the text reads back (std::from_chars) to x, bit for bit.
//    Every finite bit pattern is reachable, the exact-product path
//    (1e-39 ≤ |x| < 1e17) and the fallback alike.
//  - append_json(s) (sets.json's record, written without a JSON tree) is
//    to_json(s).dump(), byte for byte, for records whose names are taken
//    from the input (quotes, backslashes, control characters, any byte) and
//    whose numbers are any finite doubles; a name that is not UTF-8 is
//    refused by both, with the library's type_error.
//  - is_finite(s) is false exactly when some number of s is not finite, and
//    check_finite() then throws.
// Any violation aborts (a finding).
#include <bit>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <string>
#include <system_error>

#include "fuzz_raw.hpp"
#include "output_format.hpp"
#include "seventeen_digits.hpp"
#include "viabot/io/output_error.hpp"

namespace {

using viabot::SetSnapshot;
namespace output_format = viabot::output_format;

[[noreturn]] void finding(const char* what, double x, const std::string& got = {}, const std::string& want = {}) {
  std::fprintf(stderr, "fuzz_output_numbers: %s (%.17g)\n  got:  %s\n  want: %s\n", what, x, got.c_str(),
               want.c_str());
  std::abort();
}

void check_number(double x) {
  if (!std::isfinite(x)) return;
  char mine[output_format::kSeventeenDigitsBuffer];
  char* const end = output_format::write_seventeen_digits(mine, x);
  const std::string got(mine, end);
  char reference[64];
  const auto r = std::to_chars(reference, reference + sizeof reference, x, std::chars_format::general, 17);
  if (r.ec != std::errc()) finding("std::to_chars failed", x);
  const std::string want(reference, r.ptr);
  if (got != want) finding("write_seventeen_digits differs from to_chars(general, 17)", x, got, want);
  std::string appended = "|";
  output_format::append_double(appended, x);
  if (appended != "|" + want) finding("append_double differs from to_chars(general, 17)", x, appended, want);
  double back = 0.0;
  const auto parsed = std::from_chars(got.data(), got.data() + got.size(), back);
  if (parsed.ec != std::errc() || parsed.ptr != got.data() + got.size() || std::memcmp(&back, &x, sizeof x) != 0) {
    finding("17 digits do not read back to the same double", x, got);
  }
}

// A name of up to 12 bytes from the input: every byte value is reachable,
// though a third of the names are kept to plain letters, the common case.
std::string name(viabot::fuzz::RawInput& in) {
  const int length = in.integer(0, 12);
  const bool plain = in.integer(0, 2) == 0;
  std::string s;
  for (int k = 0; k < length; ++k) {
    const int b = in.byte();
    s.push_back(plain ? static_cast<char>('a' + b % 26) : static_cast<char>(b));
  }
  return s;
}

double number(viabot::fuzz::RawInput& in) {
  switch (in.integer(0, 4)) {
    case 0:
      return in.real();  // any bit pattern, non-finite ones included
    case 1:
      return in.in_range(-1e6, 1e6);  // coordinates
    case 2:
      return static_cast<double>(in.integer(-300, 300));  // integral values
    case 3: {  // every scale
      const double mantissa = in.in_range(1.0, 2.0);
      return std::ldexp(mantissa, in.integer(-1074, 1023));
    }
    default: {
      // An odd integer over a power of two: a decimal expansion that ends
      // in 5, often just past the 17th digit, where the rounding is a tie.
      const std::uint64_t bits = std::bit_cast<std::uint64_t>(in.real());
      const double odd = static_cast<double>((bits >> (11 + in.integer(0, 40))) | 1u);  // at most 53 bits
      return std::ldexp(odd, -in.integer(1, 60));
    }
  }
}

void check_record(viabot::fuzz::RawInput& in) {
  SetSnapshot s;
  s.robot = name(in);
  s.behavior = name(in);
  s.role = in.integer(0, 1) == 0 ? viabot::SetRole::kSoft : viabot::SetRole::kHard;
  s.t = number(in);
  const int vertices = in.integer(0, 6);
  for (int k = 0; k < vertices; ++k) {
    const double x = number(in);
    s.vertices.emplace_back(x, number(in));
  }
  s.unbounded = in.integer(0, 1) == 1;
  s.clip = {number(in), number(in), number(in), number(in)};

  bool finite = std::isfinite(s.t) && std::isfinite(s.clip.x_min) && std::isfinite(s.clip.y_min) &&
                std::isfinite(s.clip.x_max) && std::isfinite(s.clip.y_max);
  for (const auto& v : s.vertices) finite = finite && std::isfinite(v.x()) && std::isfinite(v.y());
  if (output_format::is_finite(s) != finite) finding("is_finite() is wrong", s.t);
  if (!finite) {
    try {
      output_format::check_finite(s, "sets.json: set 0");
    } catch (const viabot::NonFiniteValueError&) {
      return;
    }
    finding("check_finite() let a non-finite number through", s.t);
  }

  std::string want;
  bool want_refused = false;
  try {
    want = output_format::to_json(s).dump();
  } catch (const nlohmann::json::type_error&) {
    want_refused = true;
  }
  std::string got = "prefix";
  bool got_refused = false;
  try {
    output_format::append_json(got, s);
  } catch (const nlohmann::json::type_error&) {
    got_refused = true;
  }
  if (got_refused != want_refused) {
    finding("append_json() and dump() disagree on refusing a name", s.t, s.robot, s.behavior);
  }
  if (!want_refused && got != "prefix" + want) finding("append_json() differs from dump()", s.t, got, want);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  viabot::fuzz::RawInput in(data, size);
  // The first byte chooses: numbers alone (most of the input, eight bytes
  // each), or one record.
  if (in.integer(0, 3) != 0) {
    const std::size_t count = size / 8;
    for (std::size_t k = 0; k < count; ++k) check_number(in.integer(0, 1) == 0 ? in.real() : number(in));
  } else {
    check_record(in);
  }
  return 0;
}
