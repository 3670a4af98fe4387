#include "viabot/behavior/velocity_profile.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <tuple>

#include "viabot/core/error.hpp"
#include "viabot/core/format.hpp"
#include "viabot/core/heading_trig.hpp"

namespace viabot {
namespace {

void require_finite(double value, const char* what) {
  if (!std::isfinite(value)) {
    std::ostringstream msg;
    msg << "velocity profile: " << what << " must be finite (got " << value << ")";
    throw BehaviorError(msg.str());
  }
}

// A user's function returned what no profile may: another size than the
// state's, or a NaN or an infinity (which would have become the command).
[[noreturn]] void throw_bad_callable_value(const std::string& name, double t, const StateVector& v, int n) {
  std::string what = "velocity profile '" + name + "' returned " + format_point(v.data(), v.size()) + " at t = " +
                     format_value(t) + " s; ";
  what += v.size() != n ? "it must return " + std::to_string(n) + " numbers, one per state coordinate"
                        : std::string("every entry must be finite");
  throw BehaviorError(what);
}

// p += weight · f(t, q) for a callable term. Out of line: the checks and
// the std::function call would otherwise make evaluate() save registers on
// every call, for the built-in terms too (7 instructions per robot-step).
[[gnu::noinline]] void add_callable(const VelocityProfile::Term& term, double t, const StateVector& q, StateVector& p) {
  const int n = static_cast<int>(q.size());
  const StateVector v = term.callable->function(t, q);
  if (v.size() != n || !v.allFinite()) [[unlikely]]
    throw_bad_callable_value(term.callable->name, t, v, n);
  for (int i = 0; i < n; ++i) p[i] += term.weight * v[i];
}

// Lexicographic order of the parameters of two terms of the same kind. Two
// terms that compare equal are interchangeable, so their relative order does
// not affect the sum.
bool parameters_less(const VelocityProfile::Term& x, const VelocityProfile::Term& y) {
  using K = VelocityProfile::Kind;
  switch (x.kind) {
    case K::kConstant: {
      if (x.constant.size() != y.constant.size()) return x.constant.size() < y.constant.size();
      for (int i = 0; i < x.constant.size(); ++i) {
        if (x.constant[i] != y.constant[i]) return x.constant[i] < y.constant[i];
      }
      return false;
    }
    case K::kGoTo:
    case K::kTrack:
      return std::tie(x.goal.x(), x.goal.y(), x.speed, x.heading_gain, x.slow_radius) <
             std::tie(y.goal.x(), y.goal.y(), y.speed, y.heading_gain, y.slow_radius);
    case K::kCallable:
      return x.callable->name < y.callable->name;
    case K::kForward:
    case K::kTurnLeft:
      return false;
  }
  return false;
}

bool term_less(const VelocityProfile::Term& x, const VelocityProfile::Term& y) {
  if (x.kind != y.kind) return x.kind < y.kind;
  if (parameters_less(x, y)) return true;
  if (parameters_less(y, x)) return false;
  return x.weight < y.weight;
}

void require_constant(const StateVector& c) {
  if (c.size() < 3) {
    throw BehaviorError("velocity profile: constant needs at least 3 components (x, y, theta), got " +
                        std::to_string(c.size()));
  }
  for (int i = 0; i < c.size(); ++i) require_finite(c[i], "constant component");
}

}  // namespace

VelocityProfile VelocityProfile::constant(const StateVector& c) {
  VelocityProfile p;
  p.assign_constant(c);
  return p;
}

void VelocityProfile::assign_constant(const StateVector& c) {
  require_constant(c);
  Term& t = single_term();
  t.kind = Kind::kConstant;
  t.constant = c;
}

VelocityProfile VelocityProfile::forward() {
  VelocityProfile p;
  Term t;
  t.kind = Kind::kForward;
  p.terms_.push_back(std::move(t));
  return p;
}

VelocityProfile VelocityProfile::turn_left() {
  VelocityProfile p;
  Term t;
  t.kind = Kind::kTurnLeft;
  p.terms_.push_back(std::move(t));
  return p;
}

VelocityProfile VelocityProfile::go_to(const Vector2& goal, double speed, double heading_gain,
                                       double slow_radius) {
  VelocityProfile p;
  p.assign_go_to(goal, speed, heading_gain, slow_radius);
  return p;
}

void VelocityProfile::assign_go_to(const Vector2& goal, double speed, double heading_gain, double slow_radius) {
  require_finite(goal.x(), "goto point x");
  require_finite(goal.y(), "goto point y");
  require_finite(speed, "goto speed");
  require_finite(heading_gain, "goto gain");
  require_finite(slow_radius, "goto slow_radius");
  if (!(speed > 0)) {
    throw BehaviorError("velocity profile: goto speed must be > 0 m/s (got " + format_value(speed) + ")");
  }
  if (!(heading_gain > 0)) {
    throw BehaviorError("velocity profile: goto gain must be > 0 1/s (got " +
                        format_value(heading_gain) + ")");
  }
  if (!(slow_radius >= 0)) {
    throw BehaviorError("velocity profile: goto slow_radius must be >= 0 m (got " +
                        format_value(slow_radius) + ")");
  }
  Term& t = single_term();
  t.kind = Kind::kGoTo;
  t.goal = goal;
  t.speed = speed;
  t.heading_gain = heading_gain;
  t.slow_radius = slow_radius;
}

VelocityProfile VelocityProfile::track(const Vector2& velocity, double turn_rate, double heading_gain) {
  VelocityProfile p;
  p.assign_track(velocity, turn_rate, heading_gain);
  return p;
}

void VelocityProfile::assign_track(const Vector2& velocity, double turn_rate, double heading_gain) {
  require_finite(velocity.x(), "track velocity x");
  require_finite(velocity.y(), "track velocity y");
  require_finite(turn_rate, "track turn rate");
  require_finite(heading_gain, "track gain");
  if (!(heading_gain >= 0)) {
    throw BehaviorError("velocity profile: track gain must be >= 0 1/s (got " + format_value(heading_gain) + ")");
  }
  Term& t = single_term();
  t.kind = Kind::kTrack;
  t.goal = velocity;
  t.speed = turn_rate;
  t.heading_gain = heading_gain;
}

VelocityProfile::Term::SharedCallable VelocityProfile::Term::SharedCallable::make(Callable callable) {
  return SharedCallable(new Shared{{1}, std::move(callable)});
}

VelocityProfile VelocityProfile::callable(std::string name, Function f) {
  if (name.empty()) throw BehaviorError("velocity profile: a callable profile needs a non-empty name");
  if (!f) throw BehaviorError("velocity profile: callable '" + name + "' is empty");
  VelocityProfile p;
  Term t;
  t.kind = Kind::kCallable;
  t.callable = Term::SharedCallable::make(Term::Callable{std::move(name), std::move(f)});
  p.terms_.push_back(std::move(t));
  return p;
}

VelocityProfile VelocityProfile::sum(const std::vector<VelocityProfile>& profiles) {
  VelocityProfile out;
  for (const auto& p : profiles) {
    out.terms_.insert(out.terms_.end(), p.terms_.begin(), p.terms_.end());
  }
  out.canonicalize();
  return out;
}

void VelocityProfile::assign_sum(std::span<const VelocityProfile* const> profiles) {
  std::size_t count = 0;
  for (const VelocityProfile* p : profiles) {
    VIABOT_ASSERT(p != this, "assign_sum: a profile cannot be summed into itself");
    count += p->terms_.size();
  }
  terms_.resize(count);  // copies below: the terms keep their storage
  std::size_t k = 0;
  for (const VelocityProfile* p : profiles) {
    for (const Term& t : p->terms_) terms_[k++] = t;
  }
  try {
    canonicalize();
  } catch (...) {
    terms_.clear();
    throw;
  }
}

VelocityProfile::Term& VelocityProfile::single_term() {
  terms_.resize(1);
  terms_[0] = Term{};
  return terms_[0];
}

VelocityProfile VelocityProfile::scaled(double k) const {
  require_finite(k, "scale factor");
  VelocityProfile out = *this;
  for (auto& t : out.terms_) {
    const double weight = t.weight;
    t.weight *= k;
    if (!std::isfinite(t.weight)) {
      throw BehaviorError("velocity profile '" + to_string() + "': scaled by " + format_value(k) +
                          ", a term's weight overflows (" + format_value(weight) + " * " + format_value(k) +
                          "); allowed: weights whose products are finite");
    }
  }
  out.canonicalize();
  return out;
}

std::size_t VelocityProfile::assign_sum_with_constant(const VelocityProfile& base, const StateVector& c) {
  require_constant(c);
  terms_ = base.terms_;  // copy-assignment keeps this vector's capacity
  return insert_constant(c);
}

std::size_t VelocityProfile::add_constant(const StateVector& c) {
  require_constant(c);
  return insert_constant(c);
}

std::size_t VelocityProfile::insert_constant(const StateVector& c) {
  Term& added = terms_.emplace_back();
  added.kind = Kind::kConstant;
  added.constant = c;
  // The other terms are canonical already, and stable_sort of the
  // concatenation would put the new term after every term not greater than
  // it: that is where it is rotated to.
  const auto at = std::upper_bound(terms_.begin(), terms_.end() - 1, terms_.back(), term_less);
  std::rotate(at, terms_.end() - 1, terms_.end());
  return static_cast<std::size_t>(at - terms_.begin());
}

void VelocityProfile::remove_term(std::size_t index) {
  VIABOT_ASSERT(index < terms_.size(), "remove_term: no such term");
  terms_.erase(terms_.begin() + static_cast<std::ptrdiff_t>(index));
}

bool VelocityProfile::replace_added_constant(std::size_t index, const StateVector& c) {
  require_constant(c);
  if (index >= terms_.size() || terms_[index].kind != Kind::kConstant || terms_[index].weight != 1.0) return false;
  Term added;
  added.kind = Kind::kConstant;
  added.constant = c;
  // The full call puts c after every base term not greater than it and
  // before the first greater one; base's terms are sorted, so the
  // neighbours decide.
  if (index > 0 && term_less(added, terms_[index - 1])) return false;
  if (index + 1 < terms_.size() && !term_less(added, terms_[index + 1])) return false;
  terms_[index].constant = c;
  return true;
}

void VelocityProfile::canonicalize() {
  // A stable sort has one result, so any stable sort will do: below this
  // size an insertion sort in place, which, unlike std::stable_sort's
  // temporary buffer, allocates nothing (a supervisor recomposes every
  // robot's profile at every instant).
  constexpr std::size_t kInsertionSortTerms = 32;
  if (terms_.size() <= kInsertionSortTerms) {
    for (std::size_t i = 1; i < terms_.size(); ++i) {
      for (std::size_t j = i; j > 0 && term_less(terms_[j], terms_[j - 1]); --j) std::swap(terms_[j], terms_[j - 1]);
    }
  } else {
    std::stable_sort(terms_.begin(), terms_.end(), term_less);
  }
  for (std::size_t i = 1; i < terms_.size(); ++i) {
    if (terms_[i].kind == Kind::kCallable && terms_[i - 1].kind == Kind::kCallable &&
        terms_[i].callable->name == terms_[i - 1].callable->name) {
      throw BehaviorError("velocity profile: two callable profiles are both named '" + terms_[i].callable->name +
                          "'; callable names must be unique within a sum");
    }
  }
}

StateVector VelocityProfile::evaluate(double t, const StateVector& q) const {
  const int n = static_cast<int>(q.size());
  StateVector p = StateVector::Zero(n);
  const double theta = q[2];
  for (const Term& term : terms_) {
    switch (term.kind) {
      case Kind::kConstant:
        for (int i = 0; i < n && i < term.constant.size(); ++i) p[i] += term.weight * term.constant[i];
        break;
      case Kind::kForward: {
        const SinCos h = heading_sincos(theta);
        p[0] += term.weight * h.cos;
        p[1] += term.weight * h.sin;
        break;
      }
      case Kind::kTurnLeft:
        p[2] += term.weight;
        break;
      case Kind::kGoTo: {
        const double dx = term.goal.x() - q[0];
        const double dy = term.goal.y() - q[1];
        const double d = std::hypot(dx, dy);
        if (d == 0.0) break;  // at the goal: p = 0 by definition
        double s = term.speed;
        if (term.slow_radius > 0.0 && d < term.slow_radius) s *= d / term.slow_radius;
        const double bearing = std::atan2(dy, dx);
        p[0] += term.weight * s * (dx / d);
        p[1] += term.weight * s * (dy / d);
        p[2] += term.weight * term.heading_gain * wrap_angle(bearing - theta);
        break;
      }
      case Kind::kTrack: {
        p[0] += term.weight * term.goal.x();
        p[1] += term.weight * term.goal.y();
        double turn = term.speed;
        if (term.goal.x() != 0.0 || term.goal.y() != 0.0) {
          turn += term.heading_gain * wrap_angle(std::atan2(term.goal.y(), term.goal.x()) - theta);
        }
        p[2] += term.weight * turn;
        break;
      }
      case Kind::kCallable:
        add_callable(term, t, q, p);
        break;
    }
  }
  return p;
}

std::string VelocityProfile::to_string() const {
  if (terms_.empty()) return "zero";
  std::ostringstream out;
  for (std::size_t i = 0; i < terms_.size(); ++i) {
    const Term& t = terms_[i];
    if (i) out << " + ";
    if (t.weight != 1.0) out << t.weight << "*";
    switch (t.kind) {
      case Kind::kConstant:
        out << "constant(";
        for (int k = 0; k < t.constant.size(); ++k) out << (k ? ", " : "") << t.constant[k];
        out << ")";
        break;
      case Kind::kForward: out << "forward"; break;
      case Kind::kTurnLeft: out << "turn_left"; break;
      case Kind::kGoTo:
        out << "goto(" << t.goal.x() << ", " << t.goal.y() << " @ " << t.speed << ")";
        break;
 case Kind::kTrack:
        out << "track(" << t.goal.x() << ", " << t.goal.y() << ", " << t.speed << ")";
        break;
      case Kind::kCallable: out << "callable(" << t.callable->name << ")"; break;
    }
  }
  return out.str();
}

}  // namespace viabot
