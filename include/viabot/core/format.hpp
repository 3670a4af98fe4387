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

}  // namespace viabot
