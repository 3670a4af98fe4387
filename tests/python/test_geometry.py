"""Polytope: construction, queries, projection, cones, intersections."""
import math

import numpy as np
import pytest

import viabot
from viabot import Polytope

from conftest import case_seed


def test_box_rows_and_membership():
    p = Polytope.box([0, 0], [2, 1])
    assert p.dim == 2 and p.num_facets == 4
    np.testing.assert_array_equal(p.A, [[1, 0], [-1, 0], [0, 1], [0, -1]])
    np.testing.assert_array_equal(p.b, [2, 0, 1, 0])
    assert p.contains([1, 0.5]) and not p.contains([3, 0.5])
    assert p.max_violation([3, 0.5]) == 1.0
    assert p.max_violation([1, 0.5]) == -0.5
    np.testing.assert_array_equal(p.max_violation_many([[3, 0.5], [1, 0.5]]), [1.0, -0.5])
    assert p.contains([2 + 1e-3, 0.5], tol=1e-2)


def test_whole_space_and_halfspaces_are_normalized():
    w = Polytope(3)
    assert w.is_whole_space and w.dim == 3 and w.max_violation([1, 2, 3]) == -math.inf
    h = Polytope.from_halfspaces([[3.0, 4.0]], [10.0])
    np.testing.assert_allclose(h.A, [[0.6, 0.8]])
    assert h.b[0] == pytest.approx(2.0)
    assert not h.is_bounded()
    assert h.chebyshev_ball().radius == math.inf


def test_halfplanes_and_hull_agree_on_a_square():
    a = Polytope.from_halfplanes([[1, 0, 1], [-1, 0, 1], [0, 1, 1], [0, -1, 1]])
    b = Polytope.convex_hull([[-1, -1], [1, -1], [1, 1], [-1, 1], [0, 0]])
    for y in ([3, 0.5], [-2, -2], [0.2, 0.3]):
        np.testing.assert_allclose(a.project(y), b.project(y), atol=1e-15)
    v = b.vertices_2d()
    assert v.shape == (4, 2)
    assert {tuple(r) for r in np.round(v, 12)} == {(-1, -1), (1, -1), (1, 1), (-1, 1)}


def test_regular_polygon_vertices_match_the_formula():
    p = Polytope.regular_polygon(15, 0.3, center=[0.1, -0.2], rotation=0.25)
    v = p.vertices_2d()
    assert v.shape == (15, 2)
    k = np.arange(15)
    a = 2 * math.pi * k / 15 + 0.25
    expected = np.stack([0.1 + 0.3 * np.cos(a), -0.2 + 0.3 * np.sin(a)], axis=1)
    # Same set of points (the vertex order may start elsewhere).
    for e in expected:
        assert np.min(np.linalg.norm(v - e, axis=1)) < 1e-12


def test_projection_onto_a_box_is_clamping():
    p = Polytope.box([-1, -2], [1, 2])
    rng = np.random.default_rng(case_seed(7))
    y = rng.uniform(-5, 5, size=(200, 2))
    got = p.project_many(y)
    np.testing.assert_array_equal(got, np.clip(y, [-1, -2], [1, 2]))
    for row, g in zip(y[:20], got[:20]):
        np.testing.assert_array_equal(p.project(row), g)
    assert p.distance([4, 0]) == 3.0


def test_a_point_that_is_not_finite_is_in_no_set():
    p = Polytope.box([0, 0], [1, 1])
    for x in ([math.nan, 0.5], [0.5, math.inf]):
        assert not p.contains(x)
        assert math.isnan(p.max_violation(x))
        with pytest.raises(viabot.GeometryError, match=r"must be finite \(no NaN or infinity\)"):
            p.project(x)
    assert not Polytope.whole_space(2).contains([math.nan, 0])


