#pragma once
// Closed convex polytopes in H-representation.
//
//     P = { x ∈ Rⁿ : A x ≤ b },   A ∈ R^{m×n}, b ∈ R^m,
//
// with every row normalized, ‖aᵢ‖₂ = 1, so that bᵢ − aᵢ·x is the Euclidean
// distance from x to the i-th facet's supporting hyperplane (positive inside).
// m = 0 is the whole space Rⁿ. Unbounded sets are allowed (a half-plane, a
// strip, a cone); sets that are empty or have empty interior can be
// represented (an intersection may produce them), and is_empty() tells which.
//
// Guarantees:
//  - Construction validates: a zero normal, a NaN or Inf, a coordinate beyond
//    kMaxCoordinate throws GeometryError naming the row and the value.
//  - Rows are stored normalized and in the order given (or, for
//    intersections, in a canonical order: see intersect()).
//  - project() is the exact Euclidean projection (a finite active-set
//    method; the KKT residual is at rounding level), not an iterative
//    approximation.
//  - The per-step members allocate nothing: max_violation(), contains() of
//    a point, facet access and project_2d() never; chebyshev_ball() into a
//    kept Ball, is_empty() and assign_intersection() once their buffers have
//    held as many rows (the LP's and the sort's are kept per thread). The
//    constructors, intersect(), tangent_cone(), without_redundant(),
//    vertices_2d() and contains() of a polytope allocate, and so does
//    is_bounded() but for a planar set of up to 32 rows whose normals leave
//    no gap within 1e-6 of π.
//  - The rows live in one buffer that keeps its capacity: copy-assigning a
//    polytope into one that has held as many rows, and assign_halfplanes()
//    into one that has, allocate nothing (a supervisor that rebuilds a
//    robot's set at every instant, with a row count that changes from one
//    instant to the next).
//
// Tolerances: a "tol" argument is absolute (metres); scaled_tolerance(scale())
// is the default the rest of viabot uses (see core/numeric.hpp).
#include <Eigen/Core>
#include <algorithm>
#include <limits>
#include <optional>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "viabot/core/numeric.hpp"

namespace viabot {

class Polytope {
 public:
  using Matrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
  /// Read-only views of the stored rows and offsets; valid until the
  /// polytope is assigned to or destroyed.
  using RowsView = Eigen::Map<const Matrix>;
  using OffsetsView = Eigen::Map<const Vector>;

  /// The whole space Rⁿ (no facets). dim ≥ 1.
  explicit Polytope(int dim = 2);

  /// { x : A x ≤ b }. Rows are normalized. A.rows() == b.size(). Each row
  /// throws GeometryError for the first of these that applies to it:
  ///  - a NaN or an infinity in a or b: "row i has a non-finite entry";
  ///  - a = 0: "row i has a zero normal";
  ///  - |b|/‖a‖ > kMaxCoordinate: "row i (a = …, b = …) lies at distance d
  ///    from the origin, beyond kMaxCoordinate" (so ([1, 0], 1e17) is named
  ///    by its offset, and so is a normal tiny beside its offset, such as
  ///    ([1e-13, 0], 1), a half-plane 1e13 m away).
  static Polytope from_halfspaces(const Eigen::Ref<const Matrix>& A, const Eigen::Ref<const Vector>& b);
  /// { x : A x ≤ b } from rows as A() and b() of a polytope give them, kept
  /// bit for bit (−0.0 becomes +0.0, as every constructor stores it): so a
  /// polytope written out and read back is == to the one written, which
  /// from_halfspaces() cannot promise (normalizing a normalized row again
  /// can move it by an ulp). For serialization. Throws GeometryError for
  /// the first row that has a non-finite entry, whose normal is not of unit
  /// length to rounding (|‖a‖² − 1| > 64 ε: "use from_halfspaces"), or that
  /// lies beyond kMaxCoordinate, and when A.rows() != b.size().
  static Polytope from_stored_rows(const Eigen::Ref<const Matrix>& A, const Eigen::Ref<const Vector>& b);
  /// Convenience for the plane: rows (a1, a2, b) meaning a1 x + a2 y ≤ b.
  static Polytope from_halfplanes(std::span<const Eigen::Vector3d> rows);
  /// *this = from_halfplanes(rows), bit for bit, in this polytope's own
  /// buffer: no allocation once it has held that many rows. Throws as
  /// from_halfplanes() does, and then leaves *this the whole plane.
  void assign_halfplanes(std::span<const Eigen::Vector3d> rows);

