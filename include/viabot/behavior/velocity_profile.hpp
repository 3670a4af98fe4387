#pragma once
// Velocity profiles p(t, q) of Eq. (5): the velocity the supervisor would
// like the robot to have, in state-velocity space (ẋ, ẏ, θ̇, …). The active
// controller follows the admissible velocity nearest to p.
//
// A profile is a weighted sum of terms
//
//     p(t, q) = Σₖ wₖ · termₖ(t, q),
//
// each term one of
//   constant  c                                  (a fixed vector),
//   forward   R(q)·[1 0 0]′ = (cos θ, sin θ, 0)    Eq. (17), p₁,
//   turn_left R(q)·[0 0 1]′ = (0, 0, 1)           Eq. (17), p₂,
//   goto      (s·ê, k·wrap(β − θ))               DESIGN point 11: ê the unit
//             vector to the goal, β its bearing, s = speed·min(1, d/slow_radius)
//             (slower near arrival), k the heading gain; 0 at the goal,
//   track     (w, ω_ff + k·wrap(atan2(w) − θ))    a moving point's velocity w
//             with the heading steered along it (DESIGN points 8 and 11): a
//             formation slot or an intruder estimate; ω_ff is the point's
//             own turn rate, and the steering term is 0 when w = 0,
//   callable  f(t, q), a user function with a unique name.
//
// Sums flatten (a sum of sums is one sum) and keep their terms in a canonical
// order (by kind, then parameters, then name), so that a composed profile is
// bit-identical however its parts were written: floating-point addition is
// not associative, and the order of addition is thereby fixed. The identity
// of the sum is the zero profile (no terms).
//
// evaluate() allocates nothing. It throws only for a callable's failure: a
// BehaviorError for a value no profile may have (see callable()), or what
// the user's function threw. Every term is Lipschitz in (t, q), as Eq. (5)
// requires, except goto at its goal, where the heading term is 0 by
// definition.
#include <atomic>
#include <functional>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "viabot/core/numeric.hpp"

namespace viabot {

class VelocityProfile {
 public:
  /// A user profile: (t [s], q) ↦ p, an n-vector with n = q.size().
  using Function = std::function<StateVector(double t, const StateVector& q)>;

  enum class Kind { kConstant = 0, kForward = 1, kTurnLeft = 2, kGoTo = 3, kTrack = 4, kCallable = 5 };

  struct Term {
    Kind kind = Kind::kConstant;
    double weight = 1.0;
    StateVector constant;        // kConstant
    Vector2 goal = Vector2::Zero();  // kGoTo; kTrack: the velocity w [m/s]
    double speed = 0.0;          // kGoTo [m/s]; kTrack: ω_ff [rad/s]
    double heading_gain = 1.0;   // kGoTo, kTrack [1/s]
    double slow_radius = 0.0;    // kGoTo [m]
    /// kCallable: the user's function and its name, shared by every copy of
    /// the term. Composition copies terms into robots' profiles, and most
    /// terms are not callables: a term is 128 bytes (192 with the callable
    /// in every term, 144 with a std::shared_ptr to it).
    struct Callable {
      std::string name;
      Function function;
    };
    /// A reference-counted, read-only handle to a Callable: one pointer
    /// (a std::shared_ptr is two), to a block that holds the count beside
    /// the Callable. Copies on any thread share it (the count is atomic);
    /// the last one to go deletes it. Null by default.
    class SharedCallable {
     public:
      SharedCallable() = default;
      static SharedCallable make(Callable callable);
      SharedCallable(const SharedCallable& other) noexcept : shared_(other.shared_) {
        if (shared_ != nullptr) shared_->count.fetch_add(1, std::memory_order_relaxed);
      }
      SharedCallable(SharedCallable&& other) noexcept : shared_(std::exchange(other.shared_, nullptr)) {}
      SharedCallable& operator=(const SharedCallable& other) noexcept {
        SharedCallable(other).swap(*this);
        return *this;
      }
      SharedCallable& operator=(SharedCallable&& other) noexcept {
        SharedCallable(std::move(other)).swap(*this);
        return *this;
      }
      ~SharedCallable() {
        if (shared_ != nullptr && shared_->count.fetch_sub(1, std::memory_order_acq_rel) == 1) delete shared_;
      }
      void swap(SharedCallable& other) noexcept { std::swap(shared_, other.shared_); }
      explicit operator bool() const { return shared_ != nullptr; }
      const Callable& operator*() const { return shared_->callable; }
      const Callable* operator->() const { return &shared_->callable; }

     private:
      struct Shared {
        std::atomic<long> count;
        const Callable callable;
      };
      explicit SharedCallable(Shared* shared) : shared_(shared) {}
      Shared* shared_ = nullptr;
    };
    SharedCallable callable;  // kCallable; null otherwise
  };

