// Polytope bindings (include/viabot/geometry/polytope.hpp).
#include <cmath>
#include <sstream>

#include "common.hpp"
#include "viabot/core/error.hpp"
#include "viabot/core/format.hpp"
#include "viabot/geometry/polytope.hpp"

namespace viabot::python {
namespace {

using Matrix = Polytope::Matrix;

// A "tol" argument: None is the scaled default; anything else must be a
// number, finite and >= 0. A NaN would make every comparison with it false
// (a vertex with no active facet, the centre outside the set), a negative
// one shrinks the set and +inf makes it the whole space.
double tolerance_of(const Polytope& p, const py::object& tol, const char* what) {
  if (tol.is_none()) return scaled_tolerance(p.scale());
  double t = 0.0;
  try {
    t = tol.cast<double>();
  } catch (const py::cast_error&) {
    throw InputError(std::string(what) + " must be a number or None (got " +
                     std::string(py::str(py::type::of(tol).attr("__name__"))) + ")");
  }
  if (!std::isfinite(t) || t < 0.0) {
    throw InputError(std::string(what) + " = " + format_exact(t) +
                     " is not allowed; it must be a finite number >= 0 m, or None for the default "
                     "scaled_tolerance(scale())");
  }
  return t;
}

Vector point(const Polytope& p, const Array& x, const char* what) { return to_vector(x, what, p.dim()); }

py::array_t<double> vertices_array(const std::vector<Vector2>& v) {
  py::array_t<double> out({static_cast<py::ssize_t>(v.size()), py::ssize_t{2}});
  auto r = out.mutable_unchecked<2>();
  for (std::size_t i = 0; i < v.size(); ++i) {
    r(i, 0) = v[i].x();
    r(i, 1) = v[i].y();
  }
  return out;
}

Matrix points_of(const Polytope& p, const Array& X, const char* what) { return to_matrix(X, what, p.dim()); }

}  // namespace

void bind_geometry(py::module_& m) {
  py::class_<Polytope::Ball>(m, "Ball",
                             "The largest ball {x : ||x - center|| <= radius} inside a polytope (Chebyshev ball).")
      .def_property_readonly("center", [](const Polytope::Ball& b) { return to_array(b.center); })
      .def_readonly("radius", &Polytope::Ball::radius)
      .def("__iter__", [](const Polytope::Ball& b) {
        return py::iter(py::make_tuple(to_array(b.center), b.radius));
      })
      .def("__repr__", [](const Polytope::Ball& b) {
        std::ostringstream o;
        o << "Ball(center=[" << b.center.transpose() << "], radius=" << b.radius << ")";
        return o.str();
      });

  py::class_<Polytope>(m, "Polytope", R"doc(
A closed convex polytope in H-representation,

    P = { x in R^n : A x <= b },   A in R^{m x n}, b in R^m,

with every row normalized, ||a_i|| = 1, so that b_i - a_i.x is the Euclidean
distance from x to the i-th facet's supporting hyperplane (positive inside).
m = 0 is the whole space R^n. Unbounded sets are allowed (a half-plane, a
strip, a cone); empty sets and sets with empty interior can be represented
(an intersection may produce them), and is_empty() tells which.

Construction validates: a zero normal, a NaN or Inf, a coordinate beyond
1e6 raises GeometryError naming the row and the value. project() is the exact
Euclidean projection (a finite dual active-set method), not an iterative
approximation. A "tol" argument is absolute (metres), a finite number >= 0
(InputError otherwise); when omitted (None) it is the scaled tolerance
64*eps*max(1, scale()) the rest of viabot uses.

Points are 1-D numpy arrays (or sequences) of dim() numbers; the *_many
methods take a (k, dim()) array and loop in C++.

Pickling keeps the set but not always its bits: unpickling normalizes the
stored rows once more (from_halfspaces), which can move a row by an ulp, so
the copy may compare unequal (==) to the original.
)doc")
      .def(py::init<int>(), py::arg("dim") = 2, "The whole space R^dim (no facets). dim >= 1.")
      .def_static(
          "from_halfspaces",
          [](const Array& A, const Array& b) {
            const Matrix a = to_matrix(A, "Polytope.from_halfspaces: A");
            return Polytope::from_halfspaces(a, to_vector(b, "Polytope.from_halfspaces: b",
                                                          static_cast<int>(a.rows())));
          },
          py::arg("A"), py::arg("b"),
          "{x : A x <= b}. Rows are normalized; a row whose normal is (numerically) zero raises GeometryError "
          "('... row i has a zero normal ...'). Non-finite entries raise. A has as many rows as b has entries.")
      .def_static(
          "from_halfplanes",
          [](const Array& rows) {
            const Matrix r = to_matrix(rows, "Polytope.from_halfplanes: rows", 3);
            std::vector<Eigen::Vector3d> v(static_cast<std::size_t>(r.rows()));
            for (Eigen::Index i = 0; i < r.rows(); ++i) v[i] = r.row(i).transpose();
            return Polytope::from_halfplanes(v);
          },
          py::arg("rows"),
          "For the plane: rows (a1, a2, b) meaning a1 x + a2 y <= b, a (m, 3) array. [] is the whole plane.")
      .def_static("whole_space", &Polytope::whole_space, py::arg("dim"), "The whole space R^dim.")
      .def_static(
          "box",
          [](const Array& lo, const Array& hi) {
            const Vector l = to_vector(lo, "Polytope.box: lo");
            return Polytope::box(l, to_vector(hi, "Polytope.box: hi", static_cast<int>(l.size())));
          },
          py::arg("lo"), py::arg("hi"),
          "The axis-aligned box [lo, hi]; lo <= hi componentwise (lo == hi allowed: a degenerate box). Rows "
          "(e_k, hi_k), (-e_k, -lo_k) for k = 0, 1, ...")
      .def_static(
          "regular_polygon",
          [](int facets, double radius, const Array& center, double rotation) {
            return Polytope::regular_polygon(facets, radius, to_vector2(center, "Polytope.regular_polygon: center"),
                                             rotation);
          },
          py::arg("facets"), py::arg("radius"), py::arg("center") = std::vector<double>{0.0, 0.0},
          py::arg("rotation") = 0.0,
          "The regular polygon inscribed in the circle of `radius` about `center`: vertex k at center + "
          "radius*(cos a_k, sin a_k), a_k = 2*pi*k/facets + rotation. facets >= 3, radius > 0. Facet k joins "
          "vertex k to vertex k+1.")
      .def_static(
          "convex_hull",
          [](const Array& points) {
            const Matrix p = to_matrix(points, "Polytope.convex_hull: points", 2);
            std::vector<Vector2> v(static_cast<std::size_t>(p.rows()));
            for (Eigen::Index i = 0; i < p.rows(); ++i) v[i] = Vector2(p(i, 0), p(i, 1));
            return Polytope::convex_hull(v);
          },
          py::arg("points"),
          "Convex hull of points in the plane, a (k, 2) array. Needs at least three points that are not collinear "
          "(GeometryError 'collinear' otherwise). Duplicates and interior points are dropped. Facets are in "
          "counter-clockwise order of the hull.")
      .def_property_readonly("dim", &Polytope::dim, "n, the dimension of the space.")
      .def_property_readonly("num_facets", &Polytope::num_facets, "m, the number of rows.")
      .def_property_readonly("A", [](const Polytope& p) { return to_array_2d(p.A()); },
                             "The normalized rows a_i, an (m, n) array (a copy).")
      .def_property_readonly("b", [](const Polytope& p) { return to_array(Vector(p.b())); }, "The offsets b_i (a copy).")
      .def_property_readonly("is_whole_space", &Polytope::is_whole_space, "True when there are no facets.")
      .def_property_readonly("scale", &Polytope::scale,
                             "The magnitude of the coordinates this set deals in: max(1, max|b_i|). Tolerances "
                             "scale with it.")
      .def(
          "max_violation",
          [](const Polytope& p, const Array& x) { return p.max_violation(point(p, x, "Polytope.max_violation: x")); },
          py::arg("x"),
          "max_i (a_i.x - b_i): positive outside (the distance past the worst facet), <= 0 inside. -inf for the "
          "whole space.")
      .def(
          "max_violation_many",
          [](const Polytope& p, const Array& X) {
            const Matrix x = points_of(p, X, "Polytope.max_violation_many: points");
            py::array_t<double> out(x.rows());
            for (Eigen::Index i = 0; i < x.rows(); ++i) out.mutable_at(i) = p.max_violation(x.row(i).transpose());
            return out;
          },
          py::arg("points"), "max_violation() of each row of a (k, dim) array, as a (k,) array.")
      .def(
          "contains",
          [](const Polytope& p, const Array& x, const py::object& tol) {
            return p.contains(point(p, x, "Polytope.contains: x"), tolerance_of(p, tol, "Polytope.contains: tol"));
          },
          py::arg("x"), py::arg("tol") = py::none(),
          "max_violation(x) <= tol; tol finite and >= 0 (None: the default).")
      .def(
          "contains",
          [](const Polytope& p, const Polytope& other, const py::object& tol) {
            return p.contains(other, tolerance_of(p, tol, "Polytope.contains: tol"));
          },
          py::arg("other"), py::arg("tol") = py::none(),
          "other is a subset of P within tol: for every row of P, max over `other` of a_i.x <= b_i + tol (one LP "
          "per row; unbounded maxima mean 'not contained'). An empty `other` is contained in everything.")
      .def(
          "project", [](const Polytope& p, const Array& y) { return to_array(p.project(point(p, y, "Polytope.project: y"))); },
          py::arg("y"),
          "Exact Euclidean projection pi(y, P) = argmin_{x in P} ||x - y|| (dual active-set method of Goldfarb "
          "and Idnani). Raises GeometryError if P is empty. Inside P it returns y; the result satisfies "
          "max_violation <= scaled_tolerance(max(scale(), ||pi(y)||_inf)).")
      .def(
          "project_many",
          [](const Polytope& p, const Array& Y) {
            const Matrix y = points_of(p, Y, "Polytope.project_many: points");
            Matrix out(y.rows(), y.cols());
            for (Eigen::Index i = 0; i < y.rows(); ++i) out.row(i) = p.project(y.row(i).transpose()).transpose();
            return to_array_2d(out);
          },
          py::arg("points"), "project() of each row of a (k, dim) array, looped in C++; a (k, dim) array.")
      .def(
          "project_with_multipliers",
          [](const Polytope& p, const Array& y) {
            const auto r = p.project_with_multipliers(point(p, y, "Polytope.project_with_multipliers: y"));
            py::array_t<double> mult(static_cast<py::ssize_t>(r.multipliers.size()));
            for (std::size_t i = 0; i < r.multipliers.size(); ++i) mult.mutable_at(i) = r.multipliers[i];
            return py::make_tuple(to_array(r.point), py::cast(r.active), mult);
          },
          py::arg("y"),
          "The projection with its KKT certificate, as (point, active, multipliers): point - y + sum_k "
          "multipliers[k]*A[active[k]] = 0, multipliers >= 0, the active facets tight at point. The active normals "
          "are linearly independent (at most dim of them).")
      .def(
          "distance", [](const Polytope& p, const Array& y) { return p.distance(point(p, y, "Polytope.distance: y")); },
          py::arg("y"), "Euclidean distance from y to P (0 inside).")
      .def(
          "tangent_cone",
          [](const Polytope& p, const Array& x, const py::object& tol) {
            return p.tangent_cone(point(p, x, "Polytope.tangent_cone: x"),
                                  tolerance_of(p, tol, "Polytope.tangent_cone: tol"));
          },
          py::arg("x"), py::arg("tol") = py::none(),
          "The tangent cone T(x, P) of Def. 4, for x in P: {y : a_i.y <= 0 for every facet with b_i - a_i.x <= "
          "tol}. The whole space at interior points.")
      .def(
          "active_facets",
          [](const Polytope& p, const Array& x, const py::object& tol) {
            return p.active_facets(point(p, x, "Polytope.active_facets: x"),
                                   tolerance_of(p, tol, "Polytope.active_facets: tol"));
          },
          py::arg("x"), py::arg("tol") = py::none(), "Indices of the facets with b_i - a_i.x <= tol.")
      .def("intersect", &Polytope::intersect, py::arg("other"),
           "P and Q: the rows of both, in a canonical (lexicographic) order with exact duplicates removed, so the "
           "result is bit-identical whatever order the operands came in. Dimensions must agree.")
      .def("__and__", &Polytope::intersect)
      .def("is_empty", py::overload_cast<>(&Polytope::is_empty, py::const_),
           "Exact emptiness test: no x satisfies A x <= b + tol (tol at rounding level). A set of zero width (a "
           "segment, a point) is not empty.")
      .def("chebyshev_ball", py::overload_cast<>(&Polytope::chebyshev_ball, py::const_),
           "The largest ball inside P (Chebyshev center), by a linear program. radius < 0 when P is empty (-radius "
           "is the least growth of every b that makes it non-empty), 0 for sets with empty interior, +inf if P "
           "holds arbitrarily large balls; center is then a point of P at distance >= 1 m from every facet.")
      .def("without_redundant", &Polytope::without_redundant,
           "The same set with redundant rows (rows that do not touch the set, and duplicates) removed, remaining "
           "rows in their original order.")
      .def(
          "vertices_2d",
          [](const Polytope& p, const std::optional<Polytope>& clip) {
            return vertices_array(clip ? p.vertices_2d(*clip) : p.vertices_2d());
          },
          py::arg("clip") = py::none(),
          "For dim == 2: the vertices, counter-clockwise and without repeats, as a (k, 2) array. A segment gives 2, "
          "a point 1, an empty set none. Without `clip` the set must be bounded (GeometryError otherwise); with "
          "it, the vertices of P and clip.")
      .def("is_bounded", &Polytope::is_bounded, "True if P is bounded (has no recession direction).")
      .def("to_string", &Polytope::to_string, "Human-readable rows: '{x + 0 y <= 1, ...}'.")
      .def("__repr__", [](const Polytope& p) { return "Polytope(" + p.to_string() + ")"; })
      .def("__eq__", &equal_or_not_implemented<Polytope>, py::arg("other"),
           "Row-wise equality of the stored representation (bit-identical rows), for another Polytope; False for "
           "anything else.")
      // The state is (A, b, dim). Unpickling keeps the stored rows as they
      // are (from_stored_rows()), so pickle.loads(pickle.dumps(p)) == p bit
      // for bit; from_halfspaces() would normalize them again and could
      // move them by an ulp. A state whose rows are not unit normals (not
      // written by a Polytope) is refused with GeometryError.
      .def(py::pickle(
          [](const Polytope& p) { return py::make_tuple(to_array_2d(p.A()), to_array(Vector(p.b())), p.dim()); },
          [](const py::tuple& t) {
            const char* what = "Polytope: a pickled state is (A, b, dim)";
            if (t.size() != 3) throw InputError(std::string(what) + ", got " + std::to_string(t.size()) + " items");
            const int dim = cast_argument<int>(t[2], "Polytope: the pickled dim", "an int");
            const Array a = Array::ensure(t[0]), b = Array::ensure(t[1]);
            if (!a || !b) throw InputError(std::string(what) + " with A and b arrays of numbers");
            if (a.size() == 0) return Polytope(dim);
            const Matrix rows = to_matrix(a, "Polytope: the pickled A", dim);
            return Polytope::from_stored_rows(rows,
                                              to_vector(b, "Polytope: the pickled b", static_cast<int>(rows.rows())));
          }));
}

}  // namespace viabot::python