  Polytope(const Polytope& other);
  /// Reuses this polytope's buffer when it is large enough, and otherwise
  /// at least doubles it (a buffer that grows row by row would allocate at
  /// every new largest row count).
  Polytope& operator=(const Polytope& other);
  /// The source is left the whole space of its dimension.
  Polytope(Polytope&& other) noexcept;
  Polytope& operator=(Polytope&& other) noexcept;

  /// The whole space Rⁿ.
  static Polytope whole_space(int dim);
  /// The axis-aligned box [lo, hi]; lo ≤ hi componentwise (lo == hi allowed:
  /// a degenerate box). Rows (e_k, hi_k), (−e_k, −lo_k) for k = 0, 1, ….
  static Polytope box(const Vector& lo, const Vector& hi);
  /// The regular polygon inscribed in the circle of `radius` about `center`:
  /// vertex k at center + radius·(cos a_k, sin a_k), a_k = 2πk/facets +
  /// rotation. facets ≥ 3, radius > 0. Facet k joins vertex k to vertex k+1.
  /// |rotation| ≤ kMaxPolygonRotation = 1e16 rad; beyond one turn either
  /// way it is first reduced modulo 2π to within 2.5ε rad of the exact
  /// value of the double given (so the rows are those of that angle, to
  /// the tolerance, however many turns it makes). Beyond 1e16 GeometryError:
  /// that reduction is exact only below ~4e16, and there a double's
  /// neighbours are already 2 rad apart, so the value fixes no orientation.
  static constexpr double kMaxPolygonRotation = 1e16;
  static Polytope regular_polygon(int facets, double radius, const Vector2& center = Vector2::Zero(),
                                  double rotation = 0.0);
  /// *this = regular_polygon(…), the same rows, in this polytope's buffer
  /// (no allocation once it, and this thread, have held as many facets).
  /// Throws as regular_polygon() does; *this is then unchanged, or (a facet
  /// beyond kMaxCoordinate) the whole plane.
  void assign_regular_polygon(int facets, double radius, const Vector2& center = Vector2::Zero(),
                              double rotation = 0.0);
  /// Convex hull of points in the plane, each coordinate within
  /// kMaxCoordinate. Duplicates and interior points are allowed and dropped.
  ///
  /// Collinear points, exactly or within the tolerance, are refused. Let
  /// S = max(1, the largest |coordinate|) and tol = scaled_tolerance(S).
  /// Fewer than three points, or points on one line, throw GeometryError
  /// "... collinear ..."; points that all lie within tol of one line (the
  /// hull is at most 2·tol wide) throw "... collinear within the tolerance
  /// ...". Such a hull is thinner than the rounding its rows carry (their
  /// offsets are known to ~ε·S): two of its sides could come out opposite,
  /// the set an unbounded strip, and one ulp more or less in a coordinate
  /// would decide between collinear and not.
  ///
  /// Any wider hull is built, however thin: a sliver is a valid set here,
  /// and what it can serve for is for the layers above to say (a behavior
  /// flags a soft set thinner than its robot can enter, kThinSet). The
  /// result is bounded, its normals leaving no gap wider than π − 0.5 rad;
  /// it contains every point within tol; each of its vertices lies within
  /// tol of the points' hull (Polytope.ConvexHullOfAnyCloudIsBoundedAndTight).
  ///
  /// Rows: facet k joins hull vertex k to vertex k+1, counter-clockwise from
  /// the point of least x (then least y). The vertices are the points'
  /// extreme points, each turn decided exactly (not by the rounded cross
  /// product, which kept points just inside an edge as vertices). A vertex
  /// whose interior angle is below 0.5 rad also gets a cap, just before the
  /// facet that starts there (vertex 0's after the last facet): the
  /// axis-aligned supporting line through it whose normal is nearest its
  /// outward bisector, one of x ≤ v.x, −x ≤ −v.x, y ≤ v.y, −y ≤ −v.y
  /// (exact, and within the coordinate range). Without it, at a tip of angle α, contains(x, tol)
  /// holds up to tol/α beyond the vertex along the sliver, rounding can move
  /// the crossing of the two facet lines by ~ε·S/α, and is_bounded() (whose
  /// linear programs work to 1e-12) calls the set unbounded for α below
  /// that: [[0, 0], [1000, 0], [2000, 1e-9]] was. A hull without such a
  /// vertex has exactly one row per edge, in that order.
  static Polytope convex_hull(std::span<const Vector2> points);
  /// *this = convex_hull(points), the same rows, in this polytope's buffer
  /// (no allocation once it, and this thread, have held as many). Throws as
  /// convex_hull() does: before any change, except for a facet beyond
  /// kMaxCoordinate (a hull near a corner of the coordinate range, where a
  /// facet can lie up to √2·kMaxCoordinate from the origin), after which
  /// *this is the whole plane.
  void assign_convex_hull(std::span<const Vector2> points);

