// Unit tests of every Polytope constructor and operation (projection,
// LP-based queries: see the other test files) and of every error message.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstring>
#include <functional>
#include <optional>
#include <random>
#include <set>
#include <string>
#include <thread>
#include <limits>
#include <numbers>
#include <vector>

#include "random_sets.hpp"
#include "support/test_seed.hpp"
#include "support/uniform_draws.hpp"
#include "viabot/core/error.hpp"
#include "viabot/core/format.hpp"
#include "viabot/geometry/polytope.hpp"

namespace viabot {
namespace {

using M = Polytope::Matrix;

M rows(std::initializer_list<std::initializer_list<double>> r) {
  M A(static_cast<int>(r.size()), static_cast<int>(r.begin()->size()));
  int i = 0;
  for (const auto& row : r) {
    int k = 0;
    for (double v : row) A(i, k++) = v;
    ++i;
  }
  return A;
}
Vector vec(std::initializer_list<double> v) {
  Vector out(static_cast<int>(v.size()));
  int i = 0;
  for (double x : v) out[i++] = x;
  return out;
}

// Expects a GeometryError whose message contains every one of `parts`.
template <class F>
void expect_error(F&& f, std::initializer_list<const char*> parts) {
  try {
    f();
    ADD_FAILURE() << "no GeometryError thrown";
  } catch (const GeometryError& e) {
    for (const char* p : parts) EXPECT_NE(std::string(e.what()).find(p), std::string::npos)
        << "message: " << e.what() << "\nmissing: " << p;
  }
}

TEST(Polytope, DefaultIsWholePlane) {
  const Polytope P;
  EXPECT_EQ(P.dim(), 2);
  EXPECT_EQ(P.num_facets(), 0);
  EXPECT_TRUE(P.is_whole_space());
  EXPECT_EQ(P.max_violation(Vector2(1e5, -3)), -std::numeric_limits<double>::infinity());
  EXPECT_TRUE(P.contains(Vector2(7, 7), 0.0));
  EXPECT_EQ(P.scale(), 1.0);
  EXPECT_EQ(P.to_string(), "{whole R^2}");
}

// A point with a NaN or an infinity is in no set: the maximum over the rows
// once dropped a NaN row (std::max keeps its first argument) and called a
// NaN point inside a box, 2-D and n-D alike. The queries that must give a
// point or a set of facets refuse it instead.
TEST(Polytope, APointThatIsNotFiniteIsInNoSetAndHasNoProjection) {
  const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
  const Polytope box = Polytope::box(Vector2(0, 0), Vector2(1, 1));
  const Polytope cube = Polytope::box(Vector::Zero(3), Vector::Ones(3));
  for (const Vector2& x : {Vector2(nan, 0.5), Vector2(0.5, nan), Vector2(inf, 0.5), Vector2(-inf, -inf)}) {
    for (const Polytope* set : {&box, static_cast<const Polytope*>(nullptr)}) {
      const Polytope whole;
      const Polytope& P = set != nullptr ? *set : whole;
      EXPECT_TRUE(std::isnan(P.max_violation(x))) << P.to_string() << " at " << x.transpose();
      EXPECT_FALSE(P.contains(x, 1e9)) << P.to_string() << " at " << x.transpose();
      for (const auto& query : std::vector<std::function<void()>>{
               [&] { P.project(x); }, [&] { P.project_2d(x); }, [&] { P.distance(x); },
               [&] { P.project_with_multipliers(x); }, [&] { P.active_facets(x, 1e-9); },
               [&] { P.tangent_cone(x, 1e-9); }}) {
        try {
          query();
          ADD_FAILURE() << "no error for " << x.transpose() << " in " << P.to_string();
        } catch (const GeometryError& e) {
          EXPECT_NE(std::string(e.what()).find("must be finite (no NaN or infinity)"), std::string::npos) << e.what();
        }
      }
    }
  }
  Vector y = Vector::Constant(3, 0.5);
  y[1] = nan;
  EXPECT_TRUE(std::isnan(cube.max_violation(y)));
  EXPECT_FALSE(cube.contains(y, 1e9));
  EXPECT_THROW(cube.project(y), GeometryError);
  // Finite points are answered as before.
  EXPECT_EQ(box.max_violation(Vector2(0.5, 0.25)), -0.25);
  EXPECT_EQ(box.project(Vector2(2, 0.5)), Vector2(1, 0.5));
}

TEST(Polytope, WholeSpaceOfAnyDimension) {
  const Polytope P = Polytope::whole_space(5);
  EXPECT_EQ(P.dim(), 5);
  EXPECT_TRUE(P.is_whole_space());
  EXPECT_EQ(P.project(Vector::Ones(5)), Vector::Ones(5));
  expect_error([] { Polytope::whole_space(0); }, {"dimension 0", "dim >= 1"});
  expect_error([] { Polytope(-1); }, {"dimension -1"});
}

TEST(Polytope, FromHalfspacesNormalizesRows) {
  const Polytope P = Polytope::from_halfspaces(rows({{3, 4}, {0, -2}}), vec({10, 4}));
  EXPECT_EQ(P.A()(0, 0), 0.6);
  EXPECT_EQ(P.A()(0, 1), 0.8);
  EXPECT_EQ(P.b()[0], 2.0);
  EXPECT_EQ(P.A()(1, 1), -1.0);
  EXPECT_EQ(P.b()[1], 2.0);
  EXPECT_EQ(P.scale(), 2.0);
  for (int i = 0; i < P.num_facets(); ++i) EXPECT_NEAR(P.A().row(i).norm(), 1.0, 1e-15);
}

// Stored rows read back are the polytope, bit for bit, where normalizing
// them again is not: over 3000 random sets of every kind (hulls, polygons,
// half-spaces in 1 … 3 dimensions, rows of any magnitude normalized), and
// from_halfspaces() of the same rows differs for some of them, which is
// why from_stored_rows() exists. What is not a stored row is refused.
TEST(Polytope, StoredRowsReadBackBitForBit) {
  test::Rng rng(20261223);
  int renormalized_differs = 0;
  for (int c = 0; c < 3000; ++c) {
    const int n = 1 + c % 3;
    const Polytope p = test::random_mixed_set(rng, n);
    const Polytope q = Polytope::from_stored_rows(p.A(), p.b());
    ASSERT_EQ(q, p) << c;
    ASSERT_EQ(q.scale(), p.scale()) << c;
    ASSERT_EQ(q.dim(), p.dim()) << c;
    if (p.num_facets() > 0 && !(Polytope::from_halfspaces(p.A(), p.b()) == p)) ++renormalized_differs;
  }
  EXPECT_GT(renormalized_differs, 0);
  const Polytope odd = Polytope::from_halfspaces(rows({{3, 7}}), vec({1}));
  EXPECT_EQ(Polytope::from_stored_rows(odd.A(), odd.b()), odd);
  EXPECT_FALSE(std::signbit(Polytope::from_stored_rows(rows({{-0.0, 1}}), vec({-0.0})).A()(0, 0)));
  EXPECT_EQ(Polytope::from_stored_rows(Polytope::Matrix(0, 3), Vector(0)), Polytope::whole_space(3));

  auto message = [](const Polytope::Matrix& A, const Vector& b) {
    try {
      (void)Polytope::from_stored_rows(A, b);
    } catch (const GeometryError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(message(rows({{1, 0}, {0, 2}}), vec({1, 1})),
            "Polytope::from_stored_rows: row 1 (a = (0, 2), b = 1) has a normal of length 2; a stored row's normal "
            "has unit length (use from_halfspaces for any other)");
  // Off unit length in the seventh digit, and said so exactly.
  EXPECT_NE(message(rows({{1, 0}, {0.6, 0.8000001}}), vec({1, 1}))
                .find("row 1 (a = (0.6, 0.8000001), b = 1) has a normal of length 1.00000008"),
            std::string::npos);
  EXPECT_NE(message(rows({{1, 0}}), vec({NAN})).find("row 0 (a = (1, 0), b = nan) has a non-finite entry"),
            std::string::npos);
  EXPECT_NE(message(rows({{1, 0}}), vec({1e7})).find("beyond kMaxCoordinate"), std::string::npos);
  EXPECT_NE(message(rows({{1, 0}}), vec({1, 2})).find("A has 1 rows but b has 2 entries"), std::string::npos);
  EXPECT_NE(message(Polytope::Matrix(0, 0), Vector(0)).find("dimension 0 is not allowed"), std::string::npos);
}

TEST(Polytope, NegativeZeroIsStoredAsPositiveZero) {
  const Polytope P = Polytope::from_halfspaces(rows({{-0.0, 1}}), vec({-0.0}));
  EXPECT_FALSE(std::signbit(P.A()(0, 0)));
  EXPECT_FALSE(std::signbit(P.b()[0]));
  EXPECT_EQ(P, Polytope::from_halfspaces(rows({{0.0, 1}}), vec({0.0})));
}

TEST(Polytope, RowsOfExtremeMagnitudeNormalizeWithoutOverflow) {
  // Found by fuzz_polytope: the sum of squares of (1e200, 1e200) overflows,
  // and dividing by ∞ made a zero normal that later tripped the LP.
  const Polytope big = Polytope::from_halfspaces(rows({{1e200, 1e200}}), vec({1e200}));
  EXPECT_NEAR(big.A()(0, 0), std::sqrt(0.5), 1e-15);
  EXPECT_NEAR(big.A()(0, 1), std::sqrt(0.5), 1e-15);
  EXPECT_NEAR(big.b()[0], std::sqrt(0.5), 1e-15);
  EXPECT_FALSE(big.is_bounded());
  // And the squares of 1e-200 underflow to 0: still a nonzero normal.
  const Polytope tiny = Polytope::from_halfspaces(rows({{3e-200, -4e-200}}), vec({5e-200}));
  EXPECT_NEAR(tiny.A()(0, 0), 0.6, 1e-15);
  EXPECT_NEAR(tiny.A()(0, 1), -0.8, 1e-15);
  EXPECT_NEAR(tiny.b()[0], 1.0, 1e-15);
  // Found by fuzz_automaton_step: entries near the largest double, whose
  // norm itself (even the scaled one) exceeds it, became the row 0.
  const Polytope huge = Polytope::from_halfspaces(rows({{2.72077465536737e306, 1.7976931348614982e308},
                                                        {-1.7976931348614982e308, -1.7976931348614982e308}}),
                                                  vec({1.3665903566668509e306, 1.7976931348614982e308}));
  EXPECT_NEAR(huge.A().row(0).norm(), 1.0, 1e-15);
  EXPECT_NEAR(huge.A()(0, 0), 2.72077465536737e306 / std::hypot(2.72077465536737e306 / 4, 1.7976931348614982e308 / 4) / 4,
              1e-15);
  EXPECT_NEAR(huge.A()(1, 0), -std::sqrt(0.5), 1e-15);
  EXPECT_NEAR(huge.b()[1], std::sqrt(0.5), 1e-15);
  EXPECT_FALSE(huge.is_bounded());
}

TEST(Polytope, VerticesOfANeedleStayInTheSet) {
  // Found by fuzz_polytope: facets 0 and 2 are 6e-10 rad from antiparallel,
  // so where they cross is ill-determined along them; Cramer's point left
  // facet 1 by 6e-8.
  const Polytope P = Polytope::from_halfspaces(
      rows({{-0.70710678118653636, -0.70710678118655879},
            {-0.0062254653316199246, -0.99998062160294121},
            {0.70710678073377675, 0.70710678163931828}}),
      vec({-0.70710678118655879, 2.1124168536739584e-201, 0.70710678073737798}));
  const std::vector<Vector2> vs = P.vertices_2d();
  ASSERT_FALSE(vs.empty());
  for (const Vector2& v : vs) EXPECT_LE(P.max_violation(v), 1024 * scaled_tolerance(P.scale())) << v.transpose();
}

TEST(Polytope, VerticesWhereThreeFacetsAlmostMeetAreProjectedIn) {
  // Found by fuzz_polytope (from_halfplanes of raw rows): facets 0 and 2 are
  // 4.6e-8 rad apart and cross near facet 4; the start of facet 2's piece
  // is ill-determined, and the vertex came out 1.5e-8 outside facet 0.
  const Polytope P = Polytope::from_halfplanes(std::vector<Eigen::Vector3d>{
      {1.2746893662704161e-321, 8.3791082969072041e-317, 5.2998088236266445e-315},
      {8.6917477060754538e-310, 5.3049894774131808e-315, 1.7800590868077848e-307},
      {3.2730860905690901e-319, 2.1450517240082443e-314, 1.356751058848421e-312},
      {1.1393072133060348e-305, 1.3580773062177743e-312, 9.4860604001519336e-322},
      {-3.3808430639537701e+221, -3.3808430639782139e+221, -3.3808430639782139e+221}});
  const std::vector<Vector2> vs = P.vertices_2d();
  ASSERT_EQ(vs.size(), 4u);
  for (const Vector2& v : vs) EXPECT_LE(P.max_violation(v), scaled_tolerance(P.scale())) << v.transpose();
}

TEST(Polytope, FromHalfspacesErrors) {
  expect_error([] { Polytope::from_halfspaces(rows({{1, 0}, {0, 1}}), vec({1})); },
               {"A has 2 rows", "b has 1 entries"});
  expect_error([] { Polytope::from_halfspaces(M(0, 0), Vector(0)); }, {"dimension 0"});
  expect_error([] { Polytope::from_halfspaces(rows({{1, 0}, {0, 0}}), vec({1, 1})); },
               {"row 1 has a zero normal", "a = [0, 0], b = 1"});
  // A normal tiny beside its offset is a half-plane far away (x <= 1e13),
  // and is named so.
  expect_error([] { Polytope::from_halfspaces(rows({{1e-13, 0}}), vec({1})); },
               {"row 0 (a = [1e-13, 0], b = 1) lies at distance 1e+13", "kMaxCoordinate = 1e+06"});
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  expect_error([&] { Polytope::from_halfspaces(rows({{1, 0}, {0, 1}, {nan, 1}}), vec({1, 1, 1})); },
               {"row 2 has a non-finite entry", "nan"});
  expect_error([&] { Polytope::from_halfspaces(rows({{1, 0}}), vec({inf})); },
               {"row 0 has a non-finite entry", "b = inf"});
  expect_error([] { Polytope::from_halfspaces(rows({{1, 0}, {0, 2}}), vec({1, 4e6})); },
               {"row 1", "distance 2e+06", "kMaxCoordinate = 1e+06"});
  // At the limit exactly is allowed.
  EXPECT_NO_THROW(Polytope::from_halfspaces(rows({{1, 0}}), vec({kMaxCoordinate})));
}

// An offset beyond the coordinate range is named as such however far it is
// (it used to be called a zero normal from 1e12 on, since the normal was
// compared with the row's largest entry, b included), and so is a non-finite
// entry, whichever way the row comes in; the normal is called zero only
// when it is.
TEST(Polytope, RowErrorsNameTheRealProblem) {
  const double inf = std::numeric_limits<double>::infinity();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (const double b : {1.5e6, 1e12, 1e13, 1e17, 1e300, -1e17, std::numeric_limits<double>::max()}) {
    SCOPED_TRACE(b);
    const std::string distance = "lies at distance " + format_exact(std::abs(b)) + " from the origin";
    expect_error([&] { Polytope::from_halfspaces(rows({{0, 1}, {1, 0}}), vec({0, b})); },
                 {"row 1 (a = [1, 0], b = ", distance.c_str(), "beyond kMaxCoordinate = 1e+06"});
    const std::vector<Eigen::Vector3d> planar = {{0, 1, 0}, {1, 0, b}};
    expect_error([&] { Polytope::from_halfplanes(planar); }, {"row 1 (a = [1, 0]", distance.c_str()});
    Polytope kept = Polytope::box(Vector2(0, 0), Vector2(1, 1));
    expect_error([&] { kept.assign_halfplanes(planar); }, {"row 1 (a = [1, 0]", distance.c_str()});
    // Scaled normals: the same half-plane, the same distance.
    expect_error([&] { Polytope::from_halfspaces(rows({{0, 1}, {1e-200, 0}}), vec({0, b * 1e-200})); },
                 {"row 1", "beyond kMaxCoordinate"});
    try {
      Polytope::from_halfspaces(rows({{0, 1}, {1, 0}}), vec({0, b}));
    } catch (const GeometryError& e) {
      EXPECT_EQ(std::string(e.what()).find("zero normal"), std::string::npos) << e.what();
      EXPECT_EQ(std::string(e.what()).find("non-finite"), std::string::npos) << e.what();
    }
  }
  // A normal tiny beside its offset at a distance beyond any double.
  expect_error([] { Polytope::from_halfspaces(rows({{1e-300, 0}}), vec({1e300})); },
               {"row 0", "lies at distance beyond the largest double", "kMaxCoordinate"});
  // 3-D rows take the same path.
  expect_error([] { Polytope::from_halfspaces(rows({{0, 0, 1}}), vec({1e17})); },
               {"row 0 (a = [0, 0, 1], b = 1e+17) lies at distance 1e+17"});
  // Non-finite entries are named as such, before the offset and the normal.
  expect_error([&] { Polytope::from_halfspaces(rows({{1, 0}}), vec({inf})); },
               {"row 0 has a non-finite entry", "b = inf", "every entry must be finite"});
  expect_error([&] { Polytope::from_halfspaces(rows({{0, 0}}), vec({nan})); },
               {"row 0 has a non-finite entry"});
  expect_error([&] { Polytope::from_halfspaces(rows({{inf, 0}}), vec({1})); },
               {"row 0 has a non-finite entry", "a = [inf, 0]"});
  // A zero normal is one only when a = 0, whatever b is.
  expect_error([] { Polytope::from_halfspaces(rows({{0, 0}}), vec({1e17})); }, {"row 0 has a zero normal"});
  expect_error([] { Polytope::from_halfspaces(rows({{-0.0, 0}}), vec({0})); }, {"row 0 has a zero normal"});
  // Normals of any nonzero size with an offset in range are fine: subnormal
  // and huge ones alike.
  EXPECT_NO_THROW(Polytope::from_halfspaces(rows({{5e-324, 0}}), vec({0})));
  EXPECT_NO_THROW(Polytope::from_halfspaces(rows({{1e-300, 0}}), vec({1e-295})));
  EXPECT_NO_THROW(Polytope::from_halfspaces(rows({{1e300, 0}}), vec({1e305})));
}

TEST(Polytope, FromHalfplanes) {
  const std::vector<Eigen::Vector3d> r = {{1, 0, 0.5}, {0, -2, 2}};
  const Polytope P = Polytope::from_halfplanes(r);
  EXPECT_EQ(P.num_facets(), 2);
  EXPECT_EQ(P.b()[1], 1.0);
  EXPECT_TRUE(P.contains(Vector2(0.5, -1), 0.0));
  EXPECT_FALSE(P.contains(Vector2(0.5, -1.1), 1e-3));
  const Polytope W = Polytope::from_halfplanes({});
  EXPECT_TRUE(W.is_whole_space());
  const std::vector<Eigen::Vector3d> bad = {{1, 0, 0}, {0, 0, 3}};
  expect_error([&] { Polytope::from_halfplanes(bad); }, {"row 1 has a zero normal"});
}

// assign_halfplanes() against from_halfplanes() (which goes through a
// matrix and from_halfspaces()): the same rows bit for bit, the same scale,
// the same error message, over random rows of every magnitude, into one
// polytope reused throughout (its buffer holds the previous case's rows).
// After an error it is the whole plane.
TEST(Polytope, AssignHalfplanesIsFromHalfplanesBitForBit) {
  std::mt19937_64 rng(viabot::test_support::test_seed(20261218));
  auto unit = [&rng] { return test_support::uniform_from(rng, -1.0, 1.0); };
  auto entry = [&]() -> double {
    switch (rng() % 20) {
      case 0: return 0.0;
      case 1: return -0.0;
      case 2: return std::numeric_limits<double>::quiet_NaN();
      case 3: return std::pow(10.0, 300.0 * unit());  // overflow and underflow of the plain norm
      default: {
        const double mantissa = unit();
        return mantissa * std::pow(10.0, test_support::uniform_from(rng, -170.0, 7.0) / 10.0);
      }
    }
  };
  Polytope reused(2);
  int failures = 0;
  for (int c = 0; c < 3000; ++c) {
    std::vector<Eigen::Vector3d> rows(static_cast<std::size_t>(rng() % 13));
    for (auto& r : rows) r = Eigen::Vector3d{entry(), entry(), c % 3 == 0 ? entry() : unit() * 10.0};
    std::string expected_error, error;
    std::optional<Polytope> expected;
    try {
      expected = Polytope::from_halfplanes(rows);
    } catch (const GeometryError& e) {
      expected_error = e.what();
    }
    try {
      reused.assign_halfplanes(rows);
    } catch (const GeometryError& e) {
      error = e.what();
    }
    ASSERT_EQ(error, expected_error) << c;
    if (!expected) {
      ++failures;
      EXPECT_TRUE(reused.is_whole_space()) << c;
      continue;
    }
    ASSERT_EQ(reused.num_facets(), expected->num_facets()) << c;
    const auto m = static_cast<std::size_t>(expected->num_facets());
    if (m > 0) {  // an empty buffer's data() may be null, which memcmp must not get
      EXPECT_EQ(std::memcmp(reused.A().data(), expected->A().data(), 2 * m * sizeof(double)), 0) << c;
      EXPECT_EQ(std::memcmp(reused.b().data(), expected->b().data(), m * sizeof(double)), 0) << c;
    }
    EXPECT_EQ(reused.scale(), expected->scale()) << c;
    EXPECT_TRUE(reused == *expected) << c;
  }
  EXPECT_GT(failures, 300);   // the error paths ran
  EXPECT_LT(failures, 2700);  // and so did the others
}

// P ∩ Q as polytope.hpp specifies it, built independently: the rows of
// both, each as the tuple (a₁, …, aₙ, b), in a std::set (lexicographic
// order, one copy of equal tuples). assign_intersection() (and intersect(),
// which calls it) must give those rows in that order bit for bit, and the
// scale max(1, max|bᵢ|), over 2000 random pairs in the plane and in 3-D,
// whole, empty, bounded or not, in both operand orders, into one polytope
// reused throughout. One pair in four shares rows (the second operand holds
// all of the first's), and each shared row appears once. Operands of
// different dimensions throw and leave the polytope as it was.
TEST(Polytope, IntersectionsAreTheSortedUniqueRowsBitForBit) {
  test::Rng rng(20261219);
  Polytope reused(2);
  int merged = 0;
  for (int c = 0; c < 2000; ++c) {
    const int n = c % 3 == 2 ? 3 : 2;
    const Polytope p = test::random_mixed_set(rng, n);
    Polytope q = test::random_mixed_set(rng, n);
    if (c % 4 == 0) q = q.intersect(p);
    std::set<std::vector<double>> tuples;
    for (const Polytope* P : {&p, static_cast<const Polytope*>(&q)}) {
      for (int i = 0; i < P->num_facets(); ++i) {
        std::vector<double> t(P->A().row(i).begin(), P->A().row(i).end());
        t.push_back(P->b()[i]);
        tuples.insert(t);
      }
    }
    const auto m = tuples.size();
    std::vector<double> rows, offsets;
    double scale = 1.0;
    for (const auto& t : tuples) {
      rows.insert(rows.end(), t.begin(), t.end() - 1);
      offsets.push_back(t.back());
      scale = std::max(scale, std::abs(t.back()));
    }
    for (int order = 0; order < 3; ++order) {
      if (order == 0) {
        reused.assign_intersection(p, q);
      } else if (order == 1) {
        reused.assign_intersection(q, p);
      } else {
        reused = p.intersect(q);
      }
      ASSERT_EQ(reused.dim(), n) << c;
      ASSERT_EQ(static_cast<std::size_t>(reused.num_facets()), m) << c;
      if (m > 0) {
        EXPECT_EQ(std::memcmp(reused.A().data(), rows.data(), n * m * sizeof(double)), 0) << c;
        EXPECT_EQ(std::memcmp(reused.b().data(), offsets.data(), m * sizeof(double)), 0) << c;
      }
      EXPECT_EQ(reused.scale(), scale) << c;
    }
    if (static_cast<int>(m) < p.num_facets() + q.num_facets()) ++merged;
  }
  EXPECT_GT(merged, 300);  // shared rows were met, and kept once
  const Polytope before = reused;
  EXPECT_THROW(reused.assign_intersection(Polytope::box(Vector2(0, 0), Vector2(1, 1)), Polytope(3)), GeometryError);
  EXPECT_TRUE(reused == before);
  EXPECT_EQ(reused.scale(), before.scale());
}

// The in-place hull and regular polygon keep their working buffers per
// thread. Into one polytope reused throughout, with sizes that change from
// one case to the next, they give bit for bit what the constructors give on
// a fresh thread (its buffers new), and the same error for a collinear set,
// before which the polytope is left as it was.
TEST(Polytope, AssignedHullsAndPolygonsAreTheConstructorsOnThisThreadAndAFreshOne) {
  test::Rng rng(20261222);
  std::vector<std::vector<Vector2>> clouds;
  std::vector<std::array<double, 5>> polygons;  // facets, radius, centre, rotation
  for (int c = 0; c < 400; ++c) {
    std::vector<Vector2> cloud(static_cast<std::size_t>(test::uniform_int(rng, 3, 30)));
    const bool collinear = c % 10 == 0;
    for (auto& p : cloud) {
      const double u = test::uniform(rng, -5.0, 5.0);
      p = collinear ? Vector2(u, u) : Vector2(u, test::uniform(rng, -5.0, 5.0));  // on y = x: exactly collinear
    }
    clouds.push_back(cloud);
    polygons.push_back({static_cast<double>(test::uniform_int(rng, 3, 40)), test::uniform(rng, 0.1, 9.0),
                        test::uniform(rng, -50.0, 50.0), test::uniform(rng, -50.0, 50.0), test::uniform(rng, -4.0, 4.0)});
  }
  auto build = [&](bool in_place) {
    std::vector<std::optional<Polytope>> out;
    std::vector<std::string> errors;
    Polytope reused = Polytope::box(Vector2(0, 0), Vector2(1, 1));
    for (std::size_t c = 0; c < clouds.size(); ++c) {
      const Polytope before = reused;
      try {
        if (in_place) {
          reused.assign_convex_hull(clouds[c]);
          out.emplace_back(reused);
        } else {
          out.emplace_back(Polytope::convex_hull(clouds[c]));
        }
        errors.emplace_back();
      } catch (const GeometryError& e) {
        EXPECT_TRUE(reused == before) << c << ": left as it was";
        out.emplace_back(std::nullopt);
        errors.emplace_back(e.what());
      }
      const auto& g = polygons[c];
      if (in_place) {
        reused.assign_regular_polygon(static_cast<int>(g[0]), g[1], Vector2(g[2], g[3]), g[4]);
        out.emplace_back(reused);
      } else {
        out.emplace_back(Polytope::regular_polygon(static_cast<int>(g[0]), g[1], Vector2(g[2], g[3]), g[4]));
      }
      errors.emplace_back();
    }
    return std::make_pair(out, errors);
  };
  const auto here = build(true);
  for (std::size_t k = 0; k < here.first.size(); ++k) EXPECT_EQ(here.first[k].has_value(), here.second[k].empty()) << k;
  std::pair<std::vector<std::optional<Polytope>>, std::vector<std::string>> there;
  std::thread([&] { there = build(false); }).join();
  ASSERT_EQ(here.first.size(), there.first.size());
  int collinear = 0;
  for (std::size_t k = 0; k < here.first.size(); ++k) {
    EXPECT_EQ(here.second[k], there.second[k]) << k;
    if (!there.first[k]) {
      ++collinear;
      continue;
    }
    ASSERT_TRUE(here.first[k].has_value()) << k;
    const Polytope& a = *here.first[k];
    const Polytope& b = *there.first[k];
    ASSERT_EQ(a.num_facets(), b.num_facets()) << k;
    const auto m = static_cast<std::size_t>(a.num_facets());
    EXPECT_EQ(std::memcmp(a.A().data(), b.A().data(), 2 * m * sizeof(double)), 0) << k;
    EXPECT_EQ(std::memcmp(a.b().data(), b.b().data(), m * sizeof(double)), 0) << k;
    EXPECT_EQ(a.scale(), b.scale()) << k;
  }
  EXPECT_EQ(collinear, 40);
}

// Copies and moves: a copy into a polytope with a larger buffer is equal to
// the source; a moved-from polytope is the whole space of its dimension.
TEST(Polytope, CopiesAndMoves) {
  const Polytope square = Polytope::box(Vector2(-1, -1), Vector2(1, 1));
  Polytope big = Polytope::regular_polygon(12, 3.0);
  big = square;
  EXPECT_TRUE(big == square);
  EXPECT_EQ(big.scale(), square.scale());
  EXPECT_EQ(big.num_facets(), 4);
  Polytope cube = Polytope::box(Vector::Zero(3), Vector::Ones(3));
  big = cube;  // another dimension
  EXPECT_EQ(big.dim(), 3);
  EXPECT_TRUE(big == cube);
  Polytope moved = std::move(cube);
  EXPECT_EQ(moved.num_facets(), 6);
  EXPECT_TRUE(cube.is_whole_space());  // NOLINT(bugprone-use-after-move): the documented state
  EXPECT_EQ(cube.dim(), 3);
  Polytope target = Polytope::regular_polygon(5, 1.0);
  target = std::move(moved);
  EXPECT_EQ(target.num_facets(), 6);
  EXPECT_TRUE(moved.is_whole_space());  // NOLINT(bugprone-use-after-move)
  EXPECT_TRUE(moved.contains(Eigen::Vector3d(9, 9, 9), 0.0));
}

TEST(Polytope, Box) {
  const Polytope B = Polytope::box(vec({-1, 2}), vec({1, 3}));
  EXPECT_EQ(B.num_facets(), 4);
  EXPECT_EQ(B.to_string(), "{x + 0 y <= 1, -x + 0 y <= 1, 0 x + y <= 3, 0 x - y <= -2}");
  EXPECT_TRUE(B.contains(Vector2(0, 2.5), 0.0));
  EXPECT_DOUBLE_EQ(B.max_violation(Vector2(0, 2.5)), -0.5);
  EXPECT_DOUBLE_EQ(B.max_violation(Vector2(3, 2.5)), 2.0);
  const Polytope D = Polytope::box(vec({1, 1, 1}), vec({1, 1, 1}));  // a point
  EXPECT_FALSE(D.is_empty());
  EXPECT_TRUE(D.contains(vec({1, 1, 1}), 0.0));
  expect_error([] { Polytope::box(vec({0, 2}), vec({1, 1})); },
               {"lo[1] = 2 > hi[1] = 1", "lo <= hi"});
  expect_error([] { Polytope::box(vec({0}), vec({1, 1})); }, {"lo has 1 entries", "hi has 2"});
  expect_error([] { Polytope::box(Vector(0), Vector(0)); }, {"dimension 0"});
  expect_error([] { Polytope::box(vec({0, -2e6}), vec({1, 1})); }, {"lo[1] = -2e+06", "1e+06"});
  expect_error([] { Polytope::box(vec({0, 0}), vec({1, std::nan("")})); }, {"hi[1] = nan"});
}

TEST(Polytope, RegularPolygonFollowsTheVertexConvention) {
  const int facets = 15;
  const double r = 0.3, rot = 0.25;
  const Vector2 c(1, -2);
  const Polytope P = Polytope::regular_polygon(facets, r, c, rot);
  ASSERT_EQ(P.num_facets(), facets);
  for (int k = 0; k < facets; ++k) {
    const double ak = 2 * std::numbers::pi * k / facets + rot;
    const double ak1 = 2 * std::numbers::pi * (k + 1) / facets + rot;
    const Vector2 vk = c + r * Vector2(std::cos(ak), std::sin(ak));
    const Vector2 vk1 = c + r * Vector2(std::cos(ak1), std::sin(ak1));
    // Facet k passes through vertex k and vertex k+1 ...
    EXPECT_NEAR(P.A().row(k).dot(vk), P.b()[k], 1e-15) << k;
    EXPECT_NEAR(P.A().row(k).dot(vk1), P.b()[k], 1e-15) << k;
    // ... and every vertex is inside.
    EXPECT_TRUE(P.contains(vk, 1e-15));
  }
  EXPECT_TRUE(P.contains(c, 0.0));
  const std::vector<Vector2> v = P.vertices_2d();
  EXPECT_EQ(v.size(), static_cast<std::size_t>(facets));
}

TEST(Polytope, RegularPolygonErrors) {
  expect_error([] { Polytope::regular_polygon(2, 1.0); }, {"facets = 2", "at least 3"});
  expect_error([] { Polytope::regular_polygon(-5, 1.0); }, {"facets = -5"});
  expect_error([] { Polytope::regular_polygon(4, 0.0); }, {"radius = 0", "> 0"});
  expect_error([] { Polytope::regular_polygon(4, -1.0); }, {"radius = -1"});
  expect_error([] { Polytope::regular_polygon(4, std::nan("")); }, {"radius = nan"});
  expect_error([] { Polytope::regular_polygon(4, 1.0, Vector2(2e6, 0)); },
               {"center.x = 2e+06", "kMaxCoordinate"});
  expect_error([] { Polytope::regular_polygon(4, 1.0, Vector2(0, 0), INFINITY); },
               {"rotation = inf"});
  expect_error([] { Polytope::regular_polygon(4, 1.0, Vector2(0, 0), std::nan("")); },
               {"rotation = nan"});
  // Beyond the documented bound: refused, with the bound, before any change.
  for (const double rotation : {1e17, -1e17, 1.0000000000000002e16, 1e300}) {
    expect_error([&] { Polytope::regular_polygon(6, 1.0, Vector2(0, 0), rotation); },
                 {("rotation = " + format_exact(rotation) + " rad").c_str(), "|rotation| <= 1e+16 rad",
                  "modulo 2*pi"});
    Polytope kept = Polytope::box(Vector2(0, 0), Vector2(1, 1));
    const Polytope before = kept;
    expect_error([&] { kept.assign_regular_polygon(6, 1.0, Vector2(0, 0), rotation); }, {"|rotation| <= 1e+16"});
    EXPECT_TRUE(kept == before);
  }
  EXPECT_NO_THROW(Polytope::regular_polygon(6, 1.0, Vector2(0, 0), Polytope::kMaxPolygonRotation));
  EXPECT_NO_THROW(Polytope::regular_polygon(6, 1.0, Vector2(0, 0), -Polytope::kMaxPolygonRotation));
}

// Property: a regular polygon's rows are those of its vertices for every
// rotation allowed, up to 1e16 rad, against a closed form that shares
// nothing with the construction: vertex k at c + r (cos a_k, sin a_k) with
// cos a_k = cos(rotation) cos(2πk/f) − sin(rotation) sin(2πk/f) (and the
// same for the sine), in long double, the rotation's own sine and cosine
// from the C library's long double functions (which reduce their argument
// exactly). Facet k must pass through vertices k and k+1 within the set's
// tolerance, and the set must have its f facets, all of them needed. Before
// the reduction, rotation = 1e15 gave rows off by 0.07, 1e16 only four
// facets that counted, 1e17 one row repeated (an unbounded half-plane).
TEST(Polytope, RegularPolygonOfAnyRotationHasTheRowsOfItsVertices) {
  test::Rng rng(20270311);
  int large = 0;
  for (int c = 0; c < 3000; ++c) {
    const int facets = test::uniform_int(rng, 3, 48);
    const double radius = std::pow(10.0, test::uniform(rng, -3.0, 5.0));
    const double reach = 0.7 * kMaxCoordinate - radius;
    const Vector2 center =
        reach > 0 ? Vector2(test::uniform(rng, -reach, reach), test::uniform(rng, -reach, reach)) / std::sqrt(2.0)
                  : Vector2(0, 0);
    double rotation = 0;
    switch (c % 6) {
      case 0: rotation = test::uniform(rng, -2 * std::numbers::pi, 2 * std::numbers::pi); break;  // the old path
      case 1: rotation = test::uniform(rng, -30.0, 30.0); break;                               // a few turns
      case 5: rotation = std::nextafter(Polytope::kMaxPolygonRotation * (rng() % 2 ? 1 : -1), 0.0); break;
      default: rotation = (rng() % 2 ? 1 : -1) * std::pow(10.0, test::uniform(rng, 0.8, 16.0)); break;
    }
    if (std::abs(rotation) > 1e9) ++large;
    SCOPED_TRACE(testing::Message() << "case " << c << ": facets " << facets << ", radius " << radius << ", centre "
                                    << center.transpose() << ", rotation " << format_exact(rotation));
    const Polytope P = Polytope::regular_polygon(facets, radius, center, rotation);
    ASSERT_EQ(P.num_facets(), facets);
    const long double cr = std::cos(static_cast<long double>(rotation));
    const long double sr = std::sin(static_cast<long double>(rotation));
    const long double two_pi = 6.283185307179586476925286766559005768L;
    auto vertex = [&](int k) {
      const long double ak = two_pi * (k % facets) / facets;
      const long double ca = cr * std::cos(ak) - sr * std::sin(ak);
      const long double sa = sr * std::cos(ak) + cr * std::sin(ak);
      return std::array<long double, 2>{center.x() + radius * ca, center.y() + radius * sa};
    };
    const double tol = scaled_tolerance(P.scale());
    double worst = 0;
    for (int k = 0; k < facets; ++k) {
      for (int j : {k, k + 1}) {
        const auto v = vertex(j);
        const long double off = P.A()(k, 0) * v[0] + P.A()(k, 1) * v[1] - static_cast<long double>(P.b()[k]);
        worst = std::max(worst, static_cast<double>(std::abs(off)));
      }
    }
    EXPECT_LE(worst, tol) << "a vertex is off its facets";
    EXPECT_TRUE(P.is_bounded());
    EXPECT_EQ(P.without_redundant().num_facets(), facets);
    EXPECT_EQ(P.vertices_2d().size(), static_cast<std::size_t>(facets));
    Polytope kept = Polytope::box(Vector2(-1, -1), Vector2(1, 1));
    kept.assign_regular_polygon(facets, radius, center, rotation);
    EXPECT_TRUE(kept == P);
  }
  EXPECT_GT(large, 1000);
}

TEST(Polytope, ConvexHullDropsInteriorAndDuplicatePoints) {
  const std::vector<Vector2> pts = {{0, 0}, {2, 0}, {2, 1}, {0, 1}, {1, 0.5},
                                    {2, 0}, {1, 0}, {0, 0.5}};
  const Polytope P = Polytope::convex_hull(pts);
  EXPECT_EQ(P.num_facets(), 4);
  // Counter-clockwise from the lowest-x, lowest-y point: bottom, right, top, left.
  EXPECT_EQ(P.to_string(), "{0 x - y <= 0, x + 0 y <= 2, 0 x + y <= 1, -x + 0 y <= 0}");
  const std::vector<Vector2> v = P.vertices_2d();
  ASSERT_EQ(v.size(), 4u);
}

TEST(Polytope, ConvexHullErrors) {
  const std::vector<Vector2> two = {{0, 0}, {1, 1}};
  expect_error([&] { Polytope::convex_hull(two); }, {"got 2 points", "collinear"});
  const std::vector<Vector2> line = {{0, 0}, {1, 1}, {2, 2}, {3, 3}};
  expect_error([&] { Polytope::convex_hull(line); }, {"collinear"});
  const std::vector<Vector2> same = {{1, 1}, {1, 1}, {1, 1}};
  expect_error([&] { Polytope::convex_hull(same); }, {"collinear"});
  const std::vector<Vector2> nan = {{0, 0}, {1, 0}, {0, std::nan("")}};
  expect_error([&] { Polytope::convex_hull(nan); }, {"point 2", "nan"});
  const std::vector<Vector2> far = {{0, 0}, {1, 0}, {0, 3e6}};
  expect_error([&] { Polytope::convex_hull(far); }, {"point 2", "3e+06", "kMaxCoordinate"});
}

// The reference for the hull tests below, in long double and by brute
// force over the points themselves (no hull algorithm): distances to the
// segments and triangles they span, whose union is their hull.
namespace hull_reference {
using LD = long double;
struct Pt {
  LD x, y;
};
Pt pt(const Vector2& p) { return {p.x(), p.y()}; }
LD segment_distance(Pt p, Pt a, Pt b) {
  const LD dx = b.x - a.x, dy = b.y - a.y;
  const LD len2 = dx * dx + dy * dy;
  LD t = len2 > 0 ? ((p.x - a.x) * dx + (p.y - a.y) * dy) / len2 : 0;
  t = std::clamp<LD>(t, 0, 1);
  return std::hypot(p.x - (a.x + t * dx), p.y - (a.y + t * dy));
}
LD orient(Pt a, Pt b, Pt c) { return (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x); }
// Distance from p to the points' hull, exact where it is above `enough`
// (below, any value ≤ enough may be returned).
LD hull_distance(Pt p, const std::vector<Pt>& q, LD enough) {
  LD best = std::numeric_limits<LD>::infinity();
  for (std::size_t i = 0; i < q.size(); ++i) {
    for (std::size_t j = i; j < q.size(); ++j) best = std::min(best, segment_distance(p, q[i], q[j]));
  }
  if (best <= enough) return best;
  for (std::size_t i = 0; i < q.size(); ++i) {
    for (std::size_t j = i + 1; j < q.size(); ++j) {
      for (std::size_t k = j + 1; k < q.size(); ++k) {
        const LD o1 = orient(q[i], q[j], p), o2 = orient(q[j], q[k], p), o3 = orient(q[k], q[i], p);
        if ((o1 >= 0 && o2 >= 0 && o3 >= 0) || (o1 <= 0 && o2 <= 0 && o3 <= 0)) return 0;
      }
    }
  }
  return best;
}
// The points' width: the narrowest strip that holds them, whose direction
// is that of a line through two of them.
LD width(const std::vector<Pt>& q) {
  LD best = std::numeric_limits<LD>::infinity();
  for (std::size_t i = 0; i < q.size(); ++i) {
    for (std::size_t j = i + 1; j < q.size(); ++j) {
      const LD dx = q[j].x - q[i].x, dy = q[j].y - q[i].y, len = std::hypot(dx, dy);
      if (len == 0) continue;
      LD lo = 0, hi = 0;
      for (const Pt& r : q) {
        const LD d = (dx * (r.y - q[i].y) - dy * (r.x - q[i].x)) / len;
        lo = std::min(lo, d);
        hi = std::max(hi, d);
      }
      best = std::min(best, hi - lo);
    }
  }
  return std::isfinite(best) ? best : 0;  // all points equal
}
}  // namespace hull_reference

// The points exactly ("(x, y)", 17 digits), for a failure's trace.
std::string cloud_text(const std::vector<Vector2>& cloud) {
  std::string s;
  for (const Vector2& p : cloud) s += format_point(p.data(), 2) + " ";
  return s;
}

// Property: the hull of any cloud is refused as collinear exactly when its
// points lie within the tolerance of one line, and is otherwise bounded,
// holds every point and has every vertex within the tolerance of the
// points' hull, tol = scaled_tolerance(max(1, largest |coordinate|)), all
// checked in long double against the points themselves
// (hull_reference): the vertices are every crossing of two rows that the
// rows hold, and boundedness is that every direction along a row is
// blocked by another row, by a margin. Clouds: random, wide polygons with
// points along their edges (collinear to rounding, where the search for
// the width must not stall), and near-collinear
// at relative widths from 1e-17 to 0.1 (three-point needles as the testers
// found, and long slivers of up to 12 points), 1e-4 to 1e6 m long, placed
// up to 1e6 m from the origin (within the disc of that radius, where no
// facet can leave the coordinate range). Before the tolerance and the caps,
// [[0, 0], [1, 1], [2, 2.000000000000001]] built an unbounded strip, and
// slivers' tips reached tol/angle beyond their vertex.
TEST(Polytope, ConvexHullOfAnyCloudIsBoundedAndTight) {
  using namespace hull_reference;
  test::Rng rng(20270312);
  int refused = 0, thin = 0, capped = 0, built = 0;
  const int cases = 7000;
  for (int c = 0; c < cases; ++c) {
    const int kind = c % 7;
    // Where and how long.
    const double angle = (rng() % 4 == 0) ? static_cast<double>(rng() % 8) * std::numbers::pi / 4  // axes, diagonals
                                          : test::uniform(rng, -4.0, 4.0);
    const Vector2 u(std::cos(angle), std::sin(angle));
    const Vector2 normal(-u.y(), u.x());
    const double place = rng() % 5 == 0 ? 0.0 : std::pow(10.0, test::uniform(rng, -1.0, 6.0)) * 0.9;
    const double place_angle = test::uniform(rng, -4.0, 4.0);
    double length = std::pow(10.0, test::uniform(rng, -4.0, 6.0));
    length = std::min(length, 2 * (0.99 * kMaxCoordinate - place));  // stays within the disc of radius 1e6
    const Vector2 centre = place * Vector2(std::cos(place_angle), std::sin(place_angle));
    const double relative_width = std::pow(10.0, test::uniform(rng, -17.0, -1.0));
    std::vector<Vector2> cloud;
    auto add = [&](double along, double across) {
      const Vector2 p = centre + (along * length) * u + (across * length * relative_width) * normal;
      cloud.push_back(p);
    };
    switch (kind) {
      case 0: {  // random in a square
        const int n = test::uniform_int(rng, 3, 12);
        for (int i = 0; i < n; ++i) {
          cloud.push_back(centre + 0.5 * length * Vector2(test::uniform(rng, -1, 1), test::uniform(rng, -1, 1)));
        }
        break;
      }
      case 1:  // the testers' needle: two points on a line, a third just off it
      case 2:
        add(-0.5, 0);
        add(0, 0);
        add(0.5, kind == 1 ? 1.0 : test::uniform(rng, -1, 1));
        break;
      case 3:  // three points, the middle one off the line
        add(-0.5, 0);
        add(test::uniform(rng, -0.49, 0.49), test::uniform(rng, -1, 1));
        add(0.5, 0);
        break;
      case 6: {  // a wide polygon with points along its edges, collinear to rounding
        const int corners = test::uniform_int(rng, 3, 5);
        std::vector<Vector2> corner;
        for (int i = 0; i < corners; ++i) {
          const double a = angle + 2 * std::numbers::pi * (i + test::uniform(rng, -0.2, 0.2)) / corners;
          corner.push_back(centre + 0.5 * length * Vector2(std::cos(a), std::sin(a)));
        }
        for (int i = 0; i < corners; ++i) {
          const Vector2& a = corner[static_cast<std::size_t>(i)];
          const Vector2& b = corner[static_cast<std::size_t>((i + 1) % corners)];
          cloud.push_back(a);
          for (int k = test::uniform_int(rng, 0, 3); k > 0; --k) {
            cloud.push_back(a + test::uniform(rng, 0, 1) * (b - a));
          }
        }
        break;
      }
      default: {  // a sliver of up to 12 points, ends included, some repeated
        const int n = test::uniform_int(rng, 3, 12);
        add(-0.5, test::uniform(rng, -1, 1));
        add(0.5, test::uniform(rng, -1, 1));
        for (int i = 2; i < n; ++i) {
          if (rng() % 6 == 0) {
            cloud.push_back(cloud[rng() % cloud.size()]);
          } else {
            add(test::uniform(rng, -0.5, 0.5), test::uniform(rng, -1, 1));
          }
        }
        break;
      }
    }
    double extent = 1.0;
    for (const Vector2& p : cloud) extent = std::max({extent, std::abs(p.x()), std::abs(p.y())});
    const double tol = scaled_tolerance(extent);
    std::vector<Pt> q;
    for (const Vector2& p : cloud) q.push_back(pt(p));
    const LD reference_width = hull_reference::width(q);
    SCOPED_TRACE(testing::Message() << "case " << c << " (kind " << kind << "), width "
                                    << static_cast<double>(reference_width) << ", tol " << tol << ", points "
                                    << cloud_text(cloud));
    std::optional<Polytope> hull;
    try {
      hull = Polytope::convex_hull(cloud);
    } catch (const GeometryError& e) {
      const std::string what = e.what();
      ASSERT_NE(what.find("collinear"), std::string::npos) << what;
      EXPECT_NE(kind, 6) << "a wide polygon refused: " << what;
      // Refused only when the points are within tol of one line (to the
      // rounding of the hull's own width, ~ε times its extent).
      EXPECT_LE(reference_width, 2 * tol + 16 * kEps * extent) << what;
      ++refused;
      continue;
    }
    const Polytope& P = *hull;
    ++built;
    // Accepted only when they are not (the same rounding the other way).
    EXPECT_GE(reference_width, 2 * tol - 16 * kEps * extent);
    if (reference_width < 1e-6 * length) ++thin;
    const int m = P.num_facets();
    int axis_rows = 0;
    for (int i = 0; i < m; ++i) axis_rows += (P.A()(i, 0) == 0 || P.A()(i, 1) == 0);
    if (axis_rows > 0 && reference_width < 1e-3 * length) ++capped;
    // Holds every point.
    for (const Vector2& p : cloud) {
      LD worst = -std::numeric_limits<LD>::infinity();
      for (int i = 0; i < m; ++i) {
        worst = std::max(worst, P.A()(i, 0) * static_cast<LD>(p.x()) + P.A()(i, 1) * static_cast<LD>(p.y()) - P.b()[i]);
      }
      EXPECT_LE(static_cast<double>(worst), tol) << "a point outside: " << p.transpose();
    }
    // Bounded, by a margin: for every direction d along a row's line, some
    // row has a·d >= sin(0.25) (its normals leave no gap beyond π − 0.5).
    EXPECT_TRUE(P.is_bounded());
    for (int i = 0; i < m; ++i) {
      for (const LD sign : {1.0L, -1.0L}) {
        const LD dx = -sign * P.A()(i, 1), dy = sign * P.A()(i, 0);
        LD best = -2;
        for (int j = 0; j < m; ++j) best = std::max(best, P.A()(j, 0) * dx + P.A()(j, 1) * dy);
        EXPECT_GE(static_cast<double>(best), 0.24) << "row " << i << ": a direction with no row ahead";
      }
    }
    // Every vertex (a crossing of two rows that every row holds) within tol
    // of the points' hull.
    int vertices = 0;
    double farthest = 0;
    for (int i = 0; i < m; ++i) {
      for (int j = i + 1; j < m; ++j) {
        const LD a0 = P.A()(i, 0), a1 = P.A()(i, 1), b0 = P.b()[i];
        const LD c0 = P.A()(j, 0), c1 = P.A()(j, 1), d0 = P.b()[j];
        const LD det = a0 * c1 - a1 * c0;
        if (det == 0) continue;
        const Pt x{(b0 * c1 - a1 * d0) / det, (a0 * d0 - b0 * c0) / det};
        LD worst = -std::numeric_limits<LD>::infinity();
        for (int k = 0; k < m; ++k) worst = std::max(worst, P.A()(k, 0) * x.x + P.A()(k, 1) * x.y - P.b()[k]);
        if (worst > tol / 16) continue;
        ++vertices;
        farthest = std::max(farthest, static_cast<double>(hull_distance(x, q, tol / 64)));
      }
    }
    EXPECT_GE(vertices, 3);
    EXPECT_LE(farthest, tol) << "a vertex off the points' hull";
    // And the library's own vertices, which are within its tolerance of P.
    for (const Vector2& v : P.vertices_2d()) {
      EXPECT_LE(static_cast<double>(hull_distance(pt(v), q, tol)), tol + scaled_tolerance(P.scale())) << v.transpose();
    }
  }
  // Every kind of case came up often.
  EXPECT_GT(refused, 300);
  EXPECT_GT(built, 3000);
  EXPECT_GT(thin, 300);
  EXPECT_GT(capped, 1000);
}

// The testers' clouds: the first two within the tolerance of a line,
// refused as collinear; the last two slivers, bounded, whose tips end at
// their vertices (a point a metre beyond is outside by the set's own
// tolerance and by the points' one).
TEST(Polytope, ConvexHullOfNearlyCollinearPointsIsRefusedOrBoundedAtItsTips) {
  const std::vector<Vector2> diagonal = {{0, 0}, {1, 1}, {2, 2.000000000000001}};
  expect_error([&] { Polytope::convex_hull(diagonal); },
               {"the 3 points are collinear within the tolerance 2.84217e-14", "of one line",
                "a hull needs 3 points not on one line"});
  const std::vector<Vector2> flat = {{0, 0}, {1, 0}, {2, 1e-15}};
  expect_error([&] { Polytope::convex_hull(flat); }, {"collinear within the tolerance"});
  Polytope kept = Polytope::box(Vector2(0, 0), Vector2(1, 1));
  const Polytope before = kept;
  expect_error([&] { kept.assign_convex_hull(diagonal); }, {"collinear within the tolerance"});
  EXPECT_TRUE(kept == before);
  struct Sliver {
    std::vector<Vector2> points;
    std::vector<Vector2> tips;
    Vector2 along;
  };
  const std::vector<Sliver> slivers = {
      {{{0, 0}, {1, 0}, {0.5, 1e-13}}, {{0, 0}, {1, 0}}, {1, 0}},
      {{{0, 0}, {1000, 0}, {2000, 1e-9}}, {{0, 0}, {2000, 1e-9}}, {1, 5e-13}},
  };
  for (const Sliver& s : slivers) {
    const Polytope P = Polytope::convex_hull(s.points);
    SCOPED_TRACE(P.to_string());
    EXPECT_TRUE(P.is_bounded());
    EXPECT_EQ(P.num_facets(), 5);  // three sides and two caps
    const double tol = std::max(scaled_tolerance(P.scale()), scaled_tolerance(2000));
    for (const Vector2& p : s.points) EXPECT_TRUE(P.contains(p, scaled_tolerance(P.scale()))) << p.transpose();
    const Vector2 d = s.along.normalized();
    for (const double beyond : {1e-6, 1.0, 100.0}) {
      EXPECT_FALSE(P.contains(s.tips[1] + beyond * d, tol)) << beyond;
      EXPECT_FALSE(P.contains(s.tips[0] - beyond * d, tol)) << beyond;
    }
    EXPECT_FALSE(P.contains(Vector2(100, 100), scaled_tolerance(100)));
    const std::vector<Vector2> v = P.vertices_2d();
    EXPECT_GE(v.size(), 2u);
    for (const Vector2& x : v) {
      double nearest = std::numeric_limits<double>::infinity();
      for (const Vector2& p : s.points) nearest = std::min(nearest, (x - p).norm());
      EXPECT_LE(nearest, tol) << x.transpose();
    }
  }
  // A cap is axis-aligned, so within the coordinate range even where the
  // line through the tip perpendicular to the sliver is not: this tip's
  // bisector points at 45°, and that line would lie 1.41e6 m out.
  const std::vector<Vector2> corner = {{1e6, 1e6}, {0, 0}, {0.5, 0}};
  const Polytope C = Polytope::convex_hull(corner);
  EXPECT_TRUE(C.is_bounded());
  EXPECT_FALSE(C.contains(Vector2(1e6 + 1, 1e6 + 1), scaled_tolerance(2e6)));
  for (const Vector2& p : corner) EXPECT_TRUE(C.contains(p, scaled_tolerance(1e6)));
  // An ordinary hull has one row per edge, as before.
  const std::vector<Vector2> triangle = {{0, 0}, {2, 0}, {1, 1.5}};
  EXPECT_EQ(Polytope::convex_hull(triangle).num_facets(), 3);
}

// A point on an edge to rounding is not a vertex: the chain decides the
// turn at it exactly. Here (43524.0, 19318.0) lies between (9287.4,
// −47429.6) and (43570.1, 19407.9), 101 m from the latter, just inside
// their line; kept as a vertex because the rounded turn said so, the row
// of its short edge to (43570.1, 19407.9) cut the far corner (9287.4,
// −47429.6) off by 3e-9 m, 4.4 times the tolerance (found by
// ConvexHullOfAnyCloudIsBoundedAndTight).
TEST(Polytope, ConvexHullDecidesTurnsExactly) {
  const std::vector<Vector2> cloud = {{-46607.43488644329, 6594.274552628358},
                                      {9287.4447854262, -47429.579460614135},
                                      {43523.99861759938, 19317.98134542483},
                                      {43570.130947575504, 19407.920902872676},
                                      {-19228.41244243439, 10484.655799541388}};
  const Polytope P = Polytope::convex_hull(cloud);
  EXPECT_EQ(P.num_facets(), 3);  // (−19228.4, 10484.7) is inside too
  for (const Vector2& p : cloud) EXPECT_LE(P.max_violation(p), 0.1 * scaled_tolerance(P.scale())) << p.transpose();
  // Exactly collinear points, however placed, are one edge; a point a
  // rounding step off the line (one ulp in y) is a vertex or not by the
  // exact turn, and either way inside within the tolerance.
  for (const double scale : {1e-9, 1.0, 1e5}) {
    std::vector<Vector2> square = {{0, 0}, {4 * scale, 0}, {4 * scale, 4 * scale}, {0, 4 * scale},
                                   {scale, 0}, {2 * scale, 0}, {3 * scale, 0}};
    EXPECT_EQ(Polytope::convex_hull(square).num_facets(), 4) << scale;
    square.push_back({2.5 * scale, -std::nextafter(0.0, 1.0)});
    const Polytope Q = Polytope::convex_hull(square);
    for (const Vector2& p : square) EXPECT_LE(Q.max_violation(p), scaled_tolerance(Q.scale())) << scale;
  }
}

TEST(Polytope, MaxViolationInHigherDimensions) {
  const Polytope B = Polytope::box(vec({0, 0, 0}), vec({1, 2, 3}));
  EXPECT_DOUBLE_EQ(B.max_violation(vec({0.5, 1, 1})), -0.5);
  EXPECT_DOUBLE_EQ(B.max_violation(vec({0.5, 1, 4})), 1.0);
  EXPECT_TRUE(B.contains(vec({1, 2, 3}), 0.0));
  EXPECT_FALSE(B.contains(vec({1, 2, 3 + 1e-9}), 1e-10));
  EXPECT_TRUE(B.contains(vec({1, 2, 3 + 1e-9}), 1e-8));
}

TEST(Polytope, ActiveFacetsAndTangentCone) {
  const Polytope B = Polytope::box(vec({0, 0}), vec({1, 1}));
  // Interior: whole space.
  EXPECT_TRUE(B.tangent_cone(Vector2(0.5, 0.5), 1e-12).is_whole_space());
  // On the right edge: only d_x <= 0.
  EXPECT_EQ(B.active_facets(Vector2(1, 0.5), 1e-12), (std::vector<int>{0}));
  const Polytope T = B.tangent_cone(Vector2(1, 0.5), 1e-12);
  EXPECT_EQ(T.num_facets(), 1);
  EXPECT_TRUE(T.contains(Vector2(-1, 5), 0.0));
  EXPECT_FALSE(T.contains(Vector2(1e-3, 0), 0.0));
  // At the corner (1, 0): the quadrant d_x <= 0, d_y >= 0.
  EXPECT_EQ(B.active_facets(Vector2(1, 0), 1e-12), (std::vector<int>{0, 3}));
  const Polytope C = B.tangent_cone(Vector2(1, 0), 1e-12);
  EXPECT_EQ(C.b(), Vector::Zero(2));
  EXPECT_TRUE(C.contains(Vector2(-1, 1), 0.0));
  EXPECT_FALSE(C.contains(Vector2(-1, -1e-6), 0.0));
  // The tolerance decides what counts as active.
  EXPECT_TRUE(B.active_facets(Vector2(1 - 1e-9, 0.5), 1e-12).empty());
  EXPECT_EQ(B.active_facets(Vector2(1 - 1e-9, 0.5), 1e-8).size(), 1u);
  expect_error([&] { B.active_facets(vec({1, 2, 3}), 0.0); }, {"dimension 3"});
}

TEST(Polytope, IntersectIsCanonical) {
  const Polytope P = Polytope::regular_polygon(5, 1.0, Vector2(0.1, 0.0), 0.3);
  const Polytope Q = Polytope::box(vec({-0.5, -0.5}), vec({0.7, 0.6}));
  const Polytope PQ = P.intersect(Q);
  const Polytope QP = Q.intersect(P);
  EXPECT_EQ(PQ, QP);
  EXPECT_EQ(PQ.num_facets(), 9);
  // Rows are in lexicographic order.
  for (int i = 0; i + 1 < PQ.num_facets(); ++i) {
    const bool less = PQ.A()(i, 0) < PQ.A()(i + 1, 0) ||
                      (PQ.A()(i, 0) == PQ.A()(i + 1, 0) && PQ.A()(i, 1) <= PQ.A()(i + 1, 1));
    EXPECT_TRUE(less) << i;
  }
  // Exact duplicates removed; associativity gives bit-identical results.
  EXPECT_EQ(P.intersect(P).num_facets(), 5);
  const Polytope R = Polytope::box(vec({-2, -0.1}), vec({2, 0.1}));
  EXPECT_EQ(P.intersect(Q).intersect(R), P.intersect(Q.intersect(R)));
  EXPECT_EQ(P.intersect(Polytope(2)), P.intersect(P));
  // The whole space is the identity (up to the canonical order).
  EXPECT_EQ(Polytope(2).intersect(Q).num_facets(), 4);
  expect_error([&] { P.intersect(Polytope(3)); }, {"dimensions differ (2 and 3)"});
}

TEST(Polytope, EqualityIsBitwise) {
  const Polytope a = Polytope::box(vec({0, 0}), vec({1, 1}));
  EXPECT_EQ(a, Polytope::box(vec({0, 0}), vec({1, 1})));
  EXPECT_FALSE(a == Polytope::box(vec({0, 0}), vec({1, std::nextafter(1.0, 2.0)})));
  EXPECT_FALSE(a == Polytope::box(vec({0, 0, 0}), vec({1, 1, 1})));
  EXPECT_FALSE(Polytope(2) == Polytope(3));
}

TEST(Polytope, ToStringNamesVariables) {
  EXPECT_EQ(Polytope::from_halfspaces(rows({{-0.6, 0.8}}), vec({2.5})).to_string(),
            "{-0.6 x + 0.8 y <= 2.5}");
  EXPECT_EQ(Polytope::from_halfspaces(rows({{0, 0, -1}}), vec({1})).to_string(),
            "{0 x + 0 y - z <= 1}");
  EXPECT_EQ(Polytope::from_halfspaces(rows({{1, 0, 0, -1}}), vec({0})).to_string(),
            "{0.707107 x1 + 0 x2 + 0 x3 - 0.707107 x4 <= 0}");
  EXPECT_EQ(Polytope(4).to_string(), "{whole R^4}");
}

TEST(Polytope, VerticesOfBoxAreCounterClockwise) {
  const Polytope B = Polytope::box(vec({0, 0}), vec({2, 1}));
  const std::vector<Vector2> v = B.vertices_2d();
  ASSERT_EQ(v.size(), 4u);
  double area2 = 0.0;
  for (std::size_t k = 0; k < v.size(); ++k) {
    const Vector2& p = v[k];
    const Vector2& q = v[(k + 1) % v.size()];
    area2 += p.x() * q.y() - p.y() * q.x();
  }
  EXPECT_DOUBLE_EQ(area2, 4.0);  // positive: counter-clockwise
}

TEST(Polytope, VerticesOfDegenerateSets) {
  // A segment (zero width): two vertices.
  const Polytope S = Polytope::from_halfspaces(rows({{1, 0}, {-1, 0}, {0, 1}, {0, -1}}),
                                               vec({0, 0, 1, 1}));
  const std::vector<Vector2> vs = S.vertices_2d();
  ASSERT_EQ(vs.size(), 2u);
  EXPECT_EQ(vs[0], Vector2(0, -1));
  EXPECT_EQ(vs[1], Vector2(0, 1));
  // A point.
  const Polytope Pt = Polytope::box(vec({3, 4}), vec({3, 4}));
  const std::vector<Vector2> vp = Pt.vertices_2d();
  ASSERT_EQ(vp.size(), 1u);
  EXPECT_EQ(vp[0], Vector2(3, 4));
  // Empty.
  const Polytope E = Polytope::from_halfspaces(rows({{1, 0}, {-1, 0}, {0, 1}, {0, -1}}),
                                               vec({0, -1, 1, 1}));
  EXPECT_TRUE(E.vertices_2d().empty());
  // Many facets through one vertex: the square plus two lines through (1, 1).
  const Polytope V = Polytope::from_halfspaces(
      rows({{1, 0}, {-1, 0}, {0, 1}, {0, -1}, {1, 1}, {2, 1}}), vec({1, 0, 1, 0, 2, 3}));
  EXPECT_EQ(V.vertices_2d().size(), 4u);
}

TEST(Polytope, VerticesOfUnboundedSetsNeedAClip) {
  const Polytope H = Polytope::from_halfspaces(rows({{0, 1}}), vec({0}));  // y <= 0
  expect_error([&] { H.vertices_2d(); }, {"unbounded", "vertices_2d(clip)"});
  expect_error([] { Polytope(2).vertices_2d(); }, {"unbounded"});
  expect_error([] { Polytope(3).vertices_2d(); }, {"dimension 3"});
  const Polytope clip = Polytope::box(vec({-1, -1}), vec({1, 1}));
  const std::vector<Vector2> v = H.vertices_2d(clip);
  ASSERT_EQ(v.size(), 4u);
  for (const Vector2& p : v) EXPECT_LE(p.y(), 0.0);
  EXPECT_EQ(Polytope(2).vertices_2d(clip).size(), 4u);
  // A strip clipped.
  const Polytope strip = Polytope::from_halfspaces(rows({{1, 0}, {-1, 0}}), vec({0.5, 0.5}));
  expect_error([&] { strip.vertices_2d(); }, {"unbounded"});
  EXPECT_EQ(strip.vertices_2d(clip).size(), 4u);
  // Empty clip result.
  const Polytope far = Polytope::box(vec({5, 5}), vec({6, 6}));
  EXPECT_TRUE(far.vertices_2d(clip).empty());
}

TEST(Polytope, VerticesOf256Gon) {
  const Polytope P = Polytope::regular_polygon(256, 2.0, Vector2(1e4, -1e4), 0.1);
  const std::vector<Vector2> v = P.vertices_2d();
  ASSERT_EQ(v.size(), 256u);
  for (const Vector2& p : v) {
    EXPECT_NEAR((p - Vector2(1e4, -1e4)).norm(), 2.0, 1e-9);
    EXPECT_LE(P.max_violation(p), scaled_tolerance(P.scale()));
  }
}

}  // namespace
}  // namespace viabot
