#include "viabot/models/car_like.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "parameter_check.hpp"
#include "viabot/core/heading_trig.hpp"

namespace viabot {
namespace {

const CarLike::Parameters& validated(const CarLike::Parameters& p) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  // Subnormal speeds and turn-rate bounds are refused, as for the unicycle.
  constexpr double kTiny = std::numeric_limits<double>::min();
  // U's bounds lie within the coordinate range, as the unicycle's.
  detail::check_parameter("car", "v_max", p.v_max, kTiny, kMaxCoordinate, true, "a speed in (0, 1e6] [m/s]");
  detail::check_parameter("car", "r_min", p.r_min, 0.0, kInf, false, "a finite turning radius > 0 [m]");
  // The turn-rate bound v_max / r_min may overflow or underflow.
  detail::check_parameter("car", "v_max/r_min", p.v_max / p.r_min, kTiny, kMaxCoordinate, true,
                          "a bound on |omega| in (0, 1e6] [rad/s] (a quotient that did not over- or underflow)");
  return p;
}

}  // namespace

CarLike::CarLike(const Parameters& params)
    : ArcModel(validated(params).v_max, params.v_max / params.r_min, params.r_min), params_(params) {}

CarLike::CarLike(double v_max, double r_min) : CarLike(Parameters{v_max, r_min}) {}

InputVector CarLike::stabilizing_input(const StateVector& q, const Vector2& target,
                                       const Vector2& target_velocity, double dt,
                                       StabilizerMemory& /*memory*/) const {
  const Vector2 rho = target - position(q);
  const double dist = rho.norm();
  const Vector2 d = desired_velocity(rho, target_velocity, dt);
  const double speed = std::min(v_max(), d.norm());
  if (dist == 0.0 || speed == 0.0) return stop_input(q);
  const double theta = heading(q);
  const SinCos h = heading_sincos(theta);
  const double c = h.cos, s = h.sin;
  const double r = params_.r_min;
  // Target in the robot frame; the turning circle on its side is centred at (0, ±r).
  const double fwd = c * rho.x() + s * rho.y();
  const double left = -s * rho.x() + c * rho.y();
  const double side = left >= 0.0 ? 1.0 : -1.0;
  const double lat = left - side * r;
  const bool inside = fwd * fwd + lat * lat < r * r;
  if (inside) return clamp_into_input_set(v_max(), 0.0);
  if (fwd < 0.0) return clamp_into_input_set(v_max(), side * omega_bound());
  const double kappa = 2.0 * left / (dist * dist);  // 2 sin α / ‖ρ‖
  return clamp_into_input_set(speed, speed * kappa);
}

double CarLike::min_reachable_radius(double dt) const {
  return 2.0 * v_max() * dt + scaled_tolerance(1.0);
}

}  // namespace viabot
