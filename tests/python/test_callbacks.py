"""Python callbacks inside viabot's C++ code: errors, threads, exit."""
import math
import signal
import subprocess
import sys
import textwrap
import threading
import time

import numpy as np
import pytest

import viabot
from viabot import Behavior, BehaviorAutomaton, Polytope, Unicycle, VelocityProfile as VP


def run_python(code):
    """Runs `code` in a fresh interpreter with the same viabot; returns it done."""
    return subprocess.run([sys.executable, "-c", textwrap.dedent(code)], capture_output=True, text=True, timeout=120)


def test_exit_while_a_daemon_thread_is_inside_a_callback_does_not_abort():
    # At exit CPython ends daemon threads that want the GIL with
    # pthread_exit, a forced unwind through the callback's C++ frames. A
    # catch (...) that swallows it aborts ("FATAL: exception not rethrown").
    # The daemon thread spends nearly all its time in the callback, so each
    # run almost surely exits there; five runs make a miss negligible.
    code = """
        import threading, time
        import numpy as np
        import viabot
        p = viabot.VelocityProfile.callable("spin", lambda t, q: np.zeros(3))
        def spin():
            while True:
                p.evaluate(0.0, [0.0, 0.0, 0.0])
        threading.Thread(target=spin, daemon=True).start()
        time.sleep(0.2)
    """
    for _ in range(5):
        done = run_python(code)
        assert "exception not rethrown" not in done.stderr
        # Not a test of a clean exit: the thread ends without the GIL, and
        # the frames that unwind above the callback (pybind11's argument
        # casters) then drop Python references without it, which can crash
        # the finalising interpreter (SIGSEGV, in about one run in five).
        # That is CPython 3.11's way of ending daemon threads; the abort
        # (SIGABRT) was ours.
        assert done.returncode != -signal.SIGABRT, done.stderr


class Glitch(Exception):
    """A user's own exception type, with a payload that must arrive intact."""

    def __init__(self, payload):
        super().__init__(f"glitch {payload}")
        self.payload = payload


def heading_profile(fail_at):
    """A deterministic profile that raises Glitch once, at the first call at
    time fail_at (None: never); returns the profile and its call log."""
    calls = []

    def f(t, q):
        calls.append(t)
        if fail_at is not None and abs(t - fail_at) < 1e-12 and calls.count(t) == 1:
            raise Glitch(t)
        return np.array([0.08 * math.cos(q[2]), 0.08 * math.sin(q[2]), 0.3])

    return VP.callable("heading", f), calls


def entering_behavior(profile):
    return Behavior("b", soft_set=Polytope.box([-0.5, -0.5], [0.5, 0.5]), profile=profile)


def test_a_step_whose_callback_raises_is_rolled_back_and_can_be_retried():
    # The step at t = 0.02 enters the set (z1 -> z0), so it evaluates the
    # profile right after switching the mode: the raise must undo the switch
    # and leave no schedule behind. The retry at the same t must then give
    # bit for bit what an automaton whose callback never raised gives, and
    # so must every step after it.
    model = Unicycle(0.1, 1.0)
    states = [[-0.6, 0.0, 0.0], [-0.55, 0.0, 0.0], [-0.45, 0.0, 0.0], [-0.4, 0.0, 0.1], [-0.35, 0.01, 0.2]]
    failing_profile, calls = heading_profile(fail_at=0.02)
    reference_profile, _ = heading_profile(fail_at=None)
    failing = BehaviorAutomaton(model, entering_behavior(failing_profile), 0.01)
    reference = BehaviorAutomaton(model, entering_behavior(reference_profile), 0.01)
    for a in (failing, reference):
        a.reset(0.0, states[0])
    for k, q in enumerate(states):
        t = 0.01 * k
        if k == 2:
            mode_before = failing.mode
            with pytest.raises(Glitch, match="glitch 0.02") as e:
                failing.step(t, q)
            assert e.value.payload == 0.02  # the user's exception object itself
            assert failing.mode == mode_before
        ours, theirs = failing.step(t, q), reference.step(t, q)
        assert ours.as_dict().keys() == theirs.as_dict().keys()
        for key, value in theirs.as_dict().items():
            np.testing.assert_array_equal(ours.as_dict()[key], value, err_msg=f"step {k}: {key}")
    assert calls.count(0.02) == 2  # raised once, then the retry


