#pragma once
// Leader–follower formation (Sec. 5, DESIGN point 8).
//
// The follower's soft set is a polytope S given in the leader's frame around
// its slot: with the leader's pose (x_L, θ_L) received over a link delayed
// by `delay`,
//     slot = x_L + R(θ_L)·offset,      C_f = slot + R(θ_L)·S.
// Its profile is the motion of the slot, not the leader's velocity copied
// literally: a point fixed in the leader's frame moves at
//     ṡlot = v_L·(cos θ_L, sin θ_L) + ω_L × (slot − x_L),
// which equals the leader's velocity only on straight runs (copied
// literally, an outer follower falls behind on every turn). The profile is
// track(ṡlot, ω_L) (velocity_profile.hpp): the slot's velocity with the
// heading steered along it. The set moves with the leader as a piecewise-
// constant map refreshed at each supervisor instant, and ṡlot is its
// velocity for the z1 feed-forward, so a follower that has fallen out of its
// set catches up with it (DESIGN point 2).
#include <vector>

#include "viabot/sim/supervisor_task.hpp"

namespace viabot {

class FollowTask final : public SupervisorTask {
 public:
  /// leader: robot index (≠ the follower); offset [m] in the leader's
  /// frame; slot_set: S, a bounded polytope around the origin of the slot
  /// frame; delay ≥ 0 [s]; heading_gain ≥ 0 [1/s] of the track profile.
  FollowTask(int leader, Vector2 offset, Polytope slot_set, double delay, double heading_gain = 1.0);

  std::string_view kind() const override { return "follow"; }
  TaskOutput update(const SupervisorView& view) override;
  void update_into(const SupervisorView& view, TaskOutput& out) override;
  double link_delay() const override { return delay_; }

  int leader() const { return leader_; }
  const Vector2& offset() const { return offset_; }
  /// The slot's top speed given the leader's limits: v_L,max + ω_L,max·|offset|.
  double slot_top_speed(double leader_v_max, double leader_w_max) const {
    return leader_v_max + leader_w_max * offset_.norm();
  }

 private:
  int leader_;
  Vector2 offset_;
  Polytope slot_set_;
  double delay_;
  double heading_gain_;
  std::vector<Eigen::Vector3d> rows_;  // the placed slot's rows, kept for their buffer
};

/// The polytope S rotated by θ and translated to `at`.
Polytope place_in_frame(const Polytope& set, const Vector2& at, double theta);

}  // namespace viabot