def test_projection_kkt_certificate():
    p = Polytope.regular_polygon(7, 1.0)
    y = np.array([2.0, 1.5])
    x, active, mult = p.project_with_multipliers(y)
    assert isinstance(active, list) and len(active) == len(mult) >= 1
    residual = x - y + sum(m * p.A[i] for i, m in zip(active, mult))
    assert np.max(np.abs(residual)) < 1e-14
    assert np.all(mult >= 0)
    for i in active:
        assert abs(p.A[i] @ x - p.b[i]) < 1e-14


def test_tangent_cone_and_active_facets_at_a_vertex():
    p = Polytope.box([0, 0], [1, 1])
    assert p.active_facets([1, 1]) == [0, 2]
    cone = p.tangent_cone([1, 1])
    assert cone.num_facets == 2
    assert cone.contains([-1, -1]) and not cone.contains([0.1, -1])
    assert p.tangent_cone([0.5, 0.5]).is_whole_space


def test_intersection_is_canonical_and_empty_detection():
    a = Polytope.box([0, 0], [2, 2])
    b = Polytope.box([1, 1], [3, 3])
    assert a.intersect(b) == b.intersect(a)
    assert (a & b) == a.intersect(b)
    ball = (a & b).chebyshev_ball()
    np.testing.assert_allclose(ball.center, [1.5, 1.5])
    assert ball.radius == pytest.approx(0.5)
    center, radius = ball
    assert radius == ball.radius
    far = Polytope.box([5, 5], [6, 6])
    assert (a & far).is_empty()
    assert (a & far).chebyshev_ball().radius < 0
    assert not Polytope.box([0, 0], [0, 1]).is_empty()  # zero width is not empty
    with pytest.raises(viabot.GeometryError):
        (a & far).project([0, 0])


def test_containment_redundancy_and_clipping():
    big = Polytope.box([0, 0], [4, 4])
    small = Polytope.box([1, 1], [2, 2])
    assert big.contains(small) and not small.contains(big)
    redundant = Polytope.from_halfplanes([[1, 0, 1], [1, 0, 5], [-1, 0, 1], [0, 1, 1], [0, -1, 1]])
    assert redundant.without_redundant().num_facets == 4
    half = Polytope.from_halfplanes([[1, 0, 0]])
    clipped = half.vertices_2d(Polytope.box([-1, -1], [1, 1]))
    assert clipped.shape == (4, 2) and np.max(clipped[:, 0]) == 0.0
    with pytest.raises(viabot.GeometryError):
        half.vertices_2d()


def test_pickle_round_trip():
    import pickle
    p = Polytope.regular_polygon(5, 1.0)
    assert pickle.loads(pickle.dumps(p)) == p
    assert pickle.loads(pickle.dumps(Polytope(2))).is_whole_space


def test_errors_carry_the_cpp_messages():
    with pytest.raises(viabot.GeometryError, match="row 1 has a zero normal") as e:
        Polytope.from_halfplanes([[1, 0, 1], [0, 0, 1]])
    assert isinstance(e.value, ValueError) and isinstance(e.value, viabot.InputError)
    with pytest.raises(viabot.GeometryError, match="collinear"):
        Polytope.convex_hull([[0, 0], [1, 1], [2, 2]])
    with pytest.raises(viabot.GeometryError):
        Polytope.box([0, 0], [float("nan"), 1])
    with pytest.raises(viabot.InputError, match=r"Polytope.project: y must be a 1-D array of 2 numbers, got shape \(3,\)"):
        Polytope.box([0, 0], [1, 1]).project([1, 2, 3])
    with pytest.raises(viabot.InputError, match=r"rows must be a 2-D array with 3 columns, got shape \(1, 2\)"):
        Polytope.from_halfplanes([[1, 0]])


