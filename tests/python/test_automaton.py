"""BehaviorAutomaton: one step, statuses, the bulk run."""
import math

import numpy as np
import pytest

import viabot
from viabot import Behavior, BehaviorAutomaton, Mode, Polytope, StepStatus, Unicycle, VelocityProfile as VP


def elliptic():
    arena = Polytope.regular_polygon(15, 0.3)
    f = Behavior("forward", soft_set=arena, profile=VP.forward())
    l = Behavior("left", soft_set=arena, profile=VP.turn_left())
    return viabot.compose([f, l], "elliptic")


def test_step_outside_is_not_viable_and_inside_follows_the_projection():
    model = Unicycle(0.1, 1.0)
    a = BehaviorAutomaton(model, elliptic(), 0.01)
    a.reset(0.0, [0.6, 0.4, 0.0])
    assert a.mode == Mode.NOT_VIABLE
    r = a.step(0.0, [0.6, 0.4, 0.0])
    assert r.mode == Mode.NOT_VIABLE and r.mode.name == "NOT_VIABLE" and int(r.mode) == 1
    assert r.soft_violation > 0 and model.input_set.contains(r.u)
    np.testing.assert_allclose(a.target, [0, 0], atol=1e-12)  # Chebyshev center of the polygon

    a.reset(0.0, [0.0, 0.0, 0.0])
    r = a.step(0.0, [0.0, 0.0, 0.0])
    assert r.mode == Mode.VIABLE and r.status == StepStatus.NONE
    # Deep inside: the command is pi(p, F(q, U)) = clamp of (cos 0, 1) into U.
    np.testing.assert_array_equal(r.u, model.project_velocity([0, 0, 0], [1.0, 0.0, 1.0]))
    d = r.as_dict()
    assert set(d) == {"u", "mode", "status", "event_time", "soft_violation", "hard_violation"}


def test_entering_reports_the_located_crossing_time():
    model = Unicycle(0.1, 1.0)
    b = Behavior("box", soft_set=Polytope.box([0.0, -1.0], [1.0, 1.0]), profile=VP.forward())
    a = BehaviorAutomaton(model, b, 0.1)
    out = a.run([-0.0525, 0.0, 0.0], 20)
    entered = np.nonzero(out["status"] & StepStatus.ENTERED_SET)[0]
    assert len(entered) == 1
    k = entered[0]
    assert out["mode"][k] == 0 and out["mode"][k - 1] == 1
    # Heading +x on y = 0, the held step before the switch is a straight run
    # (w = 0 toward the centre (0.5, 0)): it crosses x = 0 at t_{k-1} - x_{k-1}/v.
    v, w = out["u"][k - 1]
    assert w == 0.0 and v > 0
    crossing = out["t"][k - 1] - out["q"][k - 1, 0] / v
    assert out["t"][k - 1] < crossing <= out["t"][k]
    assert out["event_time"][k] == pytest.approx(crossing, abs=1e-12)


def test_outside_window_stops_the_robot():
    model = Unicycle(0.1, 1.0)
    b = Behavior("short", profile=VP.forward(), window=(0.0, 0.05))
    a = BehaviorAutomaton(model, b, 0.01)
    out = a.run([0, 0, 0], 10)
    late = out["t"][:-1] > 0.05
    assert np.all(out["status"][late] & StepStatus.OUTSIDE_WINDOW)
    np.testing.assert_array_equal(out["u"][late], 0.0)


def test_stuck_is_raised_when_only_the_trivial_trajectory_is_viable():
    model = Unicycle(0.1, 1.0)
    # Heading +x pressed against the wall x <= 0.5, profile straight ahead, no turning wanted.
    b = Behavior("wall", soft_set=Polytope.box([-1, -1], [0.5, 1]), profile=VP.constant([0.1, 0.0, 0.0]))
    a = BehaviorAutomaton(model, b, 0.01, stuck_time=0.1)
    out = a.run([0.5, 0.0, 0.0], 30)
    assert np.any(out["status"] & StepStatus.STUCK)
    assert a.is_stuck


def test_update_sets_jump_is_reported_at_its_time():
    model = Unicycle(0.1, 1.0)
    a = BehaviorAutomaton(model, Behavior("b", soft_set=Polytope.box([-1, -1], [1, 1])), 0.01)
    a.reset(0.0, [0, 0, 0])
    assert a.step(0.0, [0, 0, 0]).mode == Mode.VIABLE
    bits = a.update_sets(Polytope.box([2, 2], [3, 3]), Polytope(2), 0.005)
    assert bits == 0
    r = a.step(0.01, [0, 0, 0])
    assert r.left_set and r.event_time == 0.005 and r.mode == Mode.NOT_VIABLE
    empty = a.update_sets(Polytope.box([2, 2], [3, 3]), Polytope.box([-1, -1], [0, 0]), 0.02)
    assert empty & StepStatus.EMPTY_SET
    a.update_profile(VP.turn_left())
    a.update_window((0, 100))
    assert a.behavior.window.t1 == 100


