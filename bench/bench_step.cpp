// Whole control steps of one robot: BehaviorAutomaton::step (guards, the
// profile, gathering the facets within reach, the sampled-data command of
// ArcModel::nearest_admissible_input) followed by the exact held-input
// motion RobotModel::advance. This is the per-step path of issue 2.
//
// The scene is the paper's first simulation (Sec. 5.1, Fig. 4): the
// "elliptic" behavior, go forward ⊙ turn left (Eq. (17)), in the regular
// polygon of radius 0.3 m, dt = 0.01 s, from (0.6, 0.4, 0) outside the set,
// for 40 s. A unicycle (v_max 0.1 m/s, w_max 1 rad/s, so |ω| ≤ 0.5, Eq. (12))
// and a car (v_max 0.1 m/s, r_min 0.2 m: the same 0.2 m circle).
//
// The run is recorded once per configuration (model, facets); its states are
// then replayed through fresh steps of a fresh automaton, so every iteration
// does the real work on a real state. Three benchmarks per configuration:
//   BM_Step<Model><m>Gon            the whole recorded sequence in order (the
//                                   z1 approach, the entry, circling, and the
//                                   steps that touch the border);
//   BM_Step<Model><m>Gon_Interior   the z0 states with no facet within reach
//                                   (v_max·dt + tolerance): no constraint;
//   BM_Step<Model><m>Gon_Border     the z0 states whose command is not the
//                                   projection: the nearest admissible input
//                                   had to be searched.
// Each benchmark cycles through its states; the counter "cycle" is their
// number (scripts/callgrind_step.sh uses it to count whole cycles) and
// "evals" the mean number of h(ω) evaluations of the search per step.
//
// The border states of Fig. 4 alone are few (the robot settles on a circle
// that grazes one facet once per turn), so _Border adds the steps of short
// runs that start on the border (on eight facets, one of them at a vertex)
// with the heading turned outward of the facet by 0.05 to 0.4 rad: the
// robot must turn along the border before it may drive on, and each of
// these steps is searched.
#include <benchmark/benchmark.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <map>
#include <memory>
#include <numbers>
#include <string>
#include <vector>

#include "bench_support.hpp"
#include "viabot/behavior/behavior_automaton.hpp"
#include "viabot/models/car_like.hpp"
#include "viabot/models/unicycle.hpp"

