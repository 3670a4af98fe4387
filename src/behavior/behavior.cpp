#include "viabot/behavior/behavior.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <sstream>

#include "viabot/core/error.hpp"
#include "viabot/core/format.hpp"

namespace viabot {
namespace {

std::string quoted_names(std::span<const Behavior> all, std::span<const std::size_t> which) {
  std::ostringstream out;
  for (std::size_t k = 0; k < which.size(); ++k) {
    if (k) out << (k + 1 == which.size() ? " and " : ", ");
    out << "'" << all[which[k]].name << "'";
  }
  return out.str();
}

bool intersection_empty(std::span<const Behavior> all, std::span<const std::size_t> which) {
  Polytope c(2);
  for (std::size_t i : which) c = c.intersect(all[i].soft_set).intersect(all[i].hard_set);
  return c.is_empty();
}

// A smallest subset of the operands whose sets do not intersect. In the plane
// Helly's theorem says that if every three of them intersect, all do, so
// subsets of size ≤ 3 suffice; larger k are only tried for safety against
// rounding at the edge of feasibility.
std::vector<std::size_t> smallest_infeasible_subset(std::span<const Behavior> all) {
  const std::size_t n = all.size();
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t s[] = {i};
    if (intersection_empty(all, s)) return {i};
  }
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = i + 1; j < n; ++j) {
      const std::size_t s[] = {i, j};
      if (intersection_empty(all, s)) return {i, j};
    }
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = i + 1; j < n; ++j)
      for (std::size_t k = j + 1; k < n; ++k) {
        const std::size_t s[] = {i, j, k};
        if (intersection_empty(all, s)) return {i, j, k};
      }
  std::vector<std::size_t> everything(n);
  for (std::size_t i = 0; i < n; ++i) everything[i] = i;
  return everything;
}

}  // namespace

void TimeWindow::validate(const std::string& who) const {
  if (std::isnan(t0) || std::isnan(t1) || t0 == std::numeric_limits<double>::infinity() ||
      t1 == -std::numeric_limits<double>::infinity()) {
    std::ostringstream msg;
    msg << who << ": time window [" << t0 << ", " << t1 << "] is invalid; allowed: t0 finite or -inf, t1 finite or +inf";
    throw BehaviorError(msg.str());
  }
  if (is_empty()) {
    std::ostringstream msg;
    msg << who << ": time window [" << t0 << ", " << t1 << "] is empty; t0 <= t1 is required";
    throw BehaviorError(msg.str());
  }
}

void Behavior::validate() const {
  const std::string who = "behavior '" + name + "'";
  if (soft_set.dim() != 2 || hard_set.dim() != 2) {
    throw BehaviorError(who + ": its sets must be planar (dimension 2), got dimensions " +
                        std::to_string(soft_set.dim()) + " and " + std::to_string(hard_set.dim()));
  }
  window.validate(who);
}

Behavior identity_behavior(std::string name) {
  Behavior b;
  b.name = std::move(name);
  return b;
}

Behavior compose(std::span<const Behavior> behaviors, std::string name) {
  if (behaviors.empty()) {
    throw BehaviorError("composition '" + name + "' has no behaviors; it needs at least one");
  }
  for (const Behavior& b : behaviors) b.validate();

  Behavior out;
  out.name = std::move(name);
  std::vector<VelocityProfile> profiles;
  profiles.reserve(behaviors.size());
  for (const Behavior& b : behaviors) {
    out.soft_set = out.soft_set.intersect(b.soft_set);
    out.hard_set = out.hard_set.intersect(b.hard_set);
    out.window = out.window.intersect(b.window);
    profiles.push_back(b.profile);
  }
  out.profile = VelocityProfile::sum(profiles);

  if (out.window.is_empty()) {
    // The latest start and the earliest end form a smallest infeasible pair.
    std::size_t latest = 0, earliest = 0;
    for (std::size_t i = 0; i < behaviors.size(); ++i) {
      if (behaviors[i].window.t0 > behaviors[latest].window.t0) latest = i;
      if (behaviors[i].window.t1 < behaviors[earliest].window.t1) earliest = i;
    }
    std::ostringstream msg;
    msg << "composition '" << out.name << "' has an empty time window: behavior '"
        << behaviors[latest].name << "' starts at " << behaviors[latest].window.t0 << " s but '"
        << behaviors[earliest].name << "' ends at " << behaviors[earliest].window.t1
        << " s; the windows must overlap";
    throw BehaviorError(msg.str());
  }
  if (out.viable_set().is_empty()) {
    const auto subset = smallest_infeasible_subset(behaviors);
    std::ostringstream msg;
    msg << "composition '" << out.name << "' has an empty viable set: ";
    if (subset.size() == 1) {
      msg << "behavior " << quoted_names(behaviors, subset) << " has an empty set by itself";
    } else {
      msg << "the sets of behaviors " << quoted_names(behaviors, subset) << " do not intersect";
    }
    msg << "; the composition rule (Def. 6) needs a non-empty intersection";
    throw BehaviorError(msg.str());
  }
  return out;
}

Behavior compose(std::span<const Behavior> behaviors, std::string name, ProfileCombiner g) {
  if (!g) throw BehaviorError("composition '" + name + "': the profile combiner g is empty");
  constexpr std::size_t kMaxCombined = 16;  // the combiner's scratch lives on the stack
  if (behaviors.size() > kMaxCombined) {
    throw BehaviorError("composition '" + name + "' with a general combiner takes at most 16 behaviors, got " +
                        std::to_string(behaviors.size()));
  }
  Behavior out = compose(behaviors, name);
  std::vector<VelocityProfile> parts;
  for (const Behavior& b : behaviors) parts.push_back(b.profile);
  out.profile = VelocityProfile::callable(
      "g(" + out.name + ")", [parts = std::move(parts), g = std::move(g)](double t, const StateVector& q) {
        std::array<StateVector, kMaxCombined> small;
        for (std::size_t i = 0; i < parts.size(); ++i) small[i] = parts[i].evaluate(t, q);
        return g(std::span<const StateVector>(small.data(), parts.size()));
      });
  return out;
}

}  // namespace viabot
