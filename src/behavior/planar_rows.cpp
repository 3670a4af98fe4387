#include "viabot/behavior/planar_rows.hpp"

#include "viabot/core/error.hpp"

namespace viabot {

PlanarRows::PlanarRows(const Polytope& p) {
  VIABOT_ASSERT(p.dim() == 2, "planar rows come from a planar polytope");
  if (p.num_facets() == 0) return;  // the whole plane (col() of an empty matrix is not defined)
  a0_ = p.A().col(0);
  a1_ = p.A().col(1);
  b_ = p.b();
}

}  // namespace viabot
