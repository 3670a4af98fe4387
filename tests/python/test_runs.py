"""Whole runs: a scenario in memory, into an output folder, and from objects."""
import csv
import json
import math

import numpy as np
import pytest

import viabot
from viabot import Behavior, Polytope, Unicycle, VelocityProfile as VP


def test_fig4_in_memory(fig4_path):
    spec = viabot.load_scenario(str(fig4_path))
    assert spec.robots == ["robot"] and spec.dt == 0.01 and spec.duration == 40
    assert "arena" in spec.sets and spec.sets["arena"].num_facets == 15
    result = viabot.run_scenario(spec)
    assert result.completed
    r = result.robots["robot"]
    assert set(r) == {"t", "x", "y", "theta", "v", "w", "mode", "behavior"}
    n = spec.samples_per_robot
    assert all(len(r[k]) == n for k in r)
    assert r["t"][0] == 0.0 and r["t"][-1] == pytest.approx(40.0)
    assert r["x"][0] == 0.6 and r["y"][0] == 0.4
    assert r["mode"][0] == 1 and r["mode"][-1] == 0
    assert r["behavior"][0] == "elliptic"
    stats = result.stats["robots"]["robot"]
    assert stats["viability_violations"] == 0 and stats["entries"] >= 1
    assert result.summary["robots"][0]["name"] == "robot"
    assert result.summary["viability_violations"] == 0
    assert stats["time_to_enter"] == result.summary["robots"][0]["time_to_enter"]
    # One shape for a robot's counters, in Python and in summary.json.
    assert stats == result.summary["robots"][0]
    assert "enter" in result.events["kind"]
    assert result.sets and result.sets[0]["role"] == "soft" and isinstance(result.sets[0]["set"], Polytope)
    # Once inside, the robot stays in the arena at every sample.
    arena = spec.sets["arena"]
    k = int(np.argmax(r["mode"] == 0))
    viol = arena.max_violation_many(np.stack([r["x"][k:], r["y"][k:]], axis=1))
    assert np.max(viol) <= 1e-9


def test_fig4_into_a_folder_matches_the_in_memory_run(fig4_path, tmp_path):
    out = tmp_path / "fig4"
    folder = viabot.run_scenario(str(fig4_path), out=out)
    assert folder.folder == str(out) and folder.completed
    summary = json.loads((out / "summary.json").read_text())
    assert summary["completed"] is True
    assert folder.summary["steps"] == summary["steps"]
    with open(out / "trajectory.csv") as f:
        rows = list(csv.DictReader(f))
    mem = viabot.run_scenario(viabot.load_scenario(str(fig4_path))).robots["robot"]
    assert len(rows) == len(mem["t"])
    for i in (0, 1, 1234, len(rows) - 1):
        assert float(rows[i]["x"]) == mem["x"][i] and float(rows[i]["w"]) == mem["w"][i]
        assert rows[i]["mode"] == ("viable" if mem["mode"][i] == 0 else "not_viable")
    # A foreign non-empty folder is refused with the C++ message.
    foreign = tmp_path / "mine"
    foreign.mkdir()
    (foreign / "notes.txt").write_text("keep")
    with pytest.raises(viabot.OutputError, match="not made by viabot"):
        viabot.run_scenario(str(fig4_path), out=foreign)


def test_scenario_errors_have_locations(tmp_path):
    text = "dt: 0.01\nduration: 1\nrobots:\n  - name: r\n    model: {type: unicycle, v_max: -1, w_max: 1}\n    start: [0, 0, 0]\n    behavior: {profile: forward}\n"
    with pytest.raises(viabot.ScenarioError) as e:
        viabot.parse_scenario(text, "bad.yaml")
    err = e.value
    assert isinstance(err, ValueError)
    assert str(err).startswith("bad.yaml:5:")
    assert err.file == "bad.yaml" and err.line == 5 and err.column > 0
    assert "robots[0].model.v_max" in err.message
    with pytest.raises(viabot.ScenarioError, match="missing.yaml: file not found"):
        viabot.load_scenario(str(tmp_path / "missing.yaml"))


def test_parse_scenario_and_run_in_memory():
    text = """
dt: 0.05
duration: 2
sets:
  room: {box: {min: [0, 0], max: [2, 1]}}
behaviors:
  home: {set: room, profile: {goto: {point: [1.5, 0.5], speed: 0.2}}}
robots:
  - name: a
    model: {type: car, v_max: 0.2, r_min: 0.2}
    start: [0.5, 0.5, 0]
    behavior: home
"""
    result = viabot.run_scenario(viabot.parse_scenario(text, "inline.yaml"))
    x = result.robots["a"]["x"]
    assert len(x) == 41 and x[-1] > x[0]
    with pytest.raises(viabot.InputError, match="give out=DIR"):
        viabot.run_scenario(viabot.parse_scenario(text, "inline.yaml"), plot=True)