  /// The zero profile (the identity of the sum).
  VelocityProfile() = default;

  static VelocityProfile zero() { return {}; }
  /// p = c. All entries finite.
  static VelocityProfile constant(const StateVector& c);
  /// p = R(q)[1 0 0]′, Eq. (17).
  static VelocityProfile forward();
  /// p = R(q)[0 0 1]′, Eq. (17).
  static VelocityProfile turn_left();
  /// Towards `goal` at `speed` > 0, heading gain k > 0, slowing inside
  /// slow_radius ≥ 0 (0: no slowing). DESIGN point 11.
  static VelocityProfile go_to(const Vector2& goal, double speed, double heading_gain = 1.0,
                               double slow_radius = 0.0);
  /// Follow a point moving at `velocity` [m/s] and turning at `turn_rate`
  /// [rad/s], steering the heading along the velocity with gain k ≥ 0.
  static VelocityProfile track(const Vector2& velocity, double turn_rate, double heading_gain = 1.0);
  /// A user function. `name` must be non-empty; it orders the term in sums,
  /// and two callables with the same name in one sum are refused. It must
  /// return q.size() finite numbers: evaluate() throws BehaviorError,
  /// naming it, for anything else.
  static VelocityProfile callable(std::string name, Function f);

  /// Σ profiles, flattened and canonically ordered.
  static VelocityProfile sum(const std::vector<VelocityProfile>& profiles);

  // In place: *this = constant(c), go_to(…), track(…) or sum(…), in this
  // profile's own storage, so that a supervisor that recomposes at every
  // instant allocates nothing once the profile has held that many terms.
  // Each validates and throws as its static counterpart does; a throw
  // leaves *this unchanged, except assign_sum's (two callables of one
  // name), which leaves it zero.
  void assign_constant(const StateVector& c);
  void assign_go_to(const Vector2& goal, double speed, double heading_gain = 1.0, double slow_radius = 0.0);
  void assign_track(const Vector2& velocity, double turn_rate, double heading_gain = 1.0);
  /// None of `profiles` may be *this.
  void assign_sum(std::span<const VelocityProfile* const> profiles);
  /// *this = zero(), keeping the storage.
  void clear() { terms_.clear(); }
  /// *this = sum({base, constant(c)}), term for term and in the same order,
  /// built in this profile's own storage: no allocation once it has held
  /// that many terms (for a supervisor that recomposes at every instant).
  /// Throws as constant(c) does. Returns the index of c's term.
  std::size_t assign_sum_with_constant(const VelocityProfile& base, const StateVector& c);
  /// For a profile that assign_sum_with_constant(base, c′) made, with
  /// `index` what that call returned: makes it what that call would make of
  /// (base, c), writing term `index` only, and returns true; or returns
  /// false and changes nothing when the result would differ (term `index`
  /// is not a constant, or c sorts elsewhere among base's constants; the
  /// caller then makes the full call). Throws as constant(c) does. A
  /// supervisor whose base profile is fixed for the run recomposes with this
  /// at every instant without copying the base's terms.
  bool replace_added_constant(std::size_t index, const StateVector& c);
  /// *this = sum({*this, constant(c)}) in place: term for term what
  /// assign_sum_with_constant(a copy of *this, c) makes, and the same
  /// index returned. No allocation once the profile has held that many
  /// terms. Throws as constant(c) does, leaving *this unchanged.
  std::size_t add_constant(const StateVector& c);
  /// Removes term `index` (< terms().size()), keeping the storage. For a
  /// profile that add_constant(c) or assign_sum_with_constant(base, c) made,
  /// with the index it returned, the result is what it was before, or base,
  /// term for term: a supervisor can then keep a robot's base profile in
  /// the one buffer that also holds base + c.
  void remove_term(std::size_t index);
  /// k·p, k finite. Throws BehaviorError when a term's weight would
  /// overflow (its product with k is not finite). Terms whose weights are
  /// finite can still add up to an infinity; the automaton refuses the
  /// command that comes of it (BehaviorAutomaton::step).
  VelocityProfile scaled(double k) const;

  /// p(t, q) as an n-vector, n = q.size() ≥ 3 (the pose comes first).
  StateVector evaluate(double t, const StateVector& q) const;

  bool is_zero() const { return terms_.empty(); }
  const std::vector<Term>& terms() const { return terms_; }
  /// e.g. "forward + turn_left", for messages and logs.
  std::string to_string() const;

 private:
  void canonicalize();
  // terms_ = {Term{}}, in place; the term to fill in.
  Term& single_term();
  // add_constant() once c is validated.
  std::size_t insert_constant(const StateVector& c);
  std::vector<Term> terms_;
};

}  // namespace viabot
