// The compiled part of the Python package `viabot` (viabot._viabot).
#include "common.hpp"

PYBIND11_MODULE(_viabot, m) {
  m.doc() =
      "viabot: mobile-robot behaviors as hybrid automata (viable sets, velocity profiles, composition, "
      "sampled-data viability). The compiled bindings; import the package `viabot`.";
  namespace vp = viabot::python;
  vp::bind_errors(m);
  vp::bind_geometry(m);
  vp::bind_models(m);
  vp::bind_behavior(m);
  vp::bind_sim(m);
  vp::bind_testing(m);
}
