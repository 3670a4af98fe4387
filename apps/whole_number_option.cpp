#include "whole_number_option.hpp"

#include <algorithm>
#include <charconv>
#include <cstdint>
#include <string>

namespace viabot::cli {
namespace {

bool is_digit(char c) { return c >= '0' && c <= '9'; }

}  // namespace

WholeNumberParse parse_whole_number(std::string_view text, std::int64_t& value) {
  std::size_t i = 0;
  bool negative = false;
  if (i < text.size() && (text[i] == '+' || text[i] == '-')) negative = text[i++] == '-';
  // The mantissa's digits without its point, and how many came before it.
  std::string digits;
  while (i < text.size() && is_digit(text[i])) digits += text[i++];
  const std::size_t before_point = digits.size();
  if (i < text.size() && text[i] == '.') {
    ++i;
    while (i < text.size() && is_digit(text[i])) digits += text[i++];
  }
  if (digits.empty()) return WholeNumberParse::kNotANumber;
  // The exponent, saturated at 100000 in magnitude: beyond that every
  // nonzero mantissa is too large or not whole either way.
  long long exponent = 0;
  if (i < text.size() && (text[i] == 'e' || text[i] == 'E')) {
    ++i;
    bool exponent_negative = false;
    if (i < text.size() && (text[i] == '+' || text[i] == '-')) exponent_negative = text[i++] == '-';
    if (i == text.size() || !is_digit(text[i])) return WholeNumberParse::kNotANumber;
    while (i < text.size() && is_digit(text[i])) {
      if (exponent < 100000) exponent = exponent * 10 + (text[i] - '0');
      ++i;
    }
    if (exponent_negative) exponent = -exponent;
  }
  if (i != text.size()) return WholeNumberParse::kNotANumber;

  // The value is digits × 10^(exponent − digits after the point): whole when
  // every digit from position `point` on is a zero.
  const long long point = static_cast<long long>(before_point) + exponent;
  const std::size_t first_fraction = point <= 0 ? 0 : static_cast<std::size_t>(point);
  for (std::size_t k = first_fraction; k < digits.size(); ++k) {
    if (digits[k] != '0') return WholeNumberParse::kNotWhole;
  }
  // The integer part, without leading zeros (a zero value has none left).
  std::string whole = point <= 0 ? std::string() : digits.substr(0, std::min(digits.size(), first_fraction));
  whole.erase(0, std::min(whole.find_first_not_of('0'), whole.size()));
  if (whole.empty()) {
    value = 0;
    return WholeNumberParse::kWhole;
  }
  const long long zeros = point - static_cast<long long>(std::min(digits.size(), first_fraction));
  // No int64 has more than 19 digits: refused before the zeros are written,
  // so that "1e99999" writes none (from_chars below checks the range).
  if (static_cast<long long>(whole.size()) + zeros > 19) return WholeNumberParse::kBeyondInt64;
  whole.append(static_cast<std::size_t>(zeros), '0');
  if (negative) whole.insert(0, 1, '-');
  const auto [end, error] = std::from_chars(whole.data(), whole.data() + whole.size(), value);
  if (error != std::errc() || end != whole.data() + whole.size()) return WholeNumberParse::kBeyondInt64;
  return WholeNumberParse::kWhole;
}

CLI::Validator whole_number(std::int64_t min, std::int64_t max) {
  std::string allowed = "a whole number, in digits (50000000) or with an exponent (5e7)";
  if (max != INT64_MAX) {
    allowed = "a whole number from " + std::to_string(min) + " to " + std::to_string(max);
  } else if (min != INT64_MIN) {
    allowed = "a whole number at least " + std::to_string(min);
  }
  return CLI::Validator(
      [min, max, allowed](std::string& text) -> std::string {
        std::int64_t value = 0;
        const std::string quoted = "'" + text + "'";
        switch (parse_whole_number(text, value)) {
          case WholeNumberParse::kNotANumber: return quoted + " is not a number; allowed: " + allowed;
          case WholeNumberParse::kNotWhole: return quoted + " is not a whole number; allowed: " + allowed;
          case WholeNumberParse::kBeyondInt64:
            return quoted + " is too large for a whole-number option (at most " + std::to_string(INT64_MAX) +
                   " in magnitude); allowed: " + allowed;
          case WholeNumberParse::kWhole: break;
        }
        if (value < min || value > max) return quoted + " is out of range; allowed: " + allowed;
        text = std::to_string(value);
        return "";
      },
      "");
}

}  // namespace viabot::cli
