"""Python callbacks inside viabot's C++ code: errors, threads, exit."""
import signal
import subprocess
import sys
import textwrap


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
