#pragma once
// Python callables inside C++ std::function objects.
//
// The std::function may be copied, moved and destroyed by C++ code that runs
// with the GIL released (a bulk run), so the Python object is held through
// a shared_ptr: copies touch only the C++ reference count, and the last
// owner takes the GIL to drop the Python reference. Calls take the GIL.
#include <memory>

#include "common.hpp"

namespace viabot::python {

class PyCallable {
 public:
  explicit PyCallable(py::object f)
      : f_(new py::object(std::move(f)), [](py::object* p) {
          if (!Py_IsInitialized()) {  // interpreter gone: nothing left to release
            p->release();
            delete p;
            return;
          }
          py::gil_scoped_acquire gil;
          delete p;
        }) {}
  /// Call with the GIL held.
  const py::object& get() const { return *f_; }

 private:
  std::shared_ptr<py::object> f_;
};

}  // namespace viabot::python
