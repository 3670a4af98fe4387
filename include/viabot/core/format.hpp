#pragma once
// Numbers in messages: shortest readable form ("0.01", "-1", "nan", "inf"),
// so that error texts read well and tests can match them.
#include <cstdio>
#include <string>

namespace viabot {

inline std::string format_value(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.6g", v);
  return buffer;
}

/// "(x0, x1, …)": the n coordinates at v, each as format_value() writes it.
inline std::string format_point(const double* v, long n) {
  std::string text = "(";
  for (long k = 0; k < n; ++k) text += (k == 0 ? "" : ", ") + format_value(v[k]);
  return text + ")";
}

}  // namespace viabot
