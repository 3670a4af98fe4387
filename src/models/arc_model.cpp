#include "viabot/models/arc_model.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "viabot/core/error.hpp"
#include "viabot/core/heading_trig.hpp"

namespace viabot {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

Polytope make_input_set(const std::array<Vector2, 4>& verts, int n) {
  if (n == 4) {
    // The box [0, v_max] × [−W, W]: its rows exactly, not from edge vectors
    // (products of small bounds would lose digits).
    Polytope::Matrix A(4, 2);
    A << 0, -1, 1, 0, 0, 1, -1, 0;  // the edges' order, from the vertex (0, −W)
    Vector b(4);
    b << verts[2].y(), verts[1].x(), verts[2].y(), 0.0;
    return Polytope::from_halfspaces(A, b);
  }
  // Half-planes of the counter-clockwise polygon: outward normal (e_y, −e_x).
  Polytope::Matrix A(n, 2);
  Vector b(n);
  for (int i = 0; i < n; ++i) {
    const Vector2& a = verts[i];
    const Vector2& c = verts[(i + 1) % n];
    const Vector2 nrm(c.y() - a.y(), a.x() - c.x());
    A(i, 0) = nrm.x();
    A(i, 1) = nrm.y();
    b[i] = nrm.dot(a);
  }
  return Polytope::from_halfspaces(A, b);
}

// Nearest point of the segment [a, c] to p; exact clamping for axis-parallel edges.
Vector2 nearest_on_segment(const Vector2& a, const Vector2& c, const Vector2& p) {
  if (a.x() == c.x()) {
    return {a.x(), std::clamp(p.y(), std::min(a.y(), c.y()), std::max(a.y(), c.y()))};
  }
  if (a.y() == c.y()) {
    return {std::clamp(p.x(), std::min(a.x(), c.x()), std::max(a.x(), c.x())), a.y()};
  }
  const Vector2 e = c - a;
  const double t = std::clamp((p - a).dot(e) / e.squaredNorm(), 0.0, 1.0);
  if (t == 0.0) return a;
  if (t == 1.0) return c;
  return a + t * e;
}

struct Candidate {
  double omega;
  double v;
  double h;  // +∞ when ω admits no speed (the car below r|ω|)
};

// Deterministic total order: smaller cost, then nearer ω*, then smaller ω.
bool better(const Candidate& a, const Candidate& b, double wstar) {
  if (a.h != b.h) return a.h < b.h;
  const double da = std::abs(a.omega - wstar);
  const double db = std::abs(b.omega - wstar);
  if (da != db) return da < db;
  return a.omega < b.omega;
}

struct NearConstraint {
  arc::FacetFrame frame;
  double growth;
};

// Everything one search needs; evaluates h(ω).
class Search {
 public:
  Search(double dt, double v_max, double turn_radius, double vstar, double wstar,
         std::span<const NearConstraint> near, std::span<const PathConstraint> overflow,
         double heading_cos, double heading_sin)
      : dt_(dt), v_max_(v_max), r_(turn_radius), vstar_(vstar), wstar_(wstar), near_(near),
        overflow_(overflow), hc_(heading_cos), hs_(heading_sin) {}

  // Largest admissible speed at ω, V(ω).
  double speed_limit(const arc::ArcStep& st) const {
    double V = v_max_;
    for (const NearConstraint& c : near_) V = limit(V, arc::unit_arc_support(st, c.frame), c.growth);
    for (const PathConstraint& c : overflow_) {
      if (c.allowed_growth >= v_max_ * dt_) continue;
      const arc::FacetFrame f = arc::make_frame(hc_, hs_, c.normal);
      V = limit(V, arc::unit_arc_support(st, f), std::max(0.0, c.allowed_growth));
    }
    return V;
  }

  Candidate eval(double omega) { return eval(arc::make_step(omega, dt_)); }

