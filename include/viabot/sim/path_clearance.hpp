#pragma once
// Distances along a held-input motion, for the simulator's clearance
// counters. These check the controller independently: they use only the
// model's advance(), not its path_support().
#include "viabot/models/robot_model.hpp"

namespace viabot {

/// min over s ∈ [0, dt] of ‖pos(s) − point‖ under the held input u from q.
/// Eight evenly spaced instants bracket the minimum, which golden-section
/// search then refines to 1e-12·dt (the distance along an arc or a segment
/// is unimodal on a bracket that short); brackets farther than `refine_within`
/// from the point are not refined.
double min_distance_along_arc(const StateVector& q, const InputVector& u, double dt, const RobotModel& model,
                              const Vector2& point, double refine_within = 1e300);

}  // namespace viabot
