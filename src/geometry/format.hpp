#pragma once
// Number formatting for geometry messages and to_string(): short (%g) so that
// messages stay readable; NaN and Inf print as "nan" and "inf".
#include <cstdio>
#include <string>

namespace viabot::detail {

inline std::string fmt(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

/// "(x0, x1, …)" of the n coordinates at v.
inline std::string fmt_point(const double* v, long n) {
  std::string text = "(";
  for (long k = 0; k < n; ++k) text += (k == 0 ? "" : ", ") + fmt(v[k]);
  return text + ")";
}

}  // namespace viabot::detail
