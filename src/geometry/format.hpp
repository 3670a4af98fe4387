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

}  // namespace viabot::detail