  Candidate eval(const arc::ArcStep& st) {
    ++evaluations_;
    const double omega = st.omega;
    Candidate c{omega, 0.0, kInf};
    const double V = speed_limit(st);
    const double lo = r_ * std::abs(omega);
    if (lo > V) return c;  // infeasible for the car: h = ∞
    c.v = std::min(std::clamp(vstar_, lo, v_max_), V);
    const double dv = c.v - vstar_;
    const double dw = omega - wstar_;
    c.h = dv * dv + dw * dw;
    return c;
  }

  // Brent's minimization on [a, b] starting from x (a ≤ x ≤ b), a known value.
  Candidate refine(double a, double b, Candidate x, double tol) {
    constexpr double kGolden = 0.3819660112501051;  // (3 − √5)/2
    Candidate best = x;
    Candidate w = x, v = x;
    double d = 0.0, e = 0.0;
    for (int iter = 0; iter < 100; ++iter) {
      const double m = 0.5 * (a + b);
      const double tol1 = tol + 1e-15 * std::abs(best.omega);
      const double tol2 = 2.0 * tol1;
      if (std::abs(best.omega - m) <= tol2 - 0.5 * (b - a)) break;
      bool golden = true;
      if (std::abs(e) > tol1 && std::isfinite(best.h) && std::isfinite(w.h) && std::isfinite(v.h)) {
        const double xo = best.omega;
        double r = (xo - w.omega) * (best.h - v.h);
        double q = (xo - v.omega) * (best.h - w.h);
        double p = (xo - v.omega) * q - (xo - w.omega) * r;
        q = 2.0 * (q - r);
        if (q > 0.0) p = -p;
        q = std::abs(q);
        const double etemp = e;
        e = d;
        if (std::abs(p) < std::abs(0.5 * q * etemp) && p > q * (a - xo) && p < q * (b - xo)) {
          d = p / q;
          const double u = xo + d;
          if (u - a < tol2 || b - u < tol2) d = (m >= xo) ? tol1 : -tol1;
          golden = false;
        }
      }
      if (golden) {
        e = (best.omega >= m) ? a - best.omega : b - best.omega;
        d = kGolden * e;
      }
      const double u = (std::abs(d) >= tol1) ? best.omega + d : best.omega + (d > 0.0 ? tol1 : -tol1);
      const Candidate cu = eval(u);
      if (!better(best, cu, wstar_)) {
        if (u >= best.omega) a = best.omega; else b = best.omega;
        v = w;
        w = best;
        best = cu;
      } else {
        if (u < best.omega) a = u; else b = u;
        if (!better(w, cu, wstar_) || w.omega == best.omega) {
          v = w;
          w = cu;
        } else if (!better(v, cu, wstar_) || v.omega == best.omega || v.omega == w.omega) {
          v = cu;
        }
      }
    }
    return best;
  }

  int evaluations() const { return evaluations_; }

  // A lower bound of h over [a, b] from the arc steps at its two ends
  // (certify() below). +∞ when no ω in [a, b] is feasible.
  double lower_bound(double a, const arc::ArcStep& sa, double b, const arc::ArcStep& sb) const {
    double V = v_max_;
    for (const NearConstraint& c : near_) {
      const double m = monotone_end_minimum(c.frame, sa, sb);
      if (m > 0.0) V = std::min(V, c.growth / m);
    }
    const double abs_lo = (a <= 0.0 && b >= 0.0) ? 0.0 : std::min(std::abs(a), std::abs(b));
    const double v_lo = r_ * abs_lo;
    if (v_lo > V * (1.0 + 1e-12)) return kInf;
    const double dv = vstar_ < v_lo ? v_lo - vstar_ : (vstar_ > V ? vstar_ - V : 0.0);
    const double dw = wstar_ < a ? a - wstar_ : (wstar_ > b ? wstar_ - b : 0.0);
    return dv * dv + dw * dw;
  }