namespace viabot {
namespace {

constexpr double kDt = 0.01;
constexpr int kSteps = 4000;  // 40 s

enum class ModelKind { kUnicycle, kCar };

std::unique_ptr<ArcModel> make_model(ModelKind kind) {
  if (kind == ModelKind::kUnicycle) return std::make_unique<Unicycle>(0.1, 1.0);
  return std::make_unique<CarLike>(0.1, 0.2);
}

Behavior elliptic_in(const Polytope& arena) {
  Behavior forward{"forward", arena, Polytope(2), VelocityProfile::forward(), {}};
  Behavior left{"left", arena, Polytope(2), VelocityProfile::turn_left(), {}};
  const std::array parts{forward, left};
  return compose(parts, "elliptic");
}

struct Recorded {
  std::vector<StateVector> sequence;  // the Fig. 4 run, in order
  std::vector<StateVector> interior;  // z0, no facet within reach
  std::vector<StateVector> border;    // z0, searched
};

bool no_facet_within_reach(const Polytope& arena, const StateVector& q, double reach) {
  for (int i = 0; i < arena.num_facets(); ++i) {
    const double slack = arena.b()[i] - (arena.A()(i, 0) * q[0] + arena.A()(i, 1) * q[1]);
    if (slack <= reach) return false;
  }
  return true;
}

void classify(const ArcModel& model, const Behavior& b, const std::vector<StateVector>& states,
              const std::vector<StepResult>& steps, Recorded& out, bool interior_too) {
  const double reach = model.v_max() * kDt + 1e-12;
  for (std::size_t k = 0; k < states.size(); ++k) {
    if (steps[k].mode != Mode::kViable) continue;
    const StateVector& q = states[k];
    const InputVector proj = model.project_velocity(q, b.profile.evaluate(static_cast<double>(k) * kDt, q));
    if (interior_too && no_facet_within_reach(b.soft_set, q, reach)) out.interior.push_back(q);
    if (steps[k].u != proj) out.border.push_back(q);
  }
}

void run(const ArcModel& model, const Behavior& b, StateVector q, std::vector<StateVector>& states,
         std::vector<StepResult>& steps) {
  BehaviorAutomaton automaton(model, b, kDt);
  automaton.reset(0.0, q);
  for (int k = 0; k < kSteps; ++k) {
    const StepResult r = automaton.step(k * kDt, q);
    states.push_back(q);
    steps.push_back(r);
    q = model.advance(q, r.u, kDt);
  }
}

const Recorded& recorded(ModelKind kind, int facets) {
  static std::map<std::pair<int, int>, Recorded> cache;
  const auto key = std::make_pair(static_cast<int>(kind), facets);
  auto it = cache.find(key);
  if (it != cache.end()) return it->second;
  Recorded& rec = cache[key];
  const auto model = make_model(kind);
  const Polytope arena = Polytope::regular_polygon(facets, 0.3);
  const Behavior elliptic = elliptic_in(arena);
  std::vector<StepResult> steps;
  StateVector q(3);
  q << 0.6, 0.4, 0.0;
  run(*model, elliptic, q, rec.sequence, steps);
  classify(*model, elliptic, rec.sequence, steps, rec, /*interior_too=*/true);

  // Border starts: on a facet (or a vertex) with the heading turned outward
  // of the facet's tangent by φ, so that driving on would leave; the robot
  // slides and turns along the border until its heading allows the
  // projection again. Eight facets around the polygon, φ from 0.05 to 0.4.
  for (int j = 0; j < 8; ++j) {
    const int i = j * facets / 8;
    const double n_angle = std::atan2(arena.A()(i, 1), arena.A()(i, 0));
    const Vector2 normal(std::cos(n_angle), std::sin(n_angle));
    const Vector2 tangent(-normal.y(), normal.x());  // counter-clockwise along the border
    const double apothem = arena.b()[i];
    const double half = apothem * std::tan(std::numbers::pi / facets);
    const double along = j == 7 ? half : (j - 3.5) / 4.0 * half;  // j = 7: on a vertex
    const Vector2 x = apothem * normal + along * tangent;
    const double phi = 0.05 + 0.05 * j;
    StateVector s(3);
    // Circling counter-clockwise, the border lies to the right: the heading
    // points outward when it is the tangent turned clockwise by φ.
    s << x.x(), x.y(), wrap_angle(std::atan2(tangent.y(), tangent.x()) - phi);
    std::vector<StateVector> slide_states;
    std::vector<StepResult> slide_steps;
    BehaviorAutomaton automaton(*model, elliptic, kDt);
    automaton.reset(0.0, s);
    for (int k = 0; k < 400; ++k) {
      const StepResult r = automaton.step(k * kDt, s);
      slide_states.push_back(s);
      slide_steps.push_back(r);
      s = model->advance(s, r.u, kDt);
    }
    Recorded slide;
    classify(*model, elliptic, slide_states, slide_steps, slide, /*interior_too=*/false);
    rec.border.insert(rec.border.end(), slide.border.begin(), slide.border.end());
  }
  std::fprintf(stderr, "recorded %s %d-gon: %zu steps, %zu interior, %zu border\n",
               kind == ModelKind::kUnicycle ? "unicycle" : "car", facets, rec.sequence.size(),
               rec.interior.size(), rec.border.size());
  return rec;
}

// The mean number of h(ω) evaluations per step of the sampled-data command,
// with the constraints gathered as the automaton gathers them in z0 (facets
// within reach, growth max(slack + tolerance, 0)); z1 states have none.
double mean_evaluations(const ArcModel& model, const Behavior& b, const std::vector<StateVector>& states) {
  long total = 0;
  std::vector<PathConstraint> constraints;
  for (std::size_t k = 0; k < states.size(); ++k) {
    const StateVector& q = states[k];
    const Polytope& set = b.soft_set;
    if (set.max_violation(Vector2(q[0], q[1])) > 8.0 * scaled_tolerance(set.scale())) continue;
    const double tol = scaled_tolerance(std::max({set.scale(), std::abs(q[0]), std::abs(q[1])}));
    constraints.clear();
    for (int i = 0; i < set.num_facets(); ++i) {
      const double slack = set.b()[i] - (set.A()(i, 0) * q[0] + set.A()(i, 1) * q[1]);
      if (slack > model.v_max() * kDt + tol) continue;
      constraints.push_back({Vector2(set.A()(i, 0), set.A()(i, 1)), std::max(slack + tol, 0.0)});
    }
    AdmissibleSearchStats stats;
    model.nearest_admissible_input(q, b.profile.evaluate(static_cast<double>(k) * kDt, q), kDt, constraints, &stats);
    total += stats.evaluations;
  }
  return static_cast<double>(total) / static_cast<double>(states.size());
}

void step_loop(benchmark::State& state, ModelKind kind, const Behavior& b, const std::vector<StateVector>& states) {
  const auto model = make_model(kind);
  if (states.empty()) {
    state.SkipWithError("no recorded states of this kind");
    return;
  }
  BehaviorAutomaton automaton(*model, b, kDt);
  automaton.reset(0.0, states.front());
  std::size_t k = 0;
  for (auto _ : state) {
    const StepResult r = automaton.step(static_cast<double>(k) * kDt, states[k]);
    StateVector next = model->advance(states[k], r.u, kDt);
    benchmark::DoNotOptimize(next.data());
    benchmark::ClobberMemory();
    if (++k == states.size()) k = 0;
  }
  state.counters["cycle"] = static_cast<double>(states.size());
  state.counters["evals"] = mean_evaluations(*model, b, states);
}

enum class Part { kSequence, kInterior, kBorder };

void register_step(ModelKind kind, int facets, Part part) {
  std::string name = std::string("BM_Step") + (kind == ModelKind::kUnicycle ? "Unicycle" : "Car") +
                     std::to_string(facets) + "Gon";
  if (part == Part::kInterior) name += "_Interior";
  if (part == Part::kBorder) name += "_Border";
  benchmark::RegisterBenchmark(name.c_str(), [kind, facets, part](benchmark::State& state) {
    const Recorded& rec = recorded(kind, facets);
    const Polytope arena = Polytope::regular_polygon(facets, 0.3);
    const std::vector<StateVector>& states =
        part == Part::kSequence ? rec.sequence : part == Part::kInterior ? rec.interior : rec.border;
    step_loop(state, kind, elliptic_in(arena), states);
  })->Apply(bench::apply_environment);
}

[[maybe_unused]] const bool kRegistered = [] {
  for (ModelKind kind : {ModelKind::kUnicycle, ModelKind::kCar})
    for (int facets : {15, 64, 256})
      for (Part part : {Part::kInterior, Part::kBorder, Part::kSequence}) register_step(kind, facets, part);
  return true;
}();

}  // namespace
}  // namespace viabot