  int dim() const { return dim_; }
  int num_facets() const { return rows_; }
  RowsView A() const { return RowsView(coefficients_.data(), rows_, dim_); }
  OffsetsView b() const { return OffsetsView(coefficients_.data() + std::ptrdiff_t{rows_} * dim_, rows_); }
  bool is_whole_space() const { return rows_ == 0; }

  /// max_i (aᵢ·x − bᵢ): positive outside (the distance past the worst
  /// facet), ≤ 0 inside. −∞ for the whole space. NaN if x has a NaN or an
  /// infinite coordinate: such a point is in no set.
  double max_violation(const Eigen::Ref<const Vector>& x) const;
  /// max_violation() of the point (x0, x1) of a planar set (dim() == 2),
  /// inline for the per-step path, where a fleet checks every command
  /// against its input set: max_violation() runs this very code for planar
  /// points, so the bits are the same.
  double max_violation_2d(double x0, double x1) const {
    // x − x is 0 exactly when x is finite (max_violation()).
    if (!((x0 - x0) + (x1 - x1) == 0.0)) [[unlikely]]
      return std::numeric_limits<double>::quiet_NaN();
    const double* a = coefficients_.data();
    const double* offsets = a + std::ptrdiff_t{rows_} * 2;
    double worst = -std::numeric_limits<double>::infinity();
    for (int i = 0; i < rows_; ++i) worst = std::max(worst, a[2 * i] * x0 + a[2 * i + 1] * x1 - offsets[i]);
    return worst;
  }
  /// max_violation(x) ≤ tol (false for a point that is not finite).
  bool contains(const Eigen::Ref<const Vector>& x, double tol) const;
  /// other ⊆ P within tol: for every row of P, max over `other` of aᵢ·x is
  /// ≤ bᵢ + tol (one LP per row; unbounded maxima mean "not contained").
  /// An empty `other` is contained in everything.
  bool contains(const Polytope& other, double tol) const;

  /// Exact Euclidean projection π(y, P) = argmin_{x ∈ P} ‖x − y‖.
  /// Throws GeometryError if P is empty, and only when is_empty() agrees.
  ///
  /// Algorithm: the dual active-set method of Goldfarb and Idnani (1983) with
  /// Hessian I, started at the unconstrained minimum x = y with no active
  /// facet. Each round adds the most violated facet p (lowest index on ties):
  /// the primal step z = n_p with the active normals' components removed
  /// (an orthonormal basis of them, Gram–Schmidt twice) moves x toward the
  /// facet while keeping the active ones tight; if an active multiplier would
  /// turn negative first, that facet leaves (partial step) and the round goes
  /// on; if n_p depends on the active normals and no multiplier can give way,
  /// the set is empty. The dual objective grows every round, so the method is
  /// finite; the active normals stay linearly independent (≤ dim() of them),
  /// which is how degenerate vertices (many facets through one point),
  /// parallel and duplicate facets and zero-width sets are handled. After each
  /// added facet x is snapped onto the active facets' affine set, and the
  /// multipliers are recomputed from y − x at the end, so the KKT residual is
  /// at rounding level. Facets violated by less than a quarter of the
  /// tolerance below are never added (no cycling on rounding noise).
  ///
  /// Result: max_violation(π(y)) ≤ scaled_tolerance(max(scale(), ‖π(y)‖∞))
  /// (aᵢ·x carries rounding ε‖x‖ even when the bᵢ are small: an unbounded
  /// set far from the origin). Inside P (max_violation(y) ≤ 0) it returns y.
  ///
  /// Conditioning: the method checks its final point against every facet,
  /// the active ones included, and a point that breaks the bound above is a
  /// failed solve, answered by the fallback below. That happens where the
  /// active normals are almost dependent (two almost opposite facets of a
  /// zero-width slab, three almost coplanar normals of a 3-D vertex): the
  /// active point is then fixed by the rows only to ~ε‖x‖/σ_min of those
  /// normals, and fuzz_polytope found results 4e-12 outside before the check.
  /// So in every case max_violation(π(y)) ≤ 5·scaled_tolerance(max(scale(),
  /// ‖π(y)‖∞)); only the method's own answers are also the nearest point.
  ///
  /// Slivers: facets within ~1e-13 rad of parallel put the method's sign and
  /// dependence tests at rounding level, and it may stop on a contradiction
  /// that is_empty() does not see. Then the facets are relaxed by
  /// scaled_tolerance(scale()) (once, then four times that) and the method
  /// reruns: the result violates P by at most that much more. Should that
  /// fail too, the result is the Chebyshev center: a point of P within
  /// is_empty()'s tolerance, not the nearest one.
  /// dim() == 2 goes through project_2d(), which allocates nothing.
  /// Throws GeometryError if P is empty or y has a NaN or an infinity.
  Vector project(const Eigen::Ref<const Vector>& y) const;
  /// Euclidean distance from y to P (0 inside). Throws as project() does.
  double distance(const Eigen::Ref<const Vector>& y) const;

