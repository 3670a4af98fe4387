#pragma once
// Shared helpers of the Python bindings: numpy <-> Eigen conversions that
// check shapes and name the argument in their message, and the hand-off of
// Python exceptions raised inside C++ callbacks.
//
// Callbacks (a Python profile, a Python combiner g) run inside viabot's
// per-step path, which must not throw (velocity_profile.hpp). A Python
// exception there is therefore caught by the callback, remembered for this
// thread, and the callback returns zeros; every binding that may run a
// callback calls rethrow_pending_callback_error() when the C++ call
// returns, and the bulk loops stop at the first pending error. The Python
// caller sees the original exception.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <exception>
#include <string>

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

/// Remembers the exception being handled (call from a catch block).
void remember_callback_error();
bool has_pending_callback_error();
/// Throws the remembered exception, if any, and forgets it.
void rethrow_pending_callback_error();

// Binding entry points, one per source file.
void bind_errors(py::module_& m);
void bind_geometry(py::module_& m);
void bind_models(py::module_& m);
void bind_behavior(py::module_& m);
void bind_sim(py::module_& m);
void bind_testing(py::module_& m);

}  // namespace viabot::python