 private:
  // min over ω ∈ [a, b] of the end value E(ω) = g(dt)/v ≤ M(ω), when E is
  // monotone on [a, b]; else 0 (no bound). dE/dω = −∫₀^dt s·sin(ψ + ωs) ds
  // keeps its sign when sin does over the swept angles ψ + [min(0, a·dt),
  // max(0, b·dt)], a range shorter than π: then the signs at its two ends
  // agree, and E is monotone, so its minimum is at a or b.
  double monotone_end_minimum(const arc::FacetFrame& f, const arc::ArcStep& sa, const arc::ArcStep& sb) const {
    const double ea = sa.chord * (f.cos_psi * sa.cos_half - f.sin_psi * sa.sin_half);
    const double eb = sb.chord * (f.cos_psi * sb.cos_half - f.sin_psi * sb.sin_half);
    const double e = std::min(ea, eb);
    if (e <= 0.0) return 0.0;
    if ((std::max(0.0, sb.omega) - std::min(0.0, sa.omega)) * dt_ >= 3.0) return 0.0;
    // sin(ψ + ω·dt) at the two ends of the swept range, from the half-angle sincos.
    auto sin_after = [&f](const arc::ArcStep& st) {
      const double s2 = 2.0 * st.sin_half * st.cos_half;
      const double c2 = st.cos_half * st.cos_half - st.sin_half * st.sin_half;
      return f.sin_psi * c2 + f.cos_psi * s2;
    };
    const double lo_end = sa.omega < 0.0 ? sin_after(sa) : f.sin_psi;
    const double hi_end = sb.omega > 0.0 ? sin_after(sb) : f.sin_psi;
    constexpr double kSignMargin = 1e-9;  // far above the rounding of these sines
    const bool same_sign = (lo_end > kSignMargin && hi_end > kSignMargin) ||
                           (lo_end < -kSignMargin && hi_end < -kSignMargin);
    return same_sign ? std::min(e, dt_) : 0.0;
  }

  static double limit(double V, double m, double g) {
    if (m > 0.0 && V * m > g) return g / m;
    return V;
  }

  double dt_, v_max_, r_, vstar_, wstar_;
  std::span<const NearConstraint> near_;
  std::span<const PathConstraint> overflow_;
  double hc_, hs_;
  int evaluations_ = 0;
};

// Step 3b of nearest_admissible_input (arc_model.hpp): a uniform grid on
// [lo, hi] plus the special turn rates, sorted; the best node is refined by
// Brent's method between its nearest distinct neighbours. Kept out of line:
// its buffers are only paid for when the certificate fails.
Candidate robust_search(Search& search, double lo, double hi, double wclamp, double proj_omega,
                        std::span<const NearConstraint> near, double dt, double wstar, double W,
                        double turn_radius) {
  constexpr int kMaxNodes = ArcModel::kGridIntervals + 1 + 3 + 2 * ArcModel::kMaxNearConstraints;
  constexpr int kGrid = ArcModel::kGridIntervals;
  std::array<double, kMaxNodes> nodes;
  int num_nodes = 0;
  if (hi > lo) {
    for (int k = 0; k <= kGrid; ++k)
      nodes[num_nodes++] = k == kGrid ? hi : lo + (hi - lo) * (static_cast<double>(k) / kGrid);
  } else {
    nodes[num_nodes++] = lo;
  }
  auto add_node = [&](double w) {
    if (w > lo && w < hi) nodes[num_nodes++] = w;
  };
  add_node(wclamp);
  add_node(proj_omega);
  if (turn_radius > 0.0) add_node(0.0);
  if (dt > 0.0) {
    // Tangency turn rates: heading inward, the path returns to the facet's
    // level at s = dt after turning 2δ − 2π (δ ∈ (π, 2π)).
    constexpr double kTwoPi = 2.0 * std::numbers::pi;
    for (const NearConstraint& c : near) {
      if (c.frame.delta_pos > std::numbers::pi) add_node((2.0 * c.frame.delta_pos - kTwoPi) / dt);
      if (c.frame.delta_neg > std::numbers::pi) add_node(-(2.0 * c.frame.delta_neg - kTwoPi) / dt);
    }
  }
  std::sort(nodes.begin(), nodes.begin() + num_nodes);

  int best_node = 0;
  Candidate best = search.eval(nodes[0]);
  for (int k = 1; k < num_nodes; ++k) {
    const Candidate value = search.eval(nodes[k]);
    if (better(value, best, wstar)) {
      best = value;
      best_node = k;
    }
  }
  // Brent runs between the nearest nodes on either side that are not the
  // best node again: ω*, its clamp, the projection's ω and the grid's middle
  // node often coincide (the bracket is centred on ω*), and a duplicate as
  // the neighbour would leave one side of the best node unsearched.
  const double gap = ArcModel::kOmegaTolerance * W;
  int left = best_node, right = best_node;
  while (left > 0 && nodes[left] > nodes[best_node] - gap) --left;
  while (right < num_nodes - 1 && nodes[right] < nodes[best_node] + gap) ++right;
  const double a = nodes[left];
  const double b = nodes[right];
  if (b > a) {
    const Candidate refined = search.refine(a, b, best, ArcModel::kOmegaTolerance * W);
    if (better(refined, best, wstar)) best = refined;
  }
  return best;
}

}  // namespace