def test_a_bad_return_value_rolls_the_step_back_too():
    model = Unicycle(0.1, 1.0)
    answers = [np.zeros(2)]  # the wrong size first, then a right one
    p = VP.callable("moody", lambda t, q: answers.pop(0) if answers else np.zeros(3))
    a = BehaviorAutomaton(model, Behavior("b", profile=p), 0.01)
    a.reset(0.0, [0, 0, 0])
    with pytest.raises(viabot.InputError, match=r"velocity profile 'moody' returned shape \(2,\)"):
        a.step(0.0, [0, 0, 0])
    np.testing.assert_array_equal(a.step(0.0, [0, 0, 0]).u, [0.0, 0.0])


def test_keyboard_interrupt_and_system_exit_in_a_callback_stay_what_they_are():
    model = Unicycle(0.1, 1.0)

    def raiser(kind):
        def f(*args):
            raise kind("from the callback")
        return f

    for kind in (KeyboardInterrupt, SystemExit):
        p = VP.callable("stop", raiser(kind))
        with pytest.raises(kind, match="from the callback"):
            p.evaluate(0.0, [0, 0, 0])
        a = BehaviorAutomaton(model, Behavior("b", profile=p), 0.01)
        a.reset(0.0, [0, 0, 0])
        with pytest.raises(kind, match="from the callback"):
            a.step(0.0, [0, 0, 0])
        with pytest.raises(kind, match="from the callback"):
            a.run([0, 0, 0], 10)
        with pytest.raises(kind, match="from the callback"):
            viabot.compose([Behavior("f", profile=VP.forward())], "c", g=raiser(kind)).profile.evaluate(0.0, [0, 0, 0])
        sim = viabot.Simulation(dt=0.01, duration=1)
        sim.add_robot("r", model, [0, 0, 0], Behavior("b", profile=p))
        with pytest.raises(kind, match="from the callback"):
            sim.run()


def test_bulk_loops_stop_at_the_first_error_and_raise_it():
    model = Unicycle(0.1, 1.0)
    calls = []

    def fails_from(t, q):
        calls.append(t)
        if t >= 0.05 - 1e-12:
            raise Glitch(len(calls))
        return np.array([0.05, 0.0, 0.0])

    with pytest.raises(Glitch) as e:
        BehaviorAutomaton(model, Behavior("b", profile=VP.callable("f", fails_from)), 0.01).run([0, 0, 0], 100)
    assert e.value.payload == len(calls) == 6
    calls.clear()
    sim = viabot.Simulation(dt=0.01, duration=1)
    sim.add_robot("r", model, [0, 0, 0], Behavior("b", profile=VP.callable("f", fails_from)))
    with pytest.raises(Glitch) as e:
        sim.run()
    assert e.value.payload == len(calls) <= 7  # the run stopped there
    # Two callables in one sum: the first to raise ends the evaluation.
    later = []
    both = VP.callable("a", lambda t, q: (_ for _ in ()).throw(Glitch("a"))) + \
        VP.callable("b", lambda t, q: later.append(t) or np.zeros(3))
    with pytest.raises(Glitch, match="glitch a"):
        both.evaluate(0.0, [0, 0, 0])
    assert later == []


def test_a_callback_raising_on_a_worker_thread_reaches_the_caller():
    # Robots are stepped in blocks of 16 shared out among the threads; with
    # two threads, blocks 1 and 2 are the worker's share, and robot 0 sleeps
    # in its callback so that the calling thread stays in block 0 meanwhile.
    # Those callbacks run on a C++ thread with the GIL released by run():
    # the exception must travel with the C++ exception to the calling thread
    # (a slot per thread would be the worker's), and when two blocks fail,
    # the lowest block's exception is the one raised, whatever the timing.
    main_thread = threading.get_ident()

    def run(failing_robots):
        def profile(t, q):
            robot = round(q[1] * 10)  # each robot keeps its start's y: it only turns in place
            if robot == 0:
                time.sleep(0.005)
            if t >= 0.1 - 1e-12 and robot in failing_robots:
                raise Glitch((robot, threading.get_ident()))
            return np.array([0.0, 0.0, 0.5])

        sim = viabot.Simulation(dt=0.01, duration=0.2)
        sim._sim._set_threads(2, 1)
        for i in range(40):
            sim.add_robot(f"r{i}", Unicycle(0.1, 1.0), [0.0, i / 10, 0.0], Behavior("spin", profile=VP.callable("p", profile)))
        with pytest.raises(Glitch) as e:
            sim.run()
        return e.value.payload

    raised_on = [run(set(range(16, 40))) for _ in range(3)]
    assert all(16 <= robot < 40 for robot, _ in raised_on)
    assert any(thread != main_thread for _, thread in raised_on)
    for _ in range(3):
        assert run({36, 3})[0] == 3