def test_simulation_from_objects_matches_the_scenario_file(fig4_path):
    arena = Polytope.regular_polygon(15, 0.3, center=[0, 0])
    f = Behavior("forward", soft_set=arena, profile=VP.forward())
    l = Behavior("left", soft_set=arena, profile=VP.turn_left())
    sim = viabot.Simulation(dt=0.01, duration=40, seed=1)
    assert sim.add_robot("robot", Unicycle(0.1, 1.0), [0.6, 0.4, 0.0], viabot.compose([f, l], "elliptic")) == 0
    ours = sim.run().robots["robot"]
    theirs = viabot.run_scenario(str(fig4_path)).robots["robot"]
    for key in ("t", "x", "y", "theta", "v", "w", "mode"):
        np.testing.assert_array_equal(ours[key], theirs[key], err_msg=key)
    with pytest.raises(viabot.InputError, match="runs once"):
        sim.run()


def test_simulation_with_python_profile_obstacles_and_a_follower():
    sim = viabot.Simulation(dt=0.02, duration=6, point_obstacles=[(0.5, 0.0, 0.1)])
    drive = Behavior("drive", profile=VP.callable("east", lambda t, q: np.array([0.1, 0.0, -q[2]])))
    sim.add_robot("leader", Unicycle(0.1, 1.0), [0, 0.0, 0], drive, avoid_obstacles=0.2)
    slot = Polytope.regular_polygon(8, 0.05)
    sim.add_robot("f", Unicycle(0.3, 3.0), [-0.2, 0.2, 0], Behavior("follow"),
                  follow={"leader": "leader", "offset": (-0.1, 0.1), "set": slot})
    result = sim.run()
    assert sim.robots == ["leader", "f"]
    lead = result.robots["leader"]
    d = np.hypot(lead["x"] - 0.5, lead["y"] - 0.0)
    assert np.min(d) >= 0.1 - 1e-9  # never inside the obstacle's safety disk
    assert result.stats["robots"]["leader"]["hard_violations"] == 0
    with pytest.raises(viabot.InputError, match="follows 'nobody'"):
        viabot.Simulation().add_robot("x", Unicycle(), [0, 0, 0], Behavior("b"),
                                      follow={"leader": "nobody", "offset": (0, 0), "set": slot})


def test_simulation_option_errors():
    with pytest.raises(viabot.InputError, match="dt"):
        viabot.Simulation(dt=-1.0)
    # Obstacles and starts are held to the coordinate range, as in files.
    with pytest.raises(viabot.InputError, match=r"point obstacle 0: centre \(nan, 0\) must be finite"):
        viabot.Simulation(point_obstacles=[(math.nan, 0.0, 0.1)])
    with pytest.raises(viabot.InputError, match="point obstacle 0: safety distance must be a finite number >= 0"):
        viabot.Simulation(point_obstacles=[(0.0, 0.0, -0.1)])
    with pytest.raises(viabot.InputError, match=r"start position \(1e\+07, 0\) must lie within \[-1e6, 1e6\]"):
        viabot.Simulation().add_robot("x", Unicycle(), [1e7, 0, 0], Behavior("b"))


def _head_on(avoid_robots):
    """Two robots head-on, each bound for the other's start."""
    sim = viabot.Simulation(dt=0.1, duration=40.0)
    for name, start, goal in (("a", [0.0, 0.0, 0.0], (10.0, 0.0)), ("b", [10.0, 0.0, math.pi], (0.0, 0.0))):
        sim.add_robot(name, Unicycle(1.5, 2.0), start, Behavior(name, profile=VP.go_to(goal, 1.0)),
                      avoid_robots=avoid_robots)
    return sim.run().stats


