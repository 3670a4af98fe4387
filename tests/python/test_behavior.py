"""Profiles (incl. Python callables), behaviors, composition."""
import math

import numpy as np
import pytest

import viabot
from viabot import Behavior, Polytope, VelocityProfile as VP


Q = np.array([0.2, -0.1, 0.7])


def test_builtin_profiles_closed_forms():
    np.testing.assert_allclose(VP.forward().evaluate(0, Q), [math.cos(0.7), math.sin(0.7), 0])
    np.testing.assert_array_equal(VP.turn_left().evaluate(0, Q), [0, 0, 1])
    np.testing.assert_array_equal(VP.constant([0.1, 0.0, 0.2]).evaluate(5.0, Q), [0.1, 0.0, 0.2])
    assert VP().is_zero and VP.zero().is_zero
    np.testing.assert_array_equal(VP()(0, Q), [0, 0, 0])
    g = VP.go_to([1.2, -0.1], 0.3, heading_gain=2.0)
    np.testing.assert_allclose(g.evaluate(0, Q), [0.3, 0.0, 2.0 * (0.0 - 0.7)], atol=1e-16)
    t = VP.track([0.0, 0.1], 0.5, heading_gain=1.0)
    np.testing.assert_allclose(t.evaluate(0, Q), [0.0, 0.1, 0.5 + (math.pi / 2 - 0.7)])


def test_sums_are_canonical_and_scaled():
    a = VP.forward() + VP.turn_left()
    b = VP.sum([VP.turn_left(), VP.forward()])
    np.testing.assert_array_equal(a.evaluate(0, Q), b.evaluate(0, Q))
    assert a.to_string() == b.to_string() == "forward + turn_left"
    assert [t["kind"] for t in a.terms] == ["forward", "turn_left"]
    np.testing.assert_allclose((2.0 * VP.turn_left()).evaluate(0, Q), [0, 0, 2])
    assert (VP.forward() * 0.5).terms[0]["weight"] == 0.5


def test_python_callable_profile():
    calls = []

    def spiral(t, q):
        calls.append((t, q.copy()))
        return np.array([0.0, 0.0, 0.1 * t])

    p = VP.callable("spiral", spiral)
    np.testing.assert_array_equal(p.evaluate(2.0, Q), [0, 0, 0.2])
    assert calls and calls[0][0] == 2.0
    np.testing.assert_array_equal(calls[0][1], Q)
    s = p + VP.forward()
    np.testing.assert_allclose(s.evaluate(1.0, Q), [math.cos(0.7), math.sin(0.7), 0.1])
    assert "callable(spiral)" in s.to_string()


def test_python_callable_errors_propagate():
    def bad(t, q):
        raise RuntimeError("boom in profile")

    with pytest.raises(RuntimeError, match="boom in profile"):
        VP.callable("bad", bad).evaluate(0, Q)
    with pytest.raises(viabot.InputError, match=r"velocity profile 'short' returned shape \(2,\); it must return a 1-D array of 3 numbers"):
        VP.callable("short", lambda t, q: [1.0, 2.0]).evaluate(0, Q)
    with pytest.raises(viabot.InputError, match="returned a non-finite value at index 1"):
        VP.callable("nan", lambda t, q: [0.0, float("nan"), 0.0]).evaluate(0, Q)
    with pytest.raises(viabot.BehaviorError, match="needs a non-empty name"):
        VP.callable("", lambda t, q: q)
    with pytest.raises(viabot.BehaviorError, match="two callable profiles are both named 'f'"):
        VP.callable("f", lambda t, q: q) + VP.callable("f", lambda t, q: q)
    # After an error the next call works again (no stale pending error).
    np.testing.assert_array_equal(VP.callable("ok", lambda t, q: np.zeros(3)).evaluate(0, Q), [0, 0, 0])


