#!/usr/bin/python3
"""Measures what a per-step Python call costs against the bulk method.

Runs the Fig. 4 behavior (elliptic in a 15-facet polygon, unicycle, dt = 0.01)
for N steps twice: as a Python loop over BehaviorAutomaton.step() and
RobotModel.advance(), and as one BehaviorAutomaton.run() call (the same
numbers, checked). Prints microseconds per step of each and their difference,
the overhead of crossing into Python every step. Not a test: it reads the
clock. Best of --repeat runs.

    PYTHONPATH=build/python /usr/bin/python3 examples/python/step_overhead.py
"""
import argparse
import time

import numpy as np

import viabot
from viabot import Behavior, BehaviorAutomaton, Polytope, Unicycle, VelocityProfile


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--steps", type=int, default=4000)
    parser.add_argument("--repeat", type=int, default=5)
    args = parser.parse_args()
    arena = Polytope.regular_polygon(15, 0.3)
    beh = viabot.compose([Behavior("forward", soft_set=arena, profile=VelocityProfile.forward()),
                          Behavior("left", soft_set=arena, profile=VelocityProfile.turn_left())], "elliptic")
    model = Unicycle(0.1, 1.0)
    q0 = np.array([0.6, 0.4, 0.0])
    dt, n = 0.01, args.steps

    def loop():
        a = BehaviorAutomaton(model, beh, dt)
        a.reset(0.0, q0)
        q = q0
        for k in range(n):
            r = a.step(k * dt, q)
            q = model.advance(q, r.u, dt)
        return q

    def bulk():
        return BehaviorAutomaton(model, beh, dt).run(q0, n)["q"][-1]

    def best(f):
        times = []
        for _ in range(args.repeat):
            t0 = time.perf_counter()
            out = f()
            times.append(time.perf_counter() - t0)
        return min(times) / n * 1e6, out

    t_loop, q_loop = best(loop)
    t_bulk, q_bulk = best(bulk)
    assert np.array_equal(q_loop, q_bulk)
    print("steps %d: Python loop %.2f us/step, bulk run %.2f us/step, per-step Python overhead %.2f us (x%.1f)"
          % (n, t_loop, t_bulk, t_loop - t_bulk, t_loop / t_bulk))


if __name__ == "__main__":
    main()
