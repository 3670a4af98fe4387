#pragma once
// The three ways writing or reading a run's output folder can fail, and the
// exit status the `viabot` program gives each:
//
//   OutputError         : InputError  → 2   the user's choice is refused: a
//                       non-empty folder viabot did not make, a file name that
//                       would leave the folder, a malformed output file read
//                       back (the message names the file and the line).
//   IoFailure           : Error       → 1   the system failed: the folder
//                       cannot be created or written, the disk is full, a
//                       rename failed. The message names the path and the
//                       system's reason (strerror).
//   NonFiniteValueError : Error       → 1   a record held a NaN or an
//                       infinity. Nothing is written in its place: a file
//                       never holds garbage that looks like numbers.
#include "viabot/core/error.hpp"

namespace viabot {

class OutputError : public InputError {
 public:
  using InputError::InputError;
};

class IoFailure : public Error {
 public:
  using Error::Error;
};

class NonFiniteValueError : public Error {
 public:
  using Error::Error;
};

}  // namespace viabot