  /// The allocation-free path of project() for dim() == 2 (the per-step
  /// path): returns y itself when y ∈ P (max_violation(y) ≤ 0), otherwise the
  /// dual active-set solution with at most two active facets. Same result as
  /// project(). Throws GeometryError only if P is empty or y is not
  /// finite. The sliver fallback (project(), "Slivers") allocates; the
  /// ordinary path does not.
  Vector2 project_2d(const Vector2& y) const;

  /// The projection together with its KKT certificate:
  ///   point − y + Σ_k multipliers[k]·a_{active[k]} = 0,  multipliers ≥ 0,
  ///   a_{active[k]}·point = b_{active[k]} (to rounding), point ∈ P.
  /// The active normals are linearly independent (at most dim() of them).
  struct Projection {
    Vector point;
    std::vector<int> active;
    std::vector<double> multipliers;
  };
  Projection project_with_multipliers(const Eigen::Ref<const Vector>& y) const;

  /// The tangent cone T(x, P) of Def. 4, for x ∈ P: { y : aᵢ·y ≤ 0 for every
  /// facet with bᵢ − aᵢ·x ≤ tol }. The whole space at interior points.
  /// Throws GeometryError, as active_facets() does, for x not finite.
  Polytope tangent_cone(const Eigen::Ref<const Vector>& x, double tol) const;
  /// Indices of the facets with bᵢ − aᵢ·x ≤ tol (the active set at x).
  /// Throws GeometryError if x has a NaN or an infinity.
  std::vector<int> active_facets(const Eigen::Ref<const Vector>& x, double tol) const;

  /// P ∩ Q: the rows of both, sorted in a canonical (lexicographic) order and
  /// with exact duplicates removed, so that the result is bit-identical
  /// whatever order the operands came in. Dimensions must agree.
  Polytope intersect(const Polytope& other) const;
  /// *this = p ∩ q, the same rows as p.intersect(q) (which calls it), built
  /// in this polytope's buffer: no allocation once it has held as many rows
  /// (and this thread has sorted as many). Neither operand may be *this.
  /// Throws GeometryError, leaving *this unchanged, if the dimensions differ.
  void assign_intersection(const Polytope& p, const Polytope& q);

  /// Exact emptiness test: true iff no x satisfies A x ≤ b + tol, with tol a
  /// rounding-level tolerance (scaled_tolerance(max(scale(), ‖c‖∞)), c the
  /// Chebyshev center). A set of zero width (a segment, a point) is not
  /// empty. Decided by the Chebyshev LP: empty iff chebyshev_ball().radius
  /// < −tol, where the radius is checked against the center's own slacks.
  /// In the plane, when that says empty, the crossings of every two facet
  /// lines (up to 128 rows) are tried as witnesses too, each by its own
  /// slacks: with two facets ~1e-14 rad from opposite the LP can get the
  /// sign of a needle's radius wrong (chebyshev_ball() then returns the
  /// witness and its radius).
  bool is_empty() const;

  /// The largest ball { x : ‖x − c‖ ≤ r } ⊂ P (Chebyshev center), found by a
  /// linear program; the radius is never more than the least slack of the
  /// returned center, computed from the rows. radius < 0 when P is empty (−radius is then the least
  /// amount by which all b must grow to make P non-empty), 0 for sets with
  /// empty interior, +∞ if P contains arbitrarily large balls (a half-plane,
  /// the whole space); center is then a point of P at distance ≥ 1 m from
  /// every facet (the whole space: the origin). Solved by the LP
  /// max r s.t. aᵢ·c + r ≤ bᵢ (linear_program.hpp).
  struct Ball {
    Vector center;
    double radius = 0.0;
  };
  Ball chebyshev_ball() const;
  /// The same ball, written into `into` (its center's storage reused).
  /// Allocates nothing once this thread has solved a Chebyshev LP of as
  /// many rows in this dimension (the LP's buffers are kept per thread).
  void chebyshev_ball(Ball& into) const;
  /// is_empty() from a ball that chebyshev_ball() returned for this same
  /// set: the same answer, without solving the LP again.
  bool is_empty(const Ball& own_ball) const;

