#include "viabot/models/unicycle.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "parameter_check.hpp"
#include "viabot/core/heading_trig.hpp"

namespace viabot {
namespace {

const Unicycle::Parameters& validated(const Unicycle::Parameters& p) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  // Speeds and turn-rate bounds below the smallest normal double (subnormal)
  // are refused: U's facets could not be computed exactly from them (found by
  // fuzz_automaton_step).
  constexpr double kTiny = std::numeric_limits<double>::min();
  // The input box U's bounds are offsets of its facets, which lie within
  // the coordinate range (kMaxCoordinate); beyond it Polytope refused the
  // box with a message about its rows.
  detail::check_parameter("unicycle", "v_max", p.v_max, kTiny, kMaxCoordinate, true,
                          "a speed in (0, 1e6] [m/s]");
  detail::check_parameter("unicycle", "w_max", p.w_max, 0.0, kInf, false, "a finite turn rate > 0 [rad/s]");
  detail::check_parameter("unicycle", "w_scale", p.w_scale, 0.0, 1.0, true, "in (0, 1]");
  // Both positive, yet their product may underflow to 0 (found by fuzzing).
  detail::check_parameter("unicycle", "w_scale*w_max", p.w_scale * p.w_max, kTiny, kMaxCoordinate, true,
                          "a bound on |omega| in (0, 1e6] [rad/s] (a positive product that did not underflow)");
  detail::check_parameter("unicycle", "align_off", p.align_off, 0.0, std::numbers::pi, false,
                          "an angle in (0, pi) [rad]");
  detail::check_parameter("unicycle", "align_on", p.align_on, 0.0, p.align_off, false,
                          "an angle in (0, align_off) [rad]");
  return p;
}

Unicycle::Parameters with_bounds(double v_max, double w_max, double w_scale) {
  Unicycle::Parameters p;
  p.v_max = v_max;
  p.w_max = w_max;
  p.w_scale = w_scale;
  return p;
}

}  // namespace

Unicycle::Unicycle(const Parameters& params)
    : ArcModel(validated(params).v_max, params.w_scale * params.w_max, 0.0), params_(params) {}

Unicycle::Unicycle(double v_max, double w_max, double w_scale) : Unicycle(with_bounds(v_max, w_max, w_scale)) {}

InputVector Unicycle::stabilizing_input(const StateVector& q, const Vector2& target,
                                        const Vector2& target_velocity, double dt,
                                        StabilizerMemory& memory) const {
  const Vector2 d = desired_velocity(target - position(q), target_velocity, dt);
  if (d.x() == 0.0 && d.y() == 0.0) {
    memory.driving = false;
    return stop_input(q);
  }
  const double theta = heading(q);
  const double bearing = std::atan2(d.y(), d.x());
  const double alpha = wrap_angle(bearing - theta);
  if (!memory.driving && std::abs(alpha) < params_.align_on) memory.driving = true;
  else if (memory.driving && std::abs(alpha) > params_.align_off) memory.driving = false;

  double w = params_.w_max * std::tanh(alpha);
  if (dt > 0.0) w = std::clamp(w, -std::abs(alpha) / dt, std::abs(alpha) / dt);
  // A moving set turns d (a formation slot turns with its leader): follow
  // that turn rate, estimated from the previous sample, or the heading lags
  // d by a constant angle and the robot trails the set forever.
  const bool moving = target_velocity.x() != 0.0 || target_velocity.y() != 0.0;
  if (moving && dt > 0.0 && memory.has_bearing) w += wrap_angle(bearing - memory.bearing) / dt;
  memory.has_bearing = true;
  memory.bearing = bearing;
  const SinCos h = heading_sincos(theta);
  const double v = memory.driving ? d.x() * h.cos + d.y() * h.sin : 0.0;
  return clamp_into_input_set(v, w);
}

double Unicycle::min_reachable_radius(double dt) const {
  return 2.0 * v_max() * dt + scaled_tolerance(1.0);
}

}  // namespace viabot