def test_avoid_robots_gains_from_python():
    # The defaults turn the pair past each other; the three gains at 0 leave
    # the hard set alone, whose rows stop them face to face (2r = 1 m apart).
    passing = _head_on((0.5, 4.0))
    assert all(r["time_to_goal"] is not None for r in passing["robots"].values())
    assert passing["min_robot_separation"] >= 1.0
    frozen = _head_on({"radius": 0.5, "range": 4.0, "pass_gain": 0, "yield_gain": 0, "slide_speed": 0})
    assert all(r["time_to_goal"] is None for r in frozen["robots"].values())
    assert 1.0 <= frozen["min_robot_separation"] < 1.0 + 1e-6
    with pytest.raises(viabot.InputError, match="avoid_robots has an unknown key 'pass'"):
        _head_on({"radius": 0.5, "range": 4.0, "pass": 1})
    with pytest.raises(viabot.InputError, match="avoid_robots needs 'range'"):
        _head_on({"radius": 0.5})
    with pytest.raises(viabot.InputError, match="robot 'a': avoid_robots: yield_gain must be a finite number >= 0"):
        _head_on({"radius": 0.5, "range": 4.0, "yield_gain": -1})
    with pytest.raises(viabot.InputError, match=r"avoid_robots must be \(radius, range\) or a dict \(got 3 numbers\)"):
        _head_on((0.5, 4.0, 1.0))
    with pytest.raises(viabot.InputError, match="avoid_robots must be .* a dict of numbers"):
        _head_on({"radius": "wide", "range": 4.0})


def test_a_path_with_a_nul_is_refused_not_cut_short(fig4_path, tmp_path):
    # The C++ side takes a path up to its first NUL: the file named by the
    # part before it was loaded, or written to, silently. A scenario's name
    # is refused as a file that cannot be read is, a ScenarioError at it.
    path = str(fig4_path) + "\x00junk"
    with pytest.raises(viabot.ScenarioError, match=r"the path contains a NUL character \(at index \d+\)") as e:
        viabot.load_scenario(path)
    assert e.value.file == path and e.value.line == 0 and str(e.value).startswith(path + ": the path")
    with pytest.raises(viabot.ScenarioError, match="the file_name contains a NUL character") as e:
        viabot.parse_scenario("dt: 0.01\n", "a\x00b.yaml")
    assert e.value.file == "a\x00b.yaml"
    with pytest.raises(viabot.InputError, match="parse_scenario: base_directory contains a NUL character"):
        viabot.parse_scenario("dt: 0.01\n", base_directory=str(tmp_path) + "\x00x")
    with pytest.raises(viabot.OutputError, match="run_scenario: the output folder out contains a NUL character"):
        viabot.run_scenario(str(fig4_path), out=str(tmp_path / "run") + "\x00x")
    assert not (tmp_path / "run").exists()


def test_a_message_with_a_nul_reaches_python_whole():
    # YAML's "\0" escape puts a NUL in a value the message quotes; the
    # translator passed the message as a C string, which ended there.
    with pytest.raises(viabot.ScenarioError) as e:
        viabot.parse_scenario('dt: "a\\0b"\n')
    assert e.value.message == 'dt must be a number in [1e-06, 10] s (got the string "a\x00b"; write numbers without quotes)'
    assert str(e.value) == "<string>:1:5: " + e.value.message


def test_follow_entries_of_the_wrong_type_name_the_entry():
    slot = Polytope.regular_polygon(8, 0.05)
    good = {"leader": "l", "offset": (-0.1, 0.1), "set": slot}
    cases = [
        ({"leader": 3}, r"follow\['leader'\] must be the name of a robot \(a str\) \(got int 3\)"),
        ({"set": "x"}, r"follow\['set'\] must be a Polytope \(got str 'x'\)"),
        ({"set": None}, r"follow\['set'\] must be a Polytope \(got NoneType None\)"),
        ({"offset": "ab"}, r"follow\['offset'\] must be \(x, y\), two numbers \(got str 'ab'\)"),
        ({"offset": (1, 2, 3)}, r"follow\['offset'\] must be a 1-D array of 2 numbers, got shape \(3,\)"),
        ({"delay": "x"}, r"follow\['delay'\] must be a number"),
        ({"heading_gain": [1]}, r"follow\['heading_gain'\] must be a number"),
    ]
    for change, message in cases:
        sim = viabot.Simulation()
        sim.add_robot("l", Unicycle(), [0, 0, 0], Behavior("l"))
        with pytest.raises(viabot.InputError, match=r"Simulation.add_robot: robot 'f': " + message):
            sim.add_robot("f", Unicycle(), [0, 0, 0], Behavior("f"), follow={**good, **change})
    sim = viabot.Simulation()
    sim.add_robot("l", Unicycle(), [0, 0, 0], Behavior("l"))
    assert sim.add_robot("f", Unicycle(), [0, 0, 0], Behavior("f"), follow={**good, "delay": 1, "heading_gain": 2.0}) == 1
