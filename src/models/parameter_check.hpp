#pragma once
// Validation of model parameters: one message format for every model,
//   "<model>: parameter <name> = <value> is not allowed; it must be <allowed>".
#include <cmath>
#include <cstdio>
#include <string>
#include <string_view>

#include "viabot/core/error.hpp"

namespace viabot::detail {

[[noreturn]] inline void throw_parameter_error(std::string_view model, std::string_view name, double value,
                                               std::string_view allowed) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", value);
  throw ModelError(std::string(model) + ": parameter " + std::string(name) + " = " + buf +
                   " is not allowed; it must be " + std::string(allowed));
}

/// lo < value < hi (open) or, with hi_closed, lo < value ≤ hi; always finite.
inline void check_parameter(std::string_view model, std::string_view name, double value, double lo,
                            double hi, bool hi_closed, std::string_view allowed) {
  const bool ok = std::isfinite(value) && value > lo && (hi_closed ? value <= hi : value < hi);
  if (!ok) throw_parameter_error(model, name, value, allowed);
}

}  // namespace viabot::detail
