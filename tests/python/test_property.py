"""Python and C++ agree on the same seeded random cases.

viabot._testing draws cases with std::mt19937_64 and computes them in C++
only. Here the same cases are drawn from the same seeds with the Python port
of the engine (conftest.MT19937_64), built and computed through the Python
API one call at a time, and compared bit for bit; independent numpy checks
(the projection's optimality, the closed-form arc) make sure the agreement
is about correct numbers.
"""
import math

import numpy as np
import pytest

import viabot
from viabot import _viabot
from viabot import Behavior, BehaviorAutomaton, Polytope, Unicycle, VelocityProfile as VP

from conftest import MT19937_64, case_seed, mix_seed

SEEDS = [case_seed(s) for s in (1, 2, 20240613)]


@pytest.mark.parametrize("seed", [0, 1, 5489, 2**64 - 1])
def test_engine_port_matches_std_mt19937_64(seed):
    ours = MT19937_64(seed)
    theirs = _viabot._testing.mt19937_64(seed, 700)  # past one twist (312)
    assert [ours() for _ in range(700)] == [int(x) for x in theirs]


# tests/support/test_seed.hpp's test_seed(base) with VIABOT_TEST_SEED_OFFSET
# set, printed by the C++ header: the soak's offsets give Python the seeds
# they give C++, so both still draw the same cases.
@pytest.mark.parametrize("offset, base, mixed", [
    (1, 0, 16294208416658607535),
    (1, 20240613, 16358359176289191043),
    (23, 7, 6353848000608806813),
    (23, 2**64 - 1, 8692127510919476739),
    (2**64 - 1, 20240613, 13355678866443769382),
])
def test_seed_mix_matches_the_cpp_header(offset, base, mixed):
    assert mix_seed(base, offset) == mixed


def hull_points(rng):
    k = 3 + rng() % 6
    pts = []
    for _ in range(k):
        x = rng.uniform(-1.0, 1.0)
        y = rng.uniform(-1.0, 1.0)
        pts.append((x, y))
    return pts


def brute_force_projection(p, y):
    """The nearest point of a bounded polygon, by its vertices and edges."""
    v = p.vertices_2d()
    if p.contains(y, 0.0):
        return np.asarray(y, dtype=float)
    best, best_d = None, math.inf
    for i in range(len(v)):
        a, b = v[i], v[(i + 1) % len(v)]
        ab = b - a
        s = np.clip(np.dot(y - a, ab) / np.dot(ab, ab), 0.0, 1.0)
        c = a + s * ab
        d = np.linalg.norm(c - y)
        if d < best_d:
            best, best_d = c, d
    return best


@pytest.mark.parametrize("seed", SEEDS)
def test_projection_agrees_with_cpp_and_with_brute_force(seed):
    count = 150
    ref = _viabot._testing.projection_cases(seed, count)
    rng = MT19937_64(seed)
    for i in range(count):
        p = Polytope.convex_hull(hull_points(rng))
        y = np.array([rng.uniform(-3.0, 3.0), rng.uniform(-3.0, 3.0)])
        assert p == ref["sets"][i], f"seed {seed} case {i}: a different set was drawn"
        np.testing.assert_array_equal(y, ref["points"][i], err_msg=f"seed {seed} case {i}")
        x = p.project(y)
        np.testing.assert_array_equal(x, ref["projections"][i], err_msg=f"seed {seed} case {i}")
        assert p.max_violation(x) == ref["violations"][i]
        # Independent of viabot's algorithm: the nearest point of the polygon.
        bf = brute_force_projection(p, y)
        assert np.linalg.norm(x - bf) <= 1e-12, f"seed {seed} case {i}"
        assert p.max_violation(x) <= 1e-13
    # The bulk method gives the same numbers.
    np.testing.assert_array_equal(
        np.stack([s.project(pt) for s, pt in zip(ref["sets"], ref["points"])]), ref["projections"])


def draw_automaton_case(rng):
    v_max = rng.uniform(0.1, 0.3)
    w_max = rng.uniform(0.5, 2.0)
    facets = 3 + rng() % 10
    radius = rng.uniform(0.2, 0.5)
    cx = rng.uniform(-0.3, 0.3)
    cy = rng.uniform(-0.3, 0.3)
    rotation = rng.uniform(0.0, 2.0 * math.pi)
    a = rng.uniform(0.0, 1.0)
    b = rng.uniform(-1.0, 1.0)
    q = np.array([rng.uniform(-1.0, 1.0), rng.uniform(-1.0, 1.0), rng.uniform(-math.pi, math.pi)])
    model = Unicycle(v_max, w_max)
    beh = Behavior("case", soft_set=Polytope.regular_polygon(facets, radius, [cx, cy], rotation),
                   profile=VP.forward().scaled(a) + VP.turn_left().scaled(b))
    return model, beh, q


def arc_end(q, u, dt):
    """The unicycle's held-input motion, written independently (textbook form)."""
    x, y, th = q
    v, w = u
    if abs(w) < 1e-12:
        return np.array([x + v * dt * math.cos(th), y + v * dt * math.sin(th), th])
    return np.array([x + v / w * (math.sin(th + w * dt) - math.sin(th)),
                     y - v / w * (math.cos(th + w * dt) - math.cos(th)),
                     math.remainder(th + w * dt, 2 * math.pi)])


@pytest.mark.parametrize("seed", SEEDS)
def test_automaton_steps_agree_with_cpp(seed):
    count, steps, dt = 12, 150, 0.05
    ref = _viabot._testing.automaton_cases(seed, count, steps)
    rng = MT19937_64(seed)
    for i in range(count):
        model, beh, q = draw_automaton_case(rng)
        np.testing.assert_array_equal(q, ref["starts"][i], err_msg=f"seed {seed} case {i}")
        auto = BehaviorAutomaton(model, beh, dt)
        auto.reset(0.0, q)
        for k in range(steps):
            r = auto.step(k * dt, q)
            np.testing.assert_array_equal(r.u, ref["inputs"][i, k], err_msg=f"seed {seed} case {i} step {k}")
            assert int(r.mode) == ref["modes"][i, k] and r.status == ref["status"][i, k]
            nxt = model.advance(q, r.u, dt)
            # The textbook form loses digits as w -> 0 (v/w times a difference
            # of sines); allow for its own rounding.
            tol = 1e-12 + (4e-16 * abs(r.u[0] / r.u[1]) if r.u[1] != 0 else 0.0)
            assert np.max(np.abs(nxt - arc_end(q, r.u, dt))) < tol
            # Sampled-data viability: a robot in z0 stays in its set.
            if r.mode == viabot.Mode.VIABLE:
                assert beh.soft_set.max_violation(nxt[:2]) <= 1e-9
            q = nxt
        np.testing.assert_array_equal(q, ref["finals"][i], err_msg=f"seed {seed} case {i}")
        # And the bulk run gives the same again.
        bulk = BehaviorAutomaton(model, beh, dt).run(ref["starts"][i], steps)
        np.testing.assert_array_equal(bulk["u"], ref["inputs"][i])
        np.testing.assert_array_equal(bulk["q"][-1], ref["finals"][i])