def test_behavior_fields_and_validation():
    arena = Polytope.regular_polygon(15, 0.3)
    b = Behavior("forward", soft_set=arena, profile=VP.forward(), window=(0, 10))
    assert b.name == "forward" and b.window.t0 == 0 and b.window.t1 == 10
    assert b.hard_set.is_whole_space and b.viable_set() == arena.intersect(Polytope(2))
    b.window = viabot.TimeWindow(1, 2)
    assert tuple(b.window) == (1, 2)
    with pytest.raises(viabot.BehaviorError, match="'late'"):
        Behavior("late", window=(5, 1))
    ident = viabot.identity_behavior()
    assert ident.profile.is_zero and ident.window.is_unbounded() and ident.soft_set.is_whole_space


def test_compose_with_sum_is_the_papers_elliptic():
    arena = Polytope.regular_polygon(15, 0.3)
    f = Behavior("forward", soft_set=arena, profile=VP.forward())
    l = Behavior("left", soft_set=arena, profile=VP.turn_left(), window=(0, 30))
    e = viabot.compose([f, l], "elliptic")
    e2 = viabot.compose([l, f], "elliptic")
    assert e.name == "elliptic"
    assert e.soft_set == e2.soft_set
    np.testing.assert_array_equal(e.profile.evaluate(0, Q), e2.profile.evaluate(0, Q))
    np.testing.assert_allclose(e.profile.evaluate(0, Q), [math.cos(0.7), math.sin(0.7), 1.0])
    assert tuple(e.window) == (0, 30)


def test_compose_with_a_python_g():
    f = Behavior("forward", profile=VP.forward())
    l = Behavior("left", profile=VP.turn_left())
    seen = []

    def g(P):
        seen.append(P.copy())
        return 0.25 * P[0] + 2.0 * P[1]

    c = viabot.compose([f, l], "weighted", g=g)
    np.testing.assert_allclose(c.profile.evaluate(0, Q), [0.25 * math.cos(0.7), 0.25 * math.sin(0.7), 2.0])
    assert seen[0].shape == (2, 3)
    np.testing.assert_allclose(seen[0][1], [0, 0, 1])


def test_compose_errors_name_the_infeasible_subset():
    a = Behavior("a", soft_set=Polytope.box([0, 0], [1, 1]))
    b = Behavior("b", soft_set=Polytope.box([2, 2], [3, 3]))
    c = Behavior("c")
    with pytest.raises(viabot.BehaviorError,
                       match=r"composition 'abc' has an empty viable set: the sets of behaviors 'a' and 'b' do not intersect"):
        viabot.compose([a, c, b], "abc")
    early = Behavior("early", window=(0, 1))
    late = Behavior("late", window=(2, 3))
    with pytest.raises(viabot.BehaviorError, match="behavior 'late' starts at 2 s but 'early' ends at 1 s"):
        viabot.compose([early, late], "w")
    with pytest.raises(viabot.InputError, match="g is not callable"):
        viabot.compose([a], "x", g=3)


def test_a_window_that_is_not_one_names_the_argument():
    # pybind11's own "Unable to cast Python instance to C++ type" named
    # neither the argument nor what it takes.
    allowed = r"must be a TimeWindow, a pair \(t0, t1\) of numbers or None"
    for bad, shown in (("ab", "str 'ab'"), ((1, 2, 3), r"tuple \(1, 2, 3\)"), ((0, "x"), r"tuple \(0, 'x'\)")):
        with pytest.raises(viabot.InputError, match=rf"Behavior: window {allowed} \(got {shown}\)"):
            Behavior("w", window=bad)
        with pytest.raises(viabot.InputError, match=rf"Behavior.window {allowed}"):
            Behavior("w").window = bad
        a = viabot.BehaviorAutomaton(viabot.Unicycle(), Behavior("w"), 0.01)
        with pytest.raises(viabot.InputError, match=rf"BehaviorAutomaton.update_window: window {allowed}"):
            a.update_window(bad)
    assert tuple(Behavior("w", window=[1, 2]).window) == (1, 2)  # any pair of numbers
