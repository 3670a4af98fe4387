// numpy conversions, the callback-error carrier, and the exception types.
#include <sstream>
#include <string_view>

#include "common.hpp"
#include "viabot/core/error.hpp"
#include "viabot/io/output_error.hpp"
#include "viabot/io/scenario.hpp"

namespace viabot::python {

std::string shape_of(const py::array& a) {
  std::ostringstream out;
  out << "(";
  for (py::ssize_t i = 0; i < a.ndim(); ++i) {
    if (i) out << ", ";
    out << a.shape(i);
  }
  if (a.ndim() == 1) out << ",";
  out << ")";
  return out.str();
}

namespace {

template <class V>
V to_vec(const Array& a, const char* what, int n, int max_size) {
  const bool ok_rank = a.ndim() == 1;
  const py::ssize_t size = ok_rank ? a.shape(0) : -1;
  const bool ok_size = ok_rank && (n >= 0 ? size == n : size >= 1 && size <= max_size);
  if (!ok_size) {
    std::ostringstream msg;
    msg << what << " must be a 1-D array of ";
    if (n >= 0) msg << n; else msg << "1 to " << max_size;
    msg << " numbers, got shape " << shape_of(a);
    throw InputError(msg.str());
  }
  V v(static_cast<Eigen::Index>(size));
  const double* d = a.data();
  for (py::ssize_t i = 0; i < size; ++i) v[i] = d[i];
  return v;
}

}  // namespace

Vector to_vector(const Array& a, const char* what, int n) { return to_vec<Vector>(a, what, n, 1 << 20); }
StateVector to_state(const Array& a, const char* what, int n) {
  return to_vec<StateVector>(a, what, n, kMaxStateSize);
}
InputVector to_input(const Array& a, const char* what, int n) {
  return to_vec<InputVector>(a, what, n, kMaxInputSize);
}
Vector2 to_vector2(const Array& a, const char* what) {
  const Vector v = to_vec<Vector>(a, what, 2, 2);
  return {v[0], v[1]};
}

Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> to_matrix(const Array& a, const char* what,
                                                                                  int cols) {
  // An empty list is a (0, cols) matrix.
  if (a.ndim() == 1 && a.shape(0) == 0 && cols >= 0) {
    return Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>(0, cols);
  }
  if (a.ndim() != 2 || (cols >= 0 && a.shape(1) != cols)) {
    std::ostringstream msg;
    msg << what << " must be a 2-D array with ";
    if (cols >= 0) msg << cols; else msg << "any number of";
    msg << " columns, got shape " << shape_of(a);
    throw InputError(msg.str());
  }
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> m(a.shape(0), a.shape(1));
  std::copy(a.data(), a.data() + a.size(), m.data());
  return m;
}

py::array_t<double> to_array(const Eigen::VectorXd& v) {
  py::array_t<double> out(v.size());
  std::copy(v.data(), v.data() + v.size(), out.mutable_data());
  return out;
}

py::array_t<double> to_array_2d(const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>& m) {
  py::array_t<double> out({m.rows(), m.cols()});
  auto r = out.mutable_unchecked<2>();
  for (Eigen::Index i = 0; i < m.rows(); ++i)
    for (Eigen::Index j = 0; j < m.cols(); ++j) r(i, j) = m(i, j);
  return out;
}

std::string describe_value(py::handle value) {
  constexpr std::size_t kMaxRepr = 60;
  std::string repr = py::repr(value);
  if (repr.size() > kMaxRepr) repr = repr.substr(0, kMaxRepr) + "...";
  return std::string(py::str(py::type::handle_of(value).attr("__name__"))) + " " + repr;
}

std::string nul_in_path(const std::string& path, const char* what) {
  const std::size_t nul = path.find('\0');
  if (nul == std::string::npos) return {};
  return std::string(what) + " contains a NUL character (at index " + std::to_string(nul) +
         "); a file or folder name cannot contain one";
}

const std::string& path_argument(const std::string& path, const char* what) {
  if (std::string refusal = nul_in_path(path, what); !refusal.empty()) throw InputError(refusal);
  return path;
}

void throw_callback_error(const std::string& who) {
  std::exception_ptr original = std::current_exception();
  std::string what = who + " raised an exception";
  try {
    std::rethrow_exception(original);
  } catch (const std::exception& e) {
    what = who + " raised: " + e.what();  // error_already_set::what() needs the GIL, held here
  } catch (...) {
    // Not a std::exception: the generic text above.
  }
  throw CallbackError(std::move(original), std::move(what));
}

// ---------------------------------------------------------------- errors ---

namespace {

PyObject* new_exception(py::module_& m, const char* name, const char* doc, PyObject* bases) {
  const std::string full = std::string("viabot.") + name;
  PyObject* type = PyErr_NewExceptionWithDoc(full.c_str(), doc, bases, nullptr);
  if (!type) throw py::error_already_set();
  m.add_object(name, py::handle(type));  // steals nothing: add_object increfs
  return type;                           // the module keeps it alive; we keep our reference forever
}

PyObject* tuple_of(std::initializer_list<PyObject*> types) {
  PyObject* t = PyTuple_New(static_cast<Py_ssize_t>(types.size()));
  Py_ssize_t i = 0;
  for (PyObject* type : types) {
    Py_INCREF(type);
    PyTuple_SET_ITEM(t, i++, type);
  }
  return t;
}

PyObject* error_type = nullptr;
PyObject* input_error_type = nullptr;
PyObject* geometry_error_type = nullptr;
PyObject* model_error_type = nullptr;
PyObject* behavior_error_type = nullptr;
PyObject* scenario_error_type = nullptr;
PyObject* output_error_type = nullptr;
PyObject* io_failure_type = nullptr;
PyObject* non_finite_error_type = nullptr;

// Text for Python, with its length: a NUL inside (YAML's "\0" in a value a
// message quotes) is kept, where PyErr_SetString would stop at it, and
// bytes that are not UTF-8 become U+FFFD instead of a UnicodeDecodeError.
py::str python_text(std::string_view text) {
  PyObject* s = PyUnicode_DecodeUTF8(text.data(), static_cast<Py_ssize_t>(text.size()), "replace");
  if (!s) throw py::error_already_set();
  return py::reinterpret_steal<py::str>(s);
}

// For what(), which has no length: a NUL in the message of a viabot::Error
// other than ScenarioError still ends it here (the class keeps no
// std::string to read the length from).
void raise_error(PyObject* type, std::string_view text) { PyErr_SetObject(type, python_text(text).ptr()); }

// what() is a C string; ScenarioError keeps its parts as std::strings, from
// which the whole text is built again (what() is "FILE:LINE:COLUMN: message").
void raise_scenario_error(const io::ScenarioError& e) {
  py::object inst = py::reinterpret_borrow<py::object>(scenario_error_type)(
      python_text(e.where().to_string() + ": " + e.message()));
  inst.attr("file") = python_text(e.file());
  inst.attr("line") = e.line();
  inst.attr("column") = e.column();
  inst.attr("message") = python_text(e.message());
  PyErr_SetObject(scenario_error_type, inst.ptr());
}

}  // namespace

void bind_errors(py::module_& m) {
  error_type = new_exception(m, "Error",
                             "Base of every exception viabot raises on purpose (C++ viabot::Error).",
                             PyExc_RuntimeError);
  input_error_type = new_exception(
      m, "InputError",
      "The input (arguments, a scenario, a set) is invalid (C++ viabot::InputError; the viabot program's exit "
      "status 2). The message names the object, the bad value and what is allowed.",
      tuple_of({error_type, PyExc_ValueError}));
  geometry_error_type = new_exception(
      m, "GeometryError",
      "Degenerate or invalid geometry: zero normal, non-finite value, infeasible system where a non-empty set is "
      "required, collinear hull points (C++ viabot::GeometryError).",
      input_error_type);
  model_error_type = new_exception(m, "ModelError",
                                   "A robot model was given parameters outside its domain (C++ viabot::ModelError).",
                                   input_error_type);
  behavior_error_type = new_exception(
      m, "BehaviorError",
      "A behavior or a composition is invalid: empty intersection, empty window, a set too thin to be reached "
      "(C++ viabot::BehaviorError).",
      input_error_type);
  scenario_error_type = new_exception(
      m, "ScenarioError",
      "A scenario (or a file it references) is invalid (C++ viabot::io::ScenarioError). str(e) is "
      "'FILE:LINE:COLUMN: message'; the attributes file, line, column (1-based, 0 = unknown) and message (the "
      "part after the location) give the pieces.",
      input_error_type);
  output_error_type = new_exception(
      m, "OutputError",
      "An output folder or file name was refused: a non-empty folder viabot did not make, a name that would leave "
      "the folder, a malformed output file (C++ viabot::OutputError).",
      input_error_type);
  io_failure_type = new_exception(
      m, "IoFailure",
      "The system failed: a folder cannot be created or written, the disk is full (C++ viabot::IoFailure).",
      error_type);
  non_finite_error_type = new_exception(
      m, "NonFiniteValueError", "A record held a NaN or an infinity (C++ viabot::NonFiniteValueError).",
      error_type);

  // viabot's exceptions become the types above. A callback's exception
  // arrives as a CallbackError and is replaced by the one it carries; what
  // is not viabot's own (a Python exception, std::bad_alloc) leaves this
  // translator and reaches pybind11's, which raises a Python exception as it
  // was raised, with its traceback.
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const CallbackError& e) {
      p = e.original();
    } catch (...) {
      // Not a callback's: p as it is.
    }
    try {
      if (p) std::rethrow_exception(p);
    } catch (const io::ScenarioError& e) {
      raise_scenario_error(e);
    } catch (const GeometryError& e) {
      raise_error(geometry_error_type, e.what());
    } catch (const ModelError& e) {
      raise_error(model_error_type, e.what());
    } catch (const BehaviorError& e) {
      raise_error(behavior_error_type, e.what());
    } catch (const OutputError& e) {
      raise_error(output_error_type, e.what());
    } catch (const InputError& e) {
      raise_error(input_error_type, e.what());
    } catch (const IoFailure& e) {
      raise_error(io_failure_type, e.what());
    } catch (const NonFiniteValueError& e) {
      raise_error(non_finite_error_type, e.what());
    } catch (const Error& e) {
      raise_error(error_type, e.what());
    }
  });
}

}  // namespace viabot::python