ArcModel::ArcModel(double v_max, double omega_bound, double turn_radius)
    : v_max_(v_max), omega_bound_(omega_bound), turn_radius_(turn_radius), vertices_{}, num_vertices_(0),
      input_set_(2) {
  VIABOT_ASSERT(v_max_ > 0.0 && omega_bound_ > 0.0 && turn_radius_ >= 0.0, "validated by the model");
  while (turn_radius_ * omega_bound_ > v_max_) omega_bound_ = std::nextafter(omega_bound_, 0.0);
  if (turn_radius_ == 0.0) {
    vertices_ = {Vector2(0.0, -omega_bound_), Vector2(v_max_, -omega_bound_),
                 Vector2(v_max_, omega_bound_), Vector2(0.0, omega_bound_)};
    num_vertices_ = 4;
  } else {
    // Only the triangle case is needed: W = v_max / r makes |ω| ≤ W redundant.
    VIABOT_ASSERT(turn_radius_ * std::nextafter(omega_bound_, kInf) > v_max_ ||
                      turn_radius_ * omega_bound_ == v_max_,
                  "a turning-radius model has W = v_max / r");
    vertices_ = {Vector2(0.0, 0.0), Vector2(v_max_, -omega_bound_), Vector2(v_max_, omega_bound_),
                 Vector2(0.0, 0.0)};
    num_vertices_ = 3;
  }
  input_set_ = make_input_set(vertices_, num_vertices_);
}

StateVector ArcModel::velocity(const StateVector& q, const InputVector& u) const {
  const SinCos h = heading_sincos(q[2]);
  return planar_state(u[0] * h.cos, u[0] * h.sin, u[1]);
}

InputVector ArcModel::stop_input(const StateVector& /*q*/) const {
  return arc_input(0.0, 0.0);
}

StateVector ArcModel::advance(const StateVector& q, const InputVector& u, double dt) const {
  const arc::ArcStep st = arc::make_step(u[1], dt);
  const Vector2 d = arc::displacement(q[2], u[0], st);
  return planar_state(q[0] + d.x(), q[1] + d.y(), wrap_angle(q[2] + u[1] * dt));
}

void ArcModel::sample_positions(const StateVector& q, const InputVector& u, double dt,
                                std::span<Vector2> out) const {
  // advance()'s arithmetic for each instant, its heading sincos shared.
  const SinCos h = heading_sincos(q[2]);
  const double n = static_cast<double>(out.size());
  for (std::size_t k = 0; k < out.size(); ++k) {
    const arc::ArcStep st = arc::make_step(u[1], dt * static_cast<double>(k + 1) / n);
    const Vector2 d = arc::displacement(h, u[0], st);
    out[k] = Vector2(q[0] + d.x(), q[1] + d.y());
  }
}

StateVector ArcModel::advance_sampled(const StateVector& q, const InputVector& u, double dt,
                                     std::span<Vector2> out) const {
  sample_positions(q, u, dt, out);
  const double n = static_cast<double>(out.size());
  // sample_positions' last instant is dt·n/n; where that rounds to dt, its
  // step and displacement are advance()'s own (the same heading sincos).
  if (out.empty() || dt * n / n != dt) return advance(q, u, dt);
  return planar_state(out.back().x(), out.back().y(), wrap_angle(q[2] + u[1] * dt));
}

