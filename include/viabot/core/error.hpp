#pragma once
// viabot's three tiers of checks (after Drake):
//  1. Bad input from a user or a caller throws a typed exception derived from
//     viabot::Error. The message names the object (a set, a behavior, a file
//     and line), the bad value and what is allowed. The `viabot` program maps
//     InputError to exit status 2.
//  2. An outcome that can happen in normal use (an infeasible composition at
//     run time, a stuck robot) is a status the caller must look at; it never
//     throws.
//  3. A broken internal invariant is a bug: VIABOT_ASSERT aborts with a message.
#include <cstdio>
#include <cstdlib>
#include <stdexcept>
#include <string>

namespace viabot {

/// Base of every exception viabot throws on purpose.
class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// The input (arguments, a scenario, a set) is invalid. Exit status 2.
class InputError : public Error {
 public:
  using Error::Error;
};

/// Degenerate or invalid geometry: zero normal, non-finite value, infeasible
/// system where a non-empty set is required, collinear hull points.
class GeometryError : public InputError {
 public:
  using InputError::InputError;
};

/// A robot model was given parameters outside its domain.
class ModelError : public InputError {
 public:
  using InputError::InputError;
};

/// A behavior or a composition is invalid (empty intersection, empty window,
/// a set too thin to be reached).
class BehaviorError : public InputError {
 public:
  using InputError::InputError;
};

namespace detail {
[[noreturn]] inline void assertion_failed(const char* expr, const char* file, int line,
                                          const char* why) noexcept {
  std::fprintf(stderr, "viabot: internal error (a bug, please report): %s:%d: %s: %s\n", file,
               line, expr, why);
  std::abort();
}
}  // namespace detail
}  // namespace viabot

/// Checks an internal invariant in every build type. Failing it is a bug.
#define VIABOT_ASSERT(expr, why) \
  ((expr) ? static_cast<void>(0) : ::viabot::detail::assertion_failed(#expr, __FILE__, __LINE__, why))