  /// The same set with redundant rows (rows that do not touch the set, and
  /// duplicates) removed, remaining rows in their original order. Row i goes
  /// when max aᵢ·x over the rows still kept (without i) is ≤ bᵢ + tol, so a
  /// row that touches P only at a vertex goes too. An empty set is returned
  /// unchanged.
  Polytope without_redundant() const;

  /// For dim() == 2 and a bounded set: its vertices in counter-clockwise
  /// order, without repeats (within 16·scaled_tolerance(scale())), each the
  /// intersection of two facet lines, within scaled_tolerance(scale()) of P
  /// (one that rounding left farther out, at a vertex of almost parallel
  /// facets, is projected into P). A segment gives 2 vertices, a point 1,
  /// an empty set none. Throws GeometryError for an unbounded set or
  /// dim() != 2; use the clipped form.
  std::vector<Vector2> vertices_2d() const;
  /// The vertices of P ∩ clip, counter-clockwise; empty if that is empty.
  std::vector<Vector2> vertices_2d(const Polytope& clip) const;
  /// True if P is bounded (has no recession direction d ≠ 0, A d ≤ 0); it
  /// depends on A only. In the plane it is read off the normals' directions
  /// (bounded iff no angular gap between them reaches π), with no linear
  /// program, unless the widest gap is within 1e-6 rad of π; then, and in
  /// other dimensions, 2n linear programs decide.
  bool is_bounded() const;

  /// The magnitude of the coordinates this set deals in: max(1, max|bᵢ|).
  /// Tolerances scale with it.
  double scale() const { return rows_ == 0 ? 1.0 : coefficients_.scale(); }

  /// Human-readable rows, for messages: "{x + 0 y <= 1, ...}".
  std::string to_string() const;

  /// Row-wise equality of the stored representation (bit-identical rows).
  bool operator==(const Polytope& other) const;

 private:
  // Rows already normalized and validated.
  Polytope(const Eigen::Ref<const Matrix>& A, const Eigen::Ref<const Vector>& b);
  // Room for m rows of dim_ (A's m·dim_ entries, then b's m), contents unset.
  void resize_rows(int m);
  // Capacity for `size` entries, at least doubling the buffer when it grows.
  void reserve_entries(std::size_t size);
  double* a_data() { return coefficients_.data(); }
  double* b_data() { return coefficients_.data() + std::ptrdiff_t{rows_} * dim_; }
  void update_scale();
  std::size_t entries() const { return static_cast<std::size_t>(rows_) * static_cast<std::size_t>(dim_ + 1); }

  // A row-major, then b: entries() of them, in a heap block behind one
  // pointer, 8 bytes where a vector took 24 (an automaton keeps two
  // polytopes, and a fleet one automaton per robot). The block starts with
  // its capacity and the scale of the rows it holds (scale() reads it only
  // when there are rows: the whole space's is 1); no block until a row is
  // held. Growing keeps no contents: every caller of resize_rows() writes
  // all the rows after it, then the scale (update_scale()).
  class Coefficients {
   public:
    Coefficients() = default;
    Coefficients(Coefficients&& other) noexcept : data_(std::exchange(other.data_, nullptr)) {}
    Coefficients(const Coefficients&) = delete;
    Coefficients& operator=(const Coefficients&) = delete;
    ~Coefficients() { release(); }
    double* data() const { return data_; }
    std::size_t capacity() const { return data_ == nullptr ? 0 : header()->capacity; }
    double scale() const { return header()->scale; }  // with a block
    void set_scale(double scale) { header()->scale = scale; }
    // Room for `entries` (more than capacity()), its contents unset; throws
    // std::bad_alloc before any change.
    void grow_discarding(std::size_t entries);
    void swap(Coefficients& other) noexcept { std::swap(data_, other.data_); }

   private:
    // 16 bytes, so that the entries after it are as aligned as the block.
    struct Header {
      std::size_t capacity;
      double scale;
    };
    static_assert(sizeof(Header) == 16);
    Header* header() const { return reinterpret_cast<Header*>(data_) - 1; }
    void release() noexcept;
    double* data_ = nullptr;
  };

  Coefficients coefficients_;
  int dim_ = 2;
  int rows_ = 0;
};

}  // namespace viabot