def test_bulk_run_equals_the_python_loop():
    model = Unicycle(0.1, 1.0)
    beh = elliptic()
    q0 = np.array([0.6, 0.4, 0.0])
    steps = 3000
    bulk = BehaviorAutomaton(model, beh, 0.01).run(q0, steps)
    a = BehaviorAutomaton(model, beh, 0.01)
    a.reset(0.0, q0)
    q = q0
    for k in range(steps):
        t = 0.0 + k * 0.01
        r = a.step(t, q)
        assert bulk["t"][k] == t
        np.testing.assert_array_equal(bulk["q"][k], q)
        np.testing.assert_array_equal(bulk["u"][k], r.u)
        assert bulk["mode"][k] == int(r.mode) and bulk["status"][k] == r.status
        assert bulk["event_time"][k] == r.event_time
        q = model.advance(q, r.u, 0.01)
    np.testing.assert_array_equal(bulk["q"][steps], q)
    assert bulk["q"].shape == (steps + 1, 3) and bulk["u"].shape == (steps, 2)
    # The run enters the set and stays in it.
    first_in = np.argmax(bulk["mode"] == 0)
    assert first_in > 0 and np.all(bulk["mode"][first_in:] == 0)


def test_callable_profile_in_the_automaton_and_its_errors():
    model = Unicycle(0.1, 1.0)
    b = Behavior("py", profile=VP.callable("slow_forward", lambda t, q: np.array([0.05 * math.cos(q[2]), 0.05 * math.sin(q[2]), 0.0])))
    out = BehaviorAutomaton(model, b, 0.1).run([0, 0, 0], 10)
    np.testing.assert_allclose(out["q"][-1], [0.05, 0, 0], atol=1e-15)

    count = [0]

    def fails_later(t, q):
        count[0] += 1
        if t >= 0.5 - 1e-12:
            raise KeyError("profile gave up")
        return np.zeros(3)

    a = BehaviorAutomaton(model, Behavior("f", profile=VP.callable("f", fails_later)), 0.1)
    with pytest.raises(KeyError, match="profile gave up"):
        a.run([0, 0, 0], 100)
    assert count[0] <= 7  # the run stopped at the first error


def test_automaton_errors():
    model = Unicycle(0.1, 1.0)
    thin = Behavior("thin", soft_set=Polytope.regular_polygon(8, 1e-4))
    with pytest.raises(viabot.BehaviorError, match="thin"):
        BehaviorAutomaton(model, thin, 0.01)
    with pytest.raises(viabot.InputError, match="steps = -1 must be >= 0"):
        BehaviorAutomaton(model, Behavior("b"), 0.01).run([0, 0, 0], -1)
    with pytest.raises(viabot.InputError, match=r"BehaviorAutomaton.step: q must be a 1-D array of 3 numbers"):
        BehaviorAutomaton(model, Behavior("b"), 0.01).step(0, [0, 0])
    # A NaN state (a sensor's glitch) is refused, never judged inside the set.
    a = BehaviorAutomaton(model, Behavior("b", soft_set=Polytope.box([-1, -1], [1, 1])), 0.01)
    a.reset(0.0, [0, 0, 0])
    with pytest.raises(viabot.BehaviorError, match="the state must be 3 finite numbers and the time finite"):
        a.step(0.0, [0, math.nan, 0])
    with pytest.raises(viabot.BehaviorError, match="the state must be 3 finite numbers and the time finite"):
        a.reset(math.inf, [0, 0, 0])
    # Steps come every dt: a repeated, earlier or late time is refused with
    # both times; reset() starts the schedule again.
    a.step(0.0, [0, 0, 0])
    for t in (0.0, -0.01, 0.02):
        with pytest.raises(viabot.BehaviorError, match="is not one control period after the previous one at t = 0 s"):
            a.step(t, [0, 0, 0])
    a.step(0.01, [0, 0, 0])
    a.reset(5.0, [0, 0, 0])
    a.step(5.0, [0, 0, 0])
    a.step(5.01, [0, 0, 0])
    # An update the automaton cannot use is refused, not an abort.
    with pytest.raises(viabot.BehaviorError, match="update_sets: the sets must be planar"):
        a.update_sets(Polytope.box([0, 0, 0], [1, 1, 1]), Polytope(2), 5.02)
    with pytest.raises(viabot.BehaviorError, match="update_window: time window"):
        a.update_window((math.nan, 1.0))


def test_a_model_of_none_is_refused_not_dereferenced():
    # pybind11 hands None to a shared_ptr argument as an empty pointer; the
    # automaton would dereference it (a segfault before the check).
    with pytest.raises(viabot.InputError, match="behavior 'b' needs a model"):
        BehaviorAutomaton(None, Behavior("b"), 0.01)
    with pytest.raises(viabot.InputError, match="robot 'r' needs a model"):
        viabot.Simulation().add_robot("r", None, [0, 0, 0], Behavior("b"))
