#pragma once
// Shared helpers of the Python bindings: numpy <-> Eigen conversions that
// check shapes and name the argument in their message, and the way Python
// exceptions raised inside C++ callbacks get out.
//
// Callbacks (a Python profile, a Python combiner g) run inside viabot's
// per-step path. An exception raised in one (or a bad value it returned)
// leaves the callback as a CallbackError that carries the original: the C++
// code it passes through unwinds as for an error of its own
// (BehaviorAutomaton::step() puts its state back, so the step can be
// retried; a bulk loop stops at it; Simulation::run's worker threads hand
// it to the calling thread), and the exception translator (bind_errors)
// raises the original in Python, with its type, message and traceback.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <exception>
#include <string>

#include "viabot/core/error.hpp"
#include "viabot/core/numeric.hpp"

namespace viabot::python {

namespace py = pybind11;

using Array = py::array_t<double, py::array::c_style | py::array::forcecast>;

/// A 1-D array of `n` numbers (n < 0: any length ≤ max_size) as an Eigen
/// vector. Throws InputError "<what> must be ... numbers, got shape (...)".
Vector to_vector(const Array& a, const char* what, int n = -1);
StateVector to_state(const Array& a, const char* what, int n = -1);
InputVector to_input(const Array& a, const char* what, int n = -1);
Vector2 to_vector2(const Array& a, const char* what);
/// A 2-D array with `cols` columns (cols < 0: any) as a row-major matrix.
Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> to_matrix(const Array& a, const char* what,
                                                                                  int cols = -1);
std::string shape_of(const py::array& a);

/// "str 'ab'", "tuple (1, 2, 3)": a value's type and repr (cut after 60
/// characters), for the "(got ...)" of a message.
std::string describe_value(py::handle value);

/// `value` converted to T as pybind11 converts arguments; InputError
/// "<what> must be <allowed> (got <describe_value>)" when it cannot be,
/// instead of pybind11's "Unable to cast Python instance to C++ type",
/// which names neither. Not for pybind11 object types (py::array_t...),
/// whose cast() raises the Python error of their constructor instead.
template <class T>
T cast_argument(py::handle value, const std::string& what, const char* allowed) {
  try {
    return value.cast<T>();
  } catch (const py::cast_error&) {
    throw InputError(what + " must be " + allowed + " (got " + describe_value(value) + ")");
  } catch (const py::reference_cast_error&) {  // None for a class (not a cast_error)
    throw InputError(what + " must be " + allowed + " (got " + describe_value(value) + ")");
  }
}

/// The message for a file or folder name `what` = `path` that holds a NUL
/// character, or "" if it holds none. The C++ side (the file system) reads
/// a path as a C string and would use the part before the NUL, so the
/// bindings refuse such names, each with the exception its function raises
/// for a name it cannot use.
std::string nul_in_path(const std::string& path, const char* what);
/// `path` itself; InputError (nul_in_path) if it holds a NUL character.
const std::string& path_argument(const std::string& path, const char* what);

/// Copies into new numpy arrays.
py::array_t<double> to_array(const Eigen::VectorXd& v);
py::array_t<double> to_array_2d(const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>& m);
template <int Max>
py::array_t<double> to_array(const Eigen::Matrix<double, Eigen::Dynamic, 1, Eigen::ColMajor, Max, 1>& v) {
  py::array_t<double> out(v.size());
  for (Eigen::Index i = 0; i < v.size(); ++i) out.mutable_at(i) = v[i];
  return out;
}
inline py::array_t<double> to_array(const Vector2& v) {
  py::array_t<double> out(2);
  out.mutable_at(0) = v.x();
  out.mutable_at(1) = v.y();
  return out;
}

/// __eq__ of a bound class T: the C++ == for another T; NotImplemented for
/// anything else, so that Python falls back to identity (== False, != True,
/// `x in [None, x]` works) instead of raising TypeError. pybind11 sets
/// __hash__ to None next to a __eq__ (the classes that use it are not
/// hashable).
template <class T>
py::object equal_or_not_implemented(const T& a, const py::object& b) {
  if (!py::isinstance<T>(b)) return py::reinterpret_borrow<py::object>(Py_NotImplemented);
  return py::bool_(a == b.cast<const T&>());
}

/// The exception a Python callback raised (a py::error_already_set), or the
/// InputError for a bad value it returned, on its way out through C++ code.
/// Not a viabot::Error: no layer of viabot mistakes it for one of its own
/// and handles it. The exception translator raises original() in Python.
/// It may be destroyed on any thread, with or without the GIL:
/// py::error_already_set's destructor takes the GIL itself (pybind11 2.10).
class CallbackError : public std::exception {
 public:
  CallbackError(std::exception_ptr original, std::string what)
      : original_(std::move(original)), what_(std::move(what)) {}
  const std::exception_ptr& original() const noexcept { return original_; }
  /// "<who> raised: <the original's message>", for C++ readers; built when
  /// thrown, with the GIL held, so that reading it needs no GIL.
  const char* what() const noexcept override { return what_.c_str(); }

 private:
  std::exception_ptr original_;
  std::string what_;
};

/// Throws a CallbackError carrying the exception being handled. Call it
/// from a catch block, with the GIL held; `who` names the callback
/// ("velocity profile 'f'").
[[noreturn]] void throw_callback_error(const std::string& who);

// Binding entry points, one per source file.
void bind_errors(py::module_& m);
void bind_geometry(py::module_& m);
void bind_models(py::module_& m);
void bind_behavior(py::module_& m);
void bind_sim(py::module_& m);
void bind_testing(py::module_& m);

}  // namespace viabot::python
