#pragma once
// Numbers in messages. format_value() is short and readable ("0.01", "-1",
// "1e+06", "nan", "inf"): for event details and most errors. format_exact()
// reads back as the same double: for a value refused against a limit, which
// must not print as the limit itself ("1000000.5 exceeds 1e+06", not
// "1e+06 exceeds 1e+06"). Both are std::to_chars' forms, so a locale the
// embedding program set does not change them.
#include <charconv>
#include <string>

namespace viabot {

/// 6 significant digits, as printf's "%.6g".
inline std::string format_value(double v) {
  char buffer[32];
  const char* end = std::to_chars(buffer, buffer + sizeof buffer, v, std::chars_format::general, 6).ptr;
  return std::string(buffer, static_cast<std::size_t>(end - buffer));
}

/// format_value(v) when that reads back as v, else the shortest form that
/// does ("0.30000000000000004").
inline std::string format_exact(double v) {
  char buffer[32];
  char* end = std::to_chars(buffer, buffer + sizeof buffer, v, std::chars_format::general, 6).ptr;
  double back = 0.0;
  std::from_chars(buffer, end, back);
  if (back != v && v == v) end = std::to_chars(buffer, buffer + sizeof buffer, v).ptr;
  return std::string(buffer, static_cast<std::size_t>(end - buffer));
}

/// "(x0, x1, …)": the n coordinates at v, each as format_exact() writes it
/// (points appear in refusals: a start or a state the caller must be able
/// to find in their own numbers).
inline std::string format_point(const double* v, long n) {
  std::string text = "(";
  for (long k = 0; k < n; ++k) text += (k == 0 ? "" : ", ") + format_exact(v[k]);
  return text + ")";
}

}  // namespace viabot