bool ArcModel::contains_input(const InputVector& u) const {
  const double v = u[0], w = u[1];
  return std::abs(w) <= omega_bound_ && v <= v_max_ && v >= turn_radius_ * std::abs(w);
}

InputVector ArcModel::clamp_into_input_set(double v, double omega) const {
  const double w = std::clamp(omega, -omega_bound_, omega_bound_);
  return arc_input(std::clamp(v, turn_radius_ * std::abs(w), v_max_), w);
}

Vector2 ArcModel::desired_velocity(const Vector2& rho, const Vector2& target_velocity, double dt) const {
  const double dist = rho.norm();
  if (dist == 0.0) return target_velocity;
  double s = v_max_ * std::tanh(dist);
  if (dt > 0.0) s = std::min(s, dist / dt);
  return target_velocity + (s / dist) * rho;
}

Vector2 ArcModel::project_input_sloped(double v, double omega) const {
  // (The box's clamp, in the header, is also what the edge search below
  // returns for r = 0, to the bit.)
  const Vector2 p(v, omega);
  // Membership by U's own inequalities, so that projecting a projected point
  // returns it unchanged; outside, the nearest point over the edges.
  if (std::abs(omega) <= omega_bound_ && v <= v_max_ && v >= turn_radius_ * std::abs(omega)) return p;
  Vector2 best = p;
  double best_d = kInf;
  for (int i = 0; i < num_vertices_; ++i) {
    const Vector2 x = nearest_on_segment(vertices_[i], vertices_[(i + 1) % num_vertices_], p);
    const double d = (x - p).squaredNorm();
    if (d < best_d) {
      best_d = d;
      best = x;
    }
  }
  // A point computed on a slanted edge may sit an ulp outside; snap it in.
  const InputVector u = clamp_into_input_set(best.x(), best.y());
  return {u[0], u[1]};
}

InputVector ArcModel::project_velocity(const StateVector& q, const StateVector& p) const {
  const SinCos h = heading_sincos(q[2]);
  const Vector2 x = project_input(p[0] * h.cos + p[1] * h.sin, p[2]);
  return arc_input(x.x(), x.y());
}

double ArcModel::path_support(const StateVector& q, const InputVector& u, double dt,
                              const Vector2& normal) const {
  const double v = u[0];
  if (v == 0.0 || dt <= 0.0) return 0.0;
  const SinCos h = heading_sincos(q[2]);
  double c = h.cos, s = h.sin;
  if (v < 0.0) {  // backwards: forward motion with the heading reversed
    c = -c;
    s = -s;
  }
  const arc::ArcStep st = arc::make_step(u[1], dt);
  return std::abs(v) * arc::unit_arc_support(st, arc::make_frame(c, s, normal));
}

AdmissibleInput ArcModel::nearest_admissible_input(const StateVector& q, const StateVector& p,
                                                   double dt,
                                                   std::span<const PathConstraint> constraints) const {
  return nearest_admissible_input(q, p, dt, constraints, nullptr);
}

