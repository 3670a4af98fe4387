"""Unicycle and CarLike: closed forms, projection, path support, the command."""
import math

import numpy as np
import pytest

import viabot
from viabot import CarLike, Unicycle


def test_unicycle_parameters_and_input_set():
    m = Unicycle(0.2, 2.0)
    assert m.type_name == "unicycle" and m.state_size == 3 and m.input_size == 2
    assert m.v_max == 0.2 and m.omega_bound == 1.0 and m.w_scale == 0.5 and m.turn_radius == 0.0
    u = m.input_set
    assert u.contains([0.1, 0.9]) and not u.contains([0.1, 1.1])
    assert m.max_speed == 0.2


def test_unicycle_velocity_and_exact_arc():
    m = Unicycle(1.0, 4.0)
    q = np.array([1.0, 2.0, 0.3])
    np.testing.assert_allclose(m.velocity(q, [0.5, 0.2]), [0.5 * math.cos(0.3), 0.5 * math.sin(0.3), 0.2])
    np.testing.assert_array_equal(m.velocity(q, m.stop_input(q)), [0, 0, 0])
    # Straight segment.
    np.testing.assert_allclose(m.advance(q, [0.5, 0.0], 2.0), [1 + math.cos(0.3), 2 + math.sin(0.3), 0.3], atol=1e-15)
    # A quarter circle of radius v/w = 0.5 from the origin heading +x ends at (0.5, 0.5), heading pi/2.
    end = m.advance([0, 0, 0], [0.5, 1.0], math.pi / 2)
    np.testing.assert_allclose(end, [0.5, 0.5, math.pi / 2], atol=1e-15)


def test_rollout_equals_repeated_advance():
    m = Unicycle(0.3, 2.0)
    inputs = np.array([[0.1, 0.5], [0.3, -1.0], [0.0, 0.2], [0.2, 0.0]])
    states = m.rollout([0.1, -0.2, 3.0], inputs, 0.1)
    assert states.shape == (5, 3)
    q = np.array([0.1, -0.2, 3.0])
    for k, u in enumerate(inputs):
        q = m.advance(q, u, 0.1)
        np.testing.assert_array_equal(states[k + 1], q)
    assert -math.pi < states[2, 2] <= math.pi  # theta wrapped


def test_project_velocity_is_clamping_for_the_box():
    m = Unicycle(0.1, 1.0)
    q = np.array([0.0, 0.0, 0.0])
    np.testing.assert_array_equal(m.project_velocity(q, [1.0, 0.0, 3.0]), [0.1, 0.5])
    np.testing.assert_array_equal(m.project_velocity(q, [-1.0, 0.0, -0.2]), [0.0, -0.2])
    # Sideways velocity cannot be followed: only its forward part counts.
    np.testing.assert_allclose(m.project_velocity([0, 0, math.pi / 2], [0.05, 0.05, 0.0]), [0.05, 0.0], atol=1e-17)


def test_path_support_closed_forms():
    m = Unicycle(1.0, 4.0)
    q = [0.0, 0.0, 0.0]
    # Straight ahead along the normal: support = v*dt.
    assert m.path_support(q, [0.5, 0.0], 1.0, [1, 0]) == pytest.approx(0.5)
    # A half circle (w*dt = pi) of radius 0.5 turning left reaches y = 1 = 2r.
    assert m.path_support(q, [0.5, 1.0], math.pi, [0, 1]) == pytest.approx(1.0)
    # Moving away from the normal: 0 (s = 0 counts).
    assert m.path_support(q, [0.5, 0.0], 1.0, [-1, 0]) == 0.0


def test_nearest_admissible_input():
    m = Unicycle(0.1, 1.0)
    q = [0.0, 0.0, 0.0]
    free = m.nearest_admissible_input(q, [0.1, 0.0, 0.0], 0.1)
    assert free.is_projection and free.cost == pytest.approx(0.0)
    np.testing.assert_array_equal(free.u, [0.1, 0.0])
    # A wall 0.005 m ahead: the held step may grow x by at most 0.005.
    limited = m.nearest_admissible_input(q, [0.1, 0.0, 0.0], 0.1, [[1.0, 0.0, 0.005]])
    assert not limited.is_projection
    assert m.path_support(q, limited.u, 0.1, [1, 0]) <= 0.005
    assert limited.u[0] == pytest.approx(0.05, rel=1e-9)


def test_stabilizer_rotates_then_drives():
    m = Unicycle(0.1, 1.0)
    u, driving = m.stabilizing_input([0, 0, 0], [0, 1])  # target to the left, not aligned
    assert u[0] == 0.0 and u[1] > 0 and not driving
    u, driving = m.stabilizing_input([0, 0, 0], [1, 0])  # aligned
    assert u[0] > 0 and driving
    assert m.min_reachable_radius(0.01) == pytest.approx(2 * 0.1 * 0.01, rel=1e-6)


