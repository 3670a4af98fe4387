// The smallest use of an installed viabot: the paper's viable set of Fig. 4,
// a regular 15-gon of radius 0.3 m about the origin, and a containment check.
// Exit status 0 when the installed library behaves, 1 otherwise.
#include <cstdio>

#include "viabot/geometry/polytope.hpp"

int main() {
  const viabot::Polytope polygon = viabot::Polytope::regular_polygon(15, 0.3);
  const viabot::Vector2 origin = viabot::Vector2::Zero();
  const viabot::Vector2 outside(0.5, 0.0);
  const double tol = viabot::scaled_tolerance(polygon.scale());
  const bool ok = polygon.num_facets() == 15 && polygon.contains(origin, tol) &&
                  !polygon.contains(outside, tol);
  std::printf("viabot consumer: %d facets, origin inside: %s, (0.5, 0) outside: %s -> %s\n",
              polygon.num_facets(), polygon.contains(origin, tol) ? "yes" : "no",
              polygon.contains(outside, tol) ? "no" : "yes", ok ? "ok" : "FAILED");
  return ok ? 0 : 1;
}