AdmissibleInput ArcModel::nearest_admissible_input(const StateVector& q, const StateVector& p,
                                                   double dt,
                                                   std::span<const PathConstraint> constraints,
                                                   AdmissibleSearchStats* stats) const {
  VIABOT_ASSERT(dt >= 0.0 && std::isfinite(dt), "dt is a finite period >= 0");
  const SinCos heading = heading_sincos(q[2]);
  const double hc = heading.cos, hs = heading.sin;
  const double vstar = p[0] * hc + p[1] * hs;
  const double perp = -p[0] * hs + p[1] * hc;
  const double wstar = p[2];
  const double perp2 = perp * perp;
  auto result = [&](double v, double w, bool is_projection) {
    AdmissibleInput r;
    r.u = arc_input(v, w);
    const double dv = v - vstar, dw = w - wstar;
    r.cost = dv * dv + dw * dw + perp2;
    r.is_projection = is_projection;
    return r;
  };
  AdmissibleSearchStats local;
  AdmissibleSearchStats& st = stats ? *stats : local;
  st = AdmissibleSearchStats{};

  const Vector2 proj = project_input(vstar, wstar);
  const double reach = v_max_ * dt;

  // No constraint within reach: the projection, before any per-call setup
  // (the buffer below is ~2 KB to initialize).
  {
    bool any_near = false;
    for (const PathConstraint& c : constraints) any_near = any_near || !(c.allowed_growth >= reach);
    if (!any_near) {
      st.fast_path = true;
      return result(proj.x(), proj.y(), true);
    }
  }

  // Constraints within reach, with their per-facet trigonometry done once.
  std::array<NearConstraint, kMaxNearConstraints> near_buf;
  int num_near = 0;
  std::size_t overflow_from = constraints.size();
  for (std::size_t i = 0; i < constraints.size(); ++i) {
    const PathConstraint& c = constraints[i];
    VIABOT_ASSERT(!std::isnan(c.allowed_growth), "allowed_growth is a number");
    if (c.allowed_growth >= reach) continue;
    if (num_near == kMaxNearConstraints) {
      overflow_from = i;
      break;
    }
    near_buf[num_near++] = {arc::make_frame(hc, hs, c.normal), std::max(0.0, c.allowed_growth)};
  }
  st.near_constraints = num_near;
  const std::span<const NearConstraint> near(near_buf.data(), static_cast<std::size_t>(num_near));
  const std::span<const PathConstraint> overflow = constraints.subspan(overflow_from);
  for (const PathConstraint& c : overflow)
    if (c.allowed_growth < reach) ++st.near_constraints;

  Search search(dt, v_max_, turn_radius_, vstar, wstar, near, overflow, hc, hs);

  // 1. Fast path: the projection itself.
  if (st.near_constraints == 0 || proj.x() == 0.0) {
    st.fast_path = true;
    return result(proj.x(), proj.y(), true);
  }
  {
    const arc::ArcStep step = arc::make_step(proj.y(), dt);
    st.evaluations = 1;
    bool ok = true;
    for (const NearConstraint& c : near)
      ok = ok && proj.x() * arc::unit_arc_support(step, c.frame) <= c.growth;
    for (const PathConstraint& c : overflow) {
      if (!ok || c.allowed_growth >= reach) continue;
      ok = proj.x() * arc::unit_arc_support(step, arc::make_frame(hc, hs, c.normal)) <=
           std::max(0.0, c.allowed_growth);
    }
    if (ok) {
      st.fast_path = true;
      return result(proj.x(), proj.y(), true);
    }
  }

  // 2. Bracket, grid, refine.
  const double W = omega_bound_;
  const double wclamp = std::clamp(wstar, -W, W);
  // Kept with their steps: both are nodes of the certificate below too.
  const arc::ArcStep wclamp_step = arc::make_step(wclamp, dt);
  const arc::ArcStep proj_step = arc::make_step(proj.y(), dt);
  const Candidate at_wclamp = search.eval(wclamp_step);
  const Candidate at_proj = search.eval(proj_step);
  Candidate best = at_wclamp;
  auto consider = [&](const Candidate& c) {
    if (better(c, best, wstar)) best = c;
  };
  consider(at_proj);
  if (turn_radius_ > 0.0) consider(search.eval(0.0));
  const double vlo = std::clamp(vstar, 0.0, v_max_) - vstar;
  const double R = std::sqrt(std::max(0.0, best.h - vlo * vlo));
  // Clamped into [−W, W] at both ends: with ω* beyond W and R = 0 (a
  // profile so large that the costs overflow and R rounds to 0), the bracket
  // would otherwise start at ω* itself, outside U (found by fuzzing).
  const double lo = std::clamp(wstar - R, -W, W);
  const double hi = std::clamp(wstar + R, -W, W);

  // 2a. Certified candidates. The global minimizer is often at a point
  // known in closed form: ω* clamped, the projection's ω, a tangency turn
  // rate, or the bracket's ends. Evaluate those nodes and bound h from below
  // on every interval between neighbouring nodes (Search::lower_bound: the
  // distance of ω* from the interval, and of v* from the speeds allowed
  // there, with V bounded through the monotone end values of the
  // constraints). If no interval can beat the best node by more than
  // kCostTolerance·(1 + h), the best node is the answer; intervals that
  // fail are bisected up to kMaxCertifyNodes nodes, then the robust search
  // below takes over. Needs every near constraint preprocessed.
  bool certified = false;
  if (overflow.empty() && dt > 0.0) {
    struct Node {
      arc::ArcStep step;
      Candidate value;
    };
    std::array<Node, kMaxCertifyNodes> cn;
    int count = 0;
    auto is_new_node = [&](double w) {
      if (!(w >= lo && w <= hi) || count == kMaxCertifyNodes) return false;
      for (int k = 0; k < count; ++k)
        if (cn[k].step.omega == w) return false;
      return true;
    };
    auto push_node = [&](double w) {
      if (!is_new_node(w)) return;
      cn[count].step = arc::make_step(w, dt);
      cn[count].value = search.eval(cn[count].step);
      consider(cn[count].value);
      ++count;
    };
    auto push_evaluated = [&](const arc::ArcStep& step, const Candidate& value) {
      if (is_new_node(step.omega)) cn[count++] = {step, value};
    };
    push_node(lo);
    push_node(hi);
    push_evaluated(wclamp_step, at_wclamp);
    push_evaluated(proj_step, at_proj);
    if (turn_radius_ > 0.0) push_node(0.0);
    constexpr double kTwoPiT = 2.0 * std::numbers::pi;
    for (const NearConstraint& c : near) {
      if (c.frame.delta_pos > std::numbers::pi) push_node((2.0 * c.frame.delta_pos - kTwoPiT) / dt);
      if (c.frame.delta_neg > std::numbers::pi) push_node(-(2.0 * c.frame.delta_neg - kTwoPiT) / dt);
    }
    std::sort(cn.begin(), cn.begin() + count,
              [](const Node& a, const Node& b) { return a.step.omega < b.step.omega; });
    // Intervals [cn[k], cn[k + 1]] still to prove; bisect the first that fails.
    certified = true;
    for (int k = 0; k + 1 < count;) {
      const double bound = search.lower_bound(cn[k].step.omega, cn[k].step, cn[k + 1].step.omega, cn[k + 1].step);
      if (bound >= best.h - kCostTolerance * (1.0 + best.h)) {
        ++k;
        continue;
      }
      const double mid = 0.5 * (cn[k].step.omega + cn[k + 1].step.omega);
      if (count == kMaxCertifyNodes || !(mid > cn[k].step.omega && mid < cn[k + 1].step.omega)) {
        certified = false;
        break;
      }
      for (int j = count; j > k + 1; --j) cn[j] = cn[j - 1];
      cn[k + 1].step = arc::make_step(mid, dt);
      cn[k + 1].value = search.eval(cn[k + 1].step);
      consider(cn[k + 1].value);
      ++count;
    }
    st.certified = certified;
  }

  // 2b. Otherwise the robust search.
  if (!certified) consider(robust_search(search, lo, hi, wclamp, proj.y(), near, dt, wstar, W, turn_radius_));

  // 3. Exact admissibility of the chosen input.
  double v = best.v;
  double w = best.omega;
  const arc::ArcStep step = arc::make_step(w, dt);
  auto lower_to = [&v](double m, double g) {
    if (v * m <= g) return;
    v = g / m;
    while (v > 0.0 && v * m > g) v = std::nextafter(v, 0.0);
  };
  for (const NearConstraint& c : near) lower_to(arc::unit_arc_support(step, c.frame), c.growth);
  for (const PathConstraint& c : overflow) {
    if (c.allowed_growth >= reach) continue;
    lower_to(arc::unit_arc_support(step, arc::make_frame(hc, hs, c.normal)), std::max(0.0, c.allowed_growth));
  }
  st.evaluations += search.evaluations();
  if (v < turn_radius_ * std::abs(w)) return result(0.0, 0.0, false);
  return result(v, w, false);
}

}  // namespace viabot