def test_equality_with_other_types_is_false_not_a_type_error():
    # __eq__ returns NotImplemented for other types, so Python falls back to
    # identity: == is False, != is True, and `in` works on mixed lists.
    p = Polytope.box([0, 0], [1, 1])
    w = viabot.TimeWindow(0, 1)
    for x in (p, w):
        assert (x == None) is False and (x != None) is True  # noqa: E711
        assert (x == "box") is False and (None == x) is False  # noqa: E711
        assert x in [None, 3, x] and None not in [x]
    assert (w == (0, 1)) is False  # a TimeWindow iterates as a pair, but is not one
    assert (p == w) is False and (w == p) is False
    # Same type: the value, as before.
    assert p == Polytope.box([0, 0], [1, 1]) and p != Polytope.box([0, 0], [1, 2])
    assert w == viabot.TimeWindow(0, 1) and w != viabot.TimeWindow(0, 2)
    # Neither is hashable (a TimeWindow is mutable; a Polytope has no hash
    # that agrees with its ==), as before.
    for x in (p, w):
        with pytest.raises(TypeError, match="unhashable"):
            hash(x)


def test_a_tolerance_must_be_a_finite_number_at_least_zero():
    # A NaN tolerance made every comparison false: tangent_cone() gave the
    # whole plane at a vertex, contains() said no for the centre and yes for
    # any set; a negative one shrinks the set, an infinite one makes it R^n.
    p = Polytope.box([0, 0], [1, 1])
    calls = {
        "Polytope.contains: tol": lambda tol: p.contains([0.5, 0.5], tol=tol),
        "Polytope.contains: tol ": lambda tol: p.contains(Polytope.box([0, 0], [2, 2]), tol=tol),
        "Polytope.tangent_cone: tol": lambda tol: p.tangent_cone([1, 1], tol=tol),
        "Polytope.active_facets: tol": lambda tol: p.active_facets([1, 1], tol=tol),
    }
    for name, call in calls.items():
        name = name.strip()
        for bad in (math.nan, -1e-9, math.inf, -math.inf):
            with pytest.raises(viabot.InputError, match=rf"{name} = .* is not allowed; it must be a finite number >= 0"):
                call(bad)
        with pytest.raises(viabot.InputError, match=rf"{name} must be a number"):
            call("0.1")
        call(0.0)
        call(1)  # a whole number is a number
        call(None)  # the default
    assert p.active_facets([1, 1], tol=0.0) == [0, 2]
    assert p.contains([1.05, 0.5], tol=0.1) and not p.contains([1.05, 0.5])


def test_pickle_round_trip_is_bit_for_bit():
    import pickle
    for p in (Polytope.from_halfspaces([[1.0, 2.0]], [1.0]), Polytope.from_halfspaces([[3.0, 7.0]], [1.0]),
              Polytope.regular_polygon(7, 0.3), Polytope.convex_hull([[0, 0], [1, 0.3], [0.2, 1]]),
              Polytope.from_halfspaces([[1.0, 0.0, 2.0], [0.0, -3.0, 1.0]], [1.0, 2.0])):
        q = pickle.loads(pickle.dumps(p))
        assert q == p
        assert q.scale == p.scale
    # A state that no Polytope wrote (rows not of unit length) is refused.
    with pytest.raises(viabot.GeometryError, match=r"row 0 .* has a normal of length 5; a stored row's normal has unit"):
        Polytope.__new__(Polytope).__setstate__((np.array([[3.0, 4.0]]), np.array([1.0]), 2))


def test_pickle_round_trip_is_the_same_set_and_refuses_a_malformed_state():
    import pickle
    p = Polytope.from_halfspaces([[3.0, 7.0], [-1.0, 0.5]], [1.0, 2.0])
    q = pickle.loads(pickle.dumps(p))
    np.testing.assert_allclose(q.A, p.A, rtol=0, atol=4e-16)
    np.testing.assert_allclose(q.b, p.b, rtol=0, atol=4e-16)
    assert pickle.loads(pickle.dumps(Polytope(3))).dim == 3
    with pytest.raises(viabot.InputError, match=r"Polytope: a pickled state is \(A, b, dim\)"):
        Polytope.__new__(Polytope).__setstate__(("x",))
