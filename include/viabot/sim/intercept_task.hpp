#pragma once
// Intruder interception (Sec. 1): the robots are constrained to "a region
// where the intruder may be", which they only know through estimates.
//
// Sensing. Every `period` seconds (at t_k = k·period) the supervisor receives
//     ê_k = e(t_k) + σ·(z₀, z₁),     (z₀, z₁) standard normal,
// with e the intruder's true position; the noise is a counter-based draw
// (core/counter_rng.hpp) of (seed, intruder, k), so every robot's supervisor
// sees the same estimate. The estimate is trusted to within
// `uncertainty_radius` r_u (choose r_u ≈ 3σ). The intruder's velocity is
// estimated by the difference of the estimates `window` periods apart.
//
// Set. Interceptor j's soft set is the regular polygon of `facets` facets
// circumscribing the circle of radius (radius + r_u) — the region inflated by
// the uncertainty — about ê_k + slot_j, where slot_j is its place around the
// intruder (world frame). Several interceptors with slots spread around the
// estimate close its escape routes; the intruder is "surrounded" when its
// true position lies inside the convex hull of the interceptors (measured
// by the simulator). The profile tracks the estimated velocity, which is also
// the set's velocity for the z1 feed-forward.
#include "viabot/sim/supervisor_task.hpp"

namespace viabot {

struct SensingModel {
  double period = 0.1;              // [s] > 0
  double noise = 0.0;               // σ [m] ≥ 0
  double uncertainty_radius = 0.0;  // r_u [m] ≥ 0
  int window = 5;                   // periods between estimates for the velocity, ≥ 1
};

/// The supervisor's estimate of an intruder at time t (latest sensing
/// instant at or before t).
struct SensedIntruder {
  Vector2 position = Vector2::Zero();
  Vector2 velocity = Vector2::Zero();
  double sensed_at = 0.0;
};
SensedIntruder estimate_intruder(const IntruderPath& path, const SensingModel& sensing, std::uint64_t seed,
                                   int intruder, double t);

class InterceptTask final : public SupervisorTask {
 public:
  /// intruder: index in World::intruders; slot: a finite offset [m];
  /// radius > 0 [m]; facets ≥ 3; heading_gain ≥ 0 [1/s] of the track
  /// profile. Throws InputError otherwise.
  InterceptTask(int intruder, Vector2 slot, double radius, int facets, SensingModel sensing,
                double heading_gain = 1.0);

  std::string_view kind() const override { return "intercept"; }
  TaskOutput update(const SupervisorView& view) override;
  void update_into(const SupervisorView& view, TaskOutput& out) override;

  int intruder() const { return intruder_; }
  const SensingModel& sensing() const { return sensing_; }
  /// The circumradius of the set: (radius + r_u) / cos(π / facets).
  double set_circumradius() const;

 private:
  int intruder_;
  Vector2 slot_;
  double radius_;
  int facets_;
  SensingModel sensing_;
  double heading_gain_;
};

}  // namespace viabot
