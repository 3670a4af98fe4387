#include "viabot/sim/intercept_task.hpp"

#include <cmath>
#include <numbers>

#include "viabot/core/counter_rng.hpp"
#include "viabot/core/error.hpp"
#include "viabot/core/format.hpp"

namespace viabot {
namespace {

Vector2 sensed(const IntruderPath& path, const SensingModel& sensing, std::uint64_t seed, int intruder,
               std::int64_t k) {
  const double t = static_cast<double>(k) * sensing.period;
  Vector2 e = path.position(t);
  if (sensing.noise > 0.0) {
    double z0, z1;
    counter_normal_pair(seed, 0x1A7B0000ull + static_cast<std::uint64_t>(intruder), static_cast<std::uint64_t>(k),
                        z0, z1);
    e += sensing.noise * Vector2(z0, z1);
  }
  return e;
}

}  // namespace

SensedIntruder estimate_intruder(const IntruderPath& path, const SensingModel& sensing, std::uint64_t seed,
                                   int intruder, double t) {
  // The latest sensing instant at or before t (a relative 1e-9 guards
  // against t = k·period landing just below k by rounding).
  const auto k = static_cast<std::int64_t>(std::floor(t / sensing.period + 1e-9));
  SensedIntruder out;
  out.position = sensed(path, sensing, seed, intruder, k);
  out.sensed_at = static_cast<double>(k) * sensing.period;
  const std::int64_t back = std::min<std::int64_t>(k, sensing.window);
  if (back > 0) {
    out.velocity = (out.position - sensed(path, sensing, seed, intruder, k - back)) /
                   (static_cast<double>(back) * sensing.period);
  }
  return out;
}

InterceptTask::InterceptTask(int intruder, Vector2 slot, double radius, int facets, SensingModel sensing,
                             double heading_gain)
    : intruder_(intruder), slot_(slot), radius_(radius), facets_(facets), sensing_(sensing),
      heading_gain_(heading_gain) {
  if (!(radius > 0) || !std::isfinite(radius)) {
    throw InputError("intercept: radius must be a finite number > 0 m (got " + format_value(radius) + ")");
  }
  if (facets < 3) throw InputError("intercept: facets must be >= 3 (got " + std::to_string(facets) + ")");
  if (!slot.allFinite()) throw InputError("intercept: the slot offset must be finite");
  if (!(heading_gain >= 0) || !std::isfinite(heading_gain)) {
    throw InputError("intercept: heading_gain must be a finite number >= 0 1/s (got " + format_value(heading_gain) +
                     ")");
  }
  if (!(sensing.period > 0) || !std::isfinite(sensing.period)) {
    throw InputError("intercept: sensing period must be a finite number > 0 s (got " +
                     format_value(sensing.period) + ")");
  }
  if (!(sensing.noise >= 0) || !(sensing.uncertainty_radius >= 0) || !std::isfinite(sensing.noise) ||
      !std::isfinite(sensing.uncertainty_radius)) {
    throw InputError("intercept: sensing noise and uncertainty radius must be finite numbers >= 0 m");
  }
  if (sensing.window < 1) throw InputError("intercept: the velocity window must be >= 1 period");
}

double InterceptTask::set_circumradius() const {
  return (radius_ + sensing_.uncertainty_radius) / std::cos(std::numbers::pi / facets_);
}

TaskOutput InterceptTask::update(const SupervisorView& view) {
  TaskOutput out;
  update_into(view, out);
  return out;
}

void InterceptTask::update_into(const SupervisorView& view, TaskOutput& out) {
  const Intruder& who = view.world().intruders[static_cast<std::size_t>(intruder_)];
  const SensedIntruder e = estimate_intruder(who.path, sensing_, view.seed(), intruder_, view.time());
  out.soft.assign_regular_polygon(facets_, set_circumradius(), e.position + slot_);
  out.hard.assign_halfplanes({});
  out.profile.assign_track(e.velocity, 0.0, heading_gain_);
  out.set_velocity = e.velocity;
  out.label.clear();
}

}  // namespace viabot