def test_car_like():
    c = CarLike(0.2, 0.5)
    assert c.type_name == "car" and c.r_min == 0.5 and c.turn_radius == 0.5
    assert c.contains_input([0.2, 0.4]) and not c.contains_input([0.1, 0.4])
    # Turning in place is not in U: the projection of a pure turn is on the triangle's edge.
    u = c.project_velocity([0, 0, 0], [0.0, 0.0, 1.0])
    assert c.contains_input(u) and abs(u[1]) <= u[0] / 0.5 + 1e-15
    np.testing.assert_allclose(c.project_input(0.0, 1.0), u, atol=1e-15)
    end = c.advance([0, 0, 0], [0.2, 0.4], math.pi / 0.4)  # half circle of radius 0.5
    np.testing.assert_allclose(end[:2], [0.0, 1.0], atol=1e-14)
    r = c.nearest_admissible_input([0, 0, 0], [0.2, 0.0, 0.0], 0.1, [[1, 0, 0.01]])
    assert c.path_support([0, 0, 0], r.u, 0.1, [1, 0]) <= 0.01


def test_model_errors():
    with pytest.raises(viabot.ModelError, match=r"unicycle: parameter v_max = -1 is not allowed; it must be"):
        Unicycle(-1.0, 1.0)
    with pytest.raises(viabot.ModelError, match=r"car: parameter r_min = 0 is not allowed"):
        CarLike(0.1, 0.0)
    with pytest.raises(viabot.InputError, match=r"advance: u must be a 1-D array of 2 numbers, got shape \(3,\)"):
        Unicycle().advance([0, 0, 0], [1, 2, 3], 0.1)
    with pytest.raises(viabot.InputError, match="constraint row 0 must have a finite non-zero normal"):
        Unicycle().nearest_admissible_input([0, 0, 0], [0, 0, 0], 0.1, [[0, 0, 1]])
    # States, inputs and periods that are not finite, and negative periods,
    # are refused by name instead of turned into NaNs.
    with pytest.raises(viabot.InputError, match=r"advance: q must be finite \(no NaN or infinity\)"):
        Unicycle().advance([0, 0, math.nan], [0.1, 0.1], 0.1)
    with pytest.raises(viabot.InputError, match=r"advance: u must be finite"):
        Unicycle().advance([0, 0, 0], [math.inf, 0.1], 0.1)
    with pytest.raises(viabot.InputError, match=r"advance: dt must be a finite number >= 0 s \(got -0.1\)"):
        Unicycle().advance([0, 0, 0], [0.1, 0.1], -0.1)
    with pytest.raises(viabot.InputError, match=r"rollout: inputs must be finite"):
        Unicycle().rollout([0, 0, 0], [[0.1, 0.0], [math.nan, 0.0]], 0.1)
    with pytest.raises(viabot.InputError, match=r"nearest_admissible_input: dt must be a finite number >= 0 s"):
        Unicycle().nearest_admissible_input([0, 0, 0], [0, 0, 0], math.nan)


@pytest.mark.parametrize("model", [Unicycle(0.1, 1.0), CarLike(0.2, 0.5)], ids=["unicycle", "car"])
def test_helper_arguments_are_refused_by_name_instead_of_giving_nan(model):
    # Each of these returned NaN (or, for a negative period, a negative
    # radius; for a zero normal, a support of 0) instead of raising.
    for dt in (math.nan, -1.0, 0.0, math.inf):
        with pytest.raises(viabot.InputError, match=r"min_reachable_radius: dt must be a finite number > 0 s"):
            model.min_reachable_radius(dt)
    assert model.min_reachable_radius(0.01) > 0
    for v, w in ((math.nan, 0.0), (0.0, math.inf), (-math.inf, 0.0)):
        with pytest.raises(viabot.InputError, match=r"project_input: (v|w) must be finite \(no NaN or infinity\)"):
            model.project_input(v, w)
    q, u = [0, 0, 0], [0.1, 0.0]
    for normal in ([math.nan, 0.0], [0.0, 0.0], [2.0, 0.0], [0.6, 0.79]):
        with pytest.raises(viabot.InputError, match=r"path_support: normal must be a unit vector \(finite, with "
                                                    r"\|normal\| = 1 within 1e-09\), got \("):
            model.path_support(q, u, 1.0, normal)
    assert model.path_support(q, u, 1.0, [0.6, 0.8]) == pytest.approx(0.06)
    for target, velocity in (([math.nan, 0.0], [0.0, 0.0]), ([1.0, 0.0], [math.nan, 0.0]), ([math.inf, 0], [0, 0])):
        with pytest.raises(viabot.InputError, match=r"stabilizing_input: target(_velocity)? must be finite"):
            model.stabilizing_input(q, target, velocity)
    u_stab, _ = model.stabilizing_input(q, [1.0, 0.0], [0.0, 0.0], 0.1)
    assert np.all(np.isfinite(u_stab))
