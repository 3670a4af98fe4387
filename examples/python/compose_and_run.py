#!/usr/bin/python3
"""Compose a behavior, run it, and save a figure.

The paper's Fig. 4 set-up built from objects: the "elliptic" behavior, the
composition of go forward and turn left (Eq. (17)) in a 15-facet polygon of
radius 0.3 m, plus a Python profile that slowly pushes the robot east, and a
point obstacle the robot must keep clear of. The run happens in C++
(Simulation.run); the result comes back as numpy arrays.

    PYTHONPATH=build/python /usr/bin/python3 examples/python/compose_and_run.py --out run.png
"""
import argparse
import math

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import viabot  # noqa: E402
from viabot import Behavior, Polytope, Unicycle, VelocityProfile  # noqa: E402


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", default="compose_and_run.png", help="figure file (PNG)")
    parser.add_argument("--duration", type=float, default=40.0, help="[s]")
    args = parser.parse_args()

    arena = Polytope.regular_polygon(15, 0.3)
    forward = Behavior("forward", soft_set=arena, profile=VelocityProfile.forward())
    left = Behavior("left", soft_set=arena, profile=VelocityProfile.turn_left())

    # A profile written in Python: p(t, q) = (0.02, 0, 0), a gentle push east.
    push = Behavior("push", profile=VelocityProfile.callable("push_east", lambda t, q: np.array([0.02, 0.0, 0.0])))
    behavior = viabot.compose([forward, left, push], "elliptic+push")

    obstacle = (0.1, -0.1, 0.03)  # x, y, safety distance [m]
    sim = viabot.Simulation(dt=0.01, duration=args.duration, point_obstacles=[obstacle])
    sim.add_robot("robot", Unicycle(v_max=0.1, w_max=1.0), [0.6, 0.4, 0.0], behavior, avoid_obstacles=0.05)
    result = sim.run()

    r = result.robots["robot"]
    stats = result.stats["robots"]["robot"]
    fig, ax = plt.subplots(figsize=(6, 6))
    v = arena.vertices_2d()
    ax.fill(v[:, 0], v[:, 1], color="#dde8f5", edgecolor="#3a6ea5", label="viable set C")
    ax.add_patch(plt.Circle(obstacle[:2], obstacle[2], color="#c0392b", alpha=0.4, label="obstacle safety disk"))
    viable = r["mode"] == 0
    ax.plot(r["x"], r["y"], color="#999999", lw=0.6)
    ax.scatter(r["x"][~viable], r["y"][~viable], s=1, color="#e67e22", label="z1 (not viable)")
    ax.scatter(r["x"][viable], r["y"][viable], s=1, color="#27ae60", label="z0 (viable)")
    ax.plot(*r["x"][:1], *r["y"][:1], "ko", label="start")
    ax.set_aspect("equal")
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    ax.set_title("elliptic + push: entered at t = %.2f s, %d viability violations"
                 % (stats["time_to_enter"], stats["viability_violations"]))
    ax.legend(loc="upper left", fontsize=8)
    fig.savefig(args.out, dpi=120)

    clearance = np.hypot(r["x"] - obstacle[0], r["y"] - obstacle[1]) - obstacle[2]
    print("samples %d, time to enter %.3f s, viability violations %d, min obstacle clearance %.4f m -> %s"
          % (len(r["t"]), stats["time_to_enter"], stats["viability_violations"], clearance.min(), args.out))
    if stats["viability_violations"] or stats["hard_violations"] or clearance.min() < -1e-9:
        raise SystemExit("compose_and_run: the run broke a guarantee")
    if not math.isfinite(stats["time_to_enter"]):
        raise SystemExit("compose_and_run: the robot never entered its set")


if __name__ == "__main__":
    main()
