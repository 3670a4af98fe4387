#include "viabot/io/scenario.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <map>
#include <set>
#include <sstream>
#include <unordered_map>
#include <unordered_set>

#include "viabot/core/format.hpp"
#include "yaml_tree.hpp"

namespace viabot::io {

// ------------------------------------------------------------ public bits --

std::string SourceLocation::to_string() const {
  if (line <= 0) return file;
  return file + ":" + std::to_string(line) + ":" + std::to_string(column);
}

ScenarioError::ScenarioError(SourceLocation where, const std::string& message)
    : InputError(where.to_string() + ": " + message), where_(std::move(where)), message_(message) {}

std::string ScenarioWarning::to_string() const { return where.to_string() + ": warning: " + message; }

namespace {
template <class T>
const T* find_named(const std::vector<T>& items, std::string_view name) {
  for (const T& item : items) {
    if (item.name == name) return &item;
  }
  return nullptr;
}
}  // namespace

const SetSpec* ScenarioSpec::find_set(std::string_view name) const { return find_named(sets, name); }
const BehaviorSpec* ScenarioSpec::find_behavior(std::string_view name) const {
  return find_named(behaviors, name);
}
const RobotSpec* ScenarioSpec::find_robot(std::string_view name) const { return find_named(robots, name); }
const IntruderSpec* ScenarioSpec::find_intruder(std::string_view name) const {
  return find_named(intruders, name);
}

namespace {

using detail::YamlNode;
using NodeKind = YamlNode::Kind;

// Ranges beyond which a value is absurd rather than merely unusual.
constexpr double kMaxSpeed = 1e3;       // m/s
constexpr double kMaxRate = 1e3;        // rad/s, 1/s
constexpr double kMaxTime = 1e7;        // s (about 116 days)
constexpr double kMinDt = 1e-6;         // s
constexpr double kMaxDt = 10.0;         // s
constexpr double kMaxAngle = 1e3;       // rad
constexpr double kMaxProfileScale = 1e3;
constexpr std::size_t kMaxTrajectoryBytes = 64u << 20;
constexpr std::int64_t kMaxExactInteger = std::int64_t{1} << 53;

std::string format_number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.10g", v);
  return buf;
}

std::string truncate_utf8(const std::string& s, std::size_t n) {
  if (s.size() <= n) return s;
  while (n > 0 && (static_cast<unsigned char>(s[n]) & 0xC0) == 0x80) --n;
  return s.substr(0, n) + "...";
}

std::string describe(const YamlNode& n) {
  switch (n.kind) {
    case NodeKind::kNull:
      return "nothing (null)";
    case NodeKind::kSequence:
      return "a list";
    case NodeKind::kMap:
      return "a mapping";
    case NodeKind::kScalar:
      break;
  }
  if (n.quoted) return "the string \"" + truncate_utf8(n.scalar, 40) + "\"";
  return "'" + truncate_utf8(n.scalar, 40) + "'";
}

// describe(), with the length of a list (for "[x, y]"-shaped values).
std::string describe_shape(const YamlNode& n) {
  if (n.kind == NodeKind::kSequence) return "a list of " + std::to_string(n.items().size()) + " values";
  return describe(n);
}

std::string join(const std::vector<std::string>& items, const char* sep = ", ") {
  std::string out;
  for (std::size_t i = 0; i < items.size(); ++i) {
    if (i > 0) out += sep;
    out += items[i];
  }
  return out;
}

std::size_t edit_distance(std::string_view a, std::string_view b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diag = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = row[j];
      const std::size_t cost = a[i - 1] == b[j - 1] ? 0 : 1;
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diag + cost});
      diag = up;
    }
  }
  return row[b.size()];
}

// " (did you mean 'x'?)" when a candidate is close, else "".
std::string suggestion(std::string_view word, const std::vector<std::string>& candidates) {
  std::size_t best = std::numeric_limits<std::size_t>::max();
  std::string best_word;
  for (const auto& c : candidates) {
    const std::size_t d = edit_distance(word, c);
    if (d < best) {
      best = d;
      best_word = c;
    }
  }
  const std::size_t allowed = std::max<std::size_t>(1, std::min<std::size_t>(3, word.size() / 3));
  if (best_word.empty() || best > allowed) return "";
  return " (did you mean '" + best_word + "'?)";
}

bool is_identifier(const std::string& s) {
  if (s.empty() || s.size() > 64) return false;
  const auto alpha = [](char c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_'; };
  if (!alpha(s[0])) return false;
  return std::all_of(s.begin(), s.end(), [&](char c) {
    return alpha(c) || (c >= '0' && c <= '9') || c == '-' || c == '.';
  });
}

// A YAML 1.2 core-schema float or integer: [-+]?(\.[0-9]+|[0-9]+(\.[0-9]*)?)([eE][-+]?[0-9]+)?
bool looks_numeric(std::string_view s) {
  std::size_t i = 0;
  if (i < s.size() && (s[i] == '+' || s[i] == '-')) ++i;
  std::size_t digits = 0;
  while (i < s.size() && s[i] >= '0' && s[i] <= '9') ++i, ++digits;
  if (i < s.size() && s[i] == '.') {
    ++i;
    while (i < s.size() && s[i] >= '0' && s[i] <= '9') ++i, ++digits;
  }
  if (digits == 0) return false;
  if (i < s.size() && (s[i] == 'e' || s[i] == 'E')) {
    ++i;
    if (i < s.size() && (s[i] == '+' || s[i] == '-')) ++i;
    std::size_t exp_digits = 0;
    while (i < s.size() && s[i] >= '0' && s[i] <= '9') ++i, ++exp_digits;
    if (exp_digits == 0) return false;
  }
  return i == s.size();
}

bool looks_non_finite(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (!s.empty() && (s[0] == '+' || s[0] == '-')) s.erase(0, 1);
  return s == ".nan" || s == ".inf" || s == "nan" || s == "inf" || s == "infinity";
}

// An interval of allowed values, for checks and for messages.
struct Range {
  double lo = -std::numeric_limits<double>::infinity();
  double hi = std::numeric_limits<double>::infinity();
  bool lo_open = false;
  bool hi_open = false;
  const char* unit = "";

  static Range positive(double hi, const char* unit) { return {0.0, hi, true, false, unit}; }
  static Range non_negative(double hi, const char* unit) { return {0.0, hi, false, false, unit}; }
  static Range symmetric(double m, const char* unit) { return {-m, m, false, false, unit}; }

  std::string unit_suffix() const { return *unit ? std::string(" ") + unit : std::string(); }
  std::string to_string() const {
    return std::string(lo_open ? "(" : "[") + format_number(lo) + ", " + format_number(hi) +
           (hi_open ? ")" : "]") + unit_suffix();
  }
};

// What a node's path is called in messages.
std::string child_path(const std::string& parent, std::string_view key) {
  return parent.empty() ? std::string(key) : parent + "." + std::string(key);
}
std::string index_path(const std::string& parent, std::size_t i) {
  return parent + "[" + std::to_string(i) + "]";
}

class Loader;

// A mapping whose keys have been checked against the allowed ones.
class MapView {
 public:
  MapView(const Loader& loader, const YamlNode& node, std::string path,
          std::vector<std::string> allowed);

  const YamlNode* get(std::string_view key) const {
    for (const auto& [k, v] : node_.entries()) {
      if (k->scalar == key) return v;
    }
    return nullptr;
  }
  const YamlNode* key_node(std::string_view key) const {
    for (const auto& [k, v] : node_.entries()) {
      if (k->scalar == key) return k;
    }
    return nullptr;
  }
  const YamlNode& require(std::string_view key) const;
  std::string path(std::string_view key) const { return child_path(path_, key); }
  const std::string& path() const { return path_; }
  const YamlNode& node() const { return node_; }

 private:
  const Loader& loader_;
  const YamlNode& node_;
  std::string path_;
  std::vector<std::string> allowed_;
};

struct NamedBehaviorNode {
  std::string name;
  const YamlNode* key = nullptr;
  const YamlNode* value = nullptr;
  enum class State { kUnparsed, kInProgress, kDone } state = State::kUnparsed;
  std::size_t index = 0;  // into spec.behaviors once done
};

class Loader {
 public:
  Loader(std::string file, const LoadOptions& options, std::filesystem::path base)
      : file_(std::move(file)), options_(options), base_(std::move(base)) {}

  ScenarioSpec load(const YamlNode* root);

  [[noreturn]] void fail(const YamlNode& n, const std::string& message) const {
    throw ScenarioError(at(n), message);
  }
  SourceLocation at(const YamlNode& n) const { return SourceLocation{file_, n.line, n.column}; }

 private:
  // ---- typed values
  const YamlNode& expect(const YamlNode& n, NodeKind kind, const std::string& path,
                         const char* what) const {
    if (n.kind != kind) fail(n, path + " must be " + what + " (got " + describe(n) + ")");
    return n;
  }
  const YamlNode& expect_list(const YamlNode& n, const std::string& path, const char* what) const {
    if (n.kind != NodeKind::kSequence) {
      fail(n, path + " must be a list of " + what + " (got " + describe(n) + ")");
    }
    return n;
  }

  double number(const YamlNode& n, const std::string& path, const Range& range) const {
    if (n.kind != NodeKind::kScalar || n.quoted) {
      std::string hint = n.quoted ? "; write numbers without quotes" : "";
      fail(n, path + " must be a number in " + range.to_string() + " (got " + describe(n) + hint + ")");
    }
    if (looks_non_finite(n.scalar)) {
      fail(n, path + " must be a finite number (got " + n.scalar + "); allowed: " + range.to_string());
    }
    if (!looks_numeric(n.scalar)) {
      fail(n, path + " must be a number in " + range.to_string() + " (got " + describe(n) + ")");
    }
    std::string_view text = n.scalar;
    if (text.front() == '+') text.remove_prefix(1);
    double v = 0.0;
    const auto res = std::from_chars(text.data(), text.data() + text.size(), v);
    if (res.ec == std::errc::result_out_of_range) {
      // Tiny magnitudes underflow harmlessly to 0; huge ones are out of range.
      const bool huge = n.scalar.find_first_of("eE") != std::string::npos &&
                        n.scalar.find("e-") == std::string::npos &&
                        n.scalar.find("E-") == std::string::npos;
      if (huge) {
        fail(n, path + " must be a finite number (got " + n.scalar + ", beyond the range of a double); allowed: " +
                    range.to_string());
      }
      v = 0.0;
    } else if (res.ec != std::errc() || res.ptr != text.data() + text.size()) {
      fail(n, path + " must be a number in " + range.to_string() + " (got " + describe(n) + ")");
    }
    if (!std::isfinite(v)) {
      fail(n, path + " must be a finite number (got " + n.scalar + "); allowed: " + range.to_string());
    }
    const bool below = range.lo_open ? !(v > range.lo) : !(v >= range.lo);
    const bool above = range.hi_open ? !(v < range.hi) : !(v <= range.hi);
    if (below) {
      fail(n, path + " must be " + (range.lo_open ? "> " : ">= ") + format_number(range.lo) +
                  range.unit_suffix() + " (got " + n.scalar + "); allowed: " + range.to_string());
    }
    if (above) {
      fail(n, path + " must be " + (range.hi_open ? "< " : "<= ") + format_number(range.hi) +
                  range.unit_suffix() + " (got " + n.scalar + "); allowed: " + range.to_string());
    }
    return v;
  }

  // An integer in [lo, hi]; `raise` names how to allow more, if anything does.
  std::int64_t integer(const YamlNode& n, const std::string& path, std::int64_t lo, std::int64_t hi,
                       const std::string& raise = "") const {
    // Built piecewise: GCC 12 warns falsely (-Wrestrict) on the one-line concatenation.
    std::string allowed = "[";
    allowed += std::to_string(lo);
    allowed += ", ";
    allowed += std::to_string(hi);
    allowed += "]";
    if (n.kind != NodeKind::kScalar || n.quoted || looks_non_finite(n.scalar) ||
        !looks_numeric(n.scalar)) {
      if (n.kind == NodeKind::kScalar && !n.quoted && looks_non_finite(n.scalar)) {
        fail(n, path + " must be a finite integer (got " + n.scalar + "); allowed: " + allowed);
      }
      fail(n, path + " must be an integer in " + allowed + " (got " + describe(n) + ")");
    }
    double v = 0.0;
    std::string_view text = n.scalar;
    if (text.front() == '+') text.remove_prefix(1);
    const auto res = std::from_chars(text.data(), text.data() + text.size(), v);
    if (res.ec != std::errc() || !std::isfinite(v) || v != std::floor(v) ||
        std::abs(v) > static_cast<double>(kMaxExactInteger)) {
      if (res.ec == std::errc() && std::isfinite(v) && v != std::floor(v)) {
        fail(n, path + " must be an integer (got " + n.scalar + "); allowed: " + allowed);
      }
      fail(n, path + " must be an integer in " + allowed + " (got " + n.scalar + ")");
    }
    const auto i = static_cast<std::int64_t>(v);
    if (i < lo) fail(n, path + " must be an integer >= " + std::to_string(lo) + " (got " + n.scalar + ")");
    if (i > hi) {
      fail(n, path + " must be an integer <= " + std::to_string(hi) + " (got " + n.scalar + ")" +
                  (raise.empty() ? std::string() : "; " + raise));
    }
    return i;
  }

  bool boolean(const YamlNode& n, const std::string& path) const {
    if (n.kind == NodeKind::kScalar && !n.quoted) {
      const std::string& s = n.scalar;
      if (s == "true" || s == "True" || s == "TRUE") return true;
      if (s == "false" || s == "False" || s == "FALSE") return false;
    }
    fail(n, path + " must be true or false (got " + describe(n) + ")");
  }

  std::string text(const YamlNode& n, const std::string& path) const {
    if (n.kind != NodeKind::kScalar) fail(n, path + " must be a string (got " + describe(n) + ")");
    return n.scalar;
  }

  std::string identifier(const YamlNode& n, const std::string& path) const {
    if (n.kind != NodeKind::kScalar || !is_identifier(n.scalar)) {
      fail(n, path + " must be a name: a letter or '_' followed by up to 63 letters, digits, '_', '-' "
                  "or '.' (got " + describe(n) + ")");
    }
    return n.scalar;
  }

  Vector2 point(const YamlNode& n, const std::string& path) const {
    if (n.kind != NodeKind::kSequence || n.items().size() != 2) {
      fail(n, path + " must be a point [x, y] in metres (got " + describe_shape(n) + ")");
    }
    const Range r = Range::symmetric(kMaxCoordinate, "m");
    return Vector2(number(*n.items()[0], index_path(path, 0), r), number(*n.items()[1], index_path(path, 1), r));
  }

  std::vector<Vector2> points(const YamlNode& n, const std::string& path, std::size_t min_count,
                              const char* what) const {
    expect_list(n, path, "points [x, y]");
    if (n.items().size() < min_count) {
      fail(n, path + " must have at least " + std::to_string(min_count) + " " + what + " (got " +
                  std::to_string(n.items().size()) + ")");
    }
    check_count(n, path, n.items().size(), what);
    std::vector<Vector2> out;
    out.reserve(n.items().size());
    for (std::size_t i = 0; i < n.items().size(); ++i) out.push_back(point(*n.items()[i], index_path(path, i)));
    return out;
  }

  void check_count(const YamlNode& n, const std::string& path, std::size_t count, const char* what) const {
    if (static_cast<std::int64_t>(count) > limits_.max_facets) {
      fail(n, path + " has " + std::to_string(count) + " " + what + ", more than limits.max_facets = " +
                  std::to_string(limits_.max_facets) + "; raise limits.max_facets to allow more");
    }
  }

  // ---- sections
  void parse_limits(const YamlNode* n);
  SetSpec parse_set(const YamlNode& n, const std::string& path, bool allow_reference);
  Polytope build_polytope(const YamlNode& n, const std::string& path, const SetShape& shape) const;
  ProfileSpec parse_profile(const YamlNode& n, const std::string& path) const;
  BehaviorSpec parse_behavior(const YamlNode& n, const std::string& path, const std::string& name,
                              bool allow_reference);
  // The named behavior, resolved once: a reference into behaviors_, for the
  // caller to copy where it needs one (the loop over the named behaviors
  // needs none).
  const BehaviorSpec& resolve_behavior(const YamlNode& ref, const std::string& path, const std::string& name);
  void put_in_file_order(std::vector<BehaviorSpec>& resolved) const;
  void check_composition(const ComposeBehavior& c, const YamlNode& n, const std::string& path) const;
  TimeWindow parse_window(const YamlNode& n, const std::string& path) const;
  RobotSpec parse_robot(const YamlNode& n, const std::string& path);
  ModelSpec parse_model(const YamlNode& n, const std::string& path) const;
  IntruderSpec parse_intruder(const YamlNode& n, const std::string& path) const;
  std::vector<Eigen::Vector3d> read_trajectory(const YamlNode& n, const std::string& path,
                                               const std::filesystem::path& file) const;
  void prepass_names(const YamlNode* robots, const YamlNode* intruders);
  void check_followers(ScenarioSpec& spec) const;
  std::string undefined(const std::string& what, const std::string& name,
                        const std::vector<std::string>& defined) const {
    std::string list = defined.empty() ? "none are defined" : "defined: " + join(defined);
    return what + " '" + name + "' is not defined; " + list + suggestion(name, defined);
  }

  std::string file_;
  const LoadOptions& options_;
  std::filesystem::path base_;
  Limits limits_;
  std::vector<SetSpec> sets_;
  std::unordered_map<std::string, std::size_t> set_index_;
  std::vector<NamedBehaviorNode> behavior_nodes_;
  std::unordered_map<std::string, std::size_t> behavior_index_;
  std::vector<std::string> resolving_;  // behaviors being parsed, for cycle messages
  std::vector<BehaviorSpec> behaviors_;
  std::vector<std::string> robot_names_;
  std::vector<std::string> intruder_names_;
  double dt_ = 0.0;
  double duration_ = 0.0;
};

MapView::MapView(const Loader& loader, const YamlNode& node, std::string path,
                 std::vector<std::string> allowed)
    : loader_(loader), node_(node), path_(std::move(path)), allowed_(std::move(allowed)) {
  const std::string what = path_.empty() ? "the top level" : path_;
  if (node_.kind != NodeKind::kMap) {
    loader_.fail(node_, what + " must be a mapping with keys " + join(allowed_) + " (got " + describe(node_) + ")");
  }
  for (const auto& [k, v] : node_.entries()) {
    if (std::find(allowed_.begin(), allowed_.end(), k->scalar) == allowed_.end()) {
      loader_.fail(*k, "unknown key '" + truncate_utf8(k->scalar, 40) + "' in " + what + "; allowed keys: " +
                           join(allowed_) + suggestion(k->scalar, allowed_));
    }
  }
}

const YamlNode& MapView::require(std::string_view key) const {
  const YamlNode* v = get(key);
  if (!v) {
    const std::string what = path_.empty() ? "the top level" : path_;
    loader_.fail(node_, what + " is missing the required key '" + std::string(key) + "'; allowed keys: " +
                            join(allowed_));
  }
  return *v;
}

// ------------------------------------------------------------------ limits --

void Loader::parse_limits(const YamlNode* n) {
  if (n) {
    MapView m(*this, *n, "limits", {"max_samples", "max_robots", "max_facets", "max_output_bytes"});
    if (auto* v = m.get("max_samples")) limits_.max_samples = integer(*v, m.path("max_samples"), 1, 1'000'000'000'000);
    if (auto* v = m.get("max_robots")) limits_.max_robots = integer(*v, m.path("max_robots"), 1, 1'000'000);
    if (auto* v = m.get("max_facets")) limits_.max_facets = integer(*v, m.path("max_facets"), 3, 1'000'000);
    if (auto* v = m.get("max_output_bytes")) {
      limits_.max_output_bytes = integer(*v, m.path("max_output_bytes"), 1, 1'000'000'000'000'000);
    }
  }
  const auto apply = [](std::int64_t& field, const std::optional<std::int64_t>& o, const char* name,
                        std::int64_t lo, std::int64_t hi) {
    if (!o) return;
    if (*o < lo || *o > hi) {
      throw InputError(std::string("the limit ") + name + " must be in [" + std::to_string(lo) + ", " +
                       std::to_string(hi) + "] (got " + std::to_string(*o) + ")");
    }
    field = *o;
  };
  apply(limits_.max_samples, options_.max_samples, "max_samples", 1, 1'000'000'000'000);
  apply(limits_.max_robots, options_.max_robots, "max_robots", 1, 1'000'000);
  apply(limits_.max_facets, options_.max_facets, "max_facets", 3, 1'000'000);
  apply(limits_.max_output_bytes, options_.max_output_bytes, "max_output_bytes", 1, 1'000'000'000'000'000);
}

// -------------------------------------------------------------------- sets --

Polytope Loader::build_polytope(const YamlNode& n, const std::string& path, const SetShape& shape) const {
  Polytope p;
  try {
    if (const auto* poly = std::get_if<PolygonShape>(&shape)) {
      p = Polytope::regular_polygon(poly->facets, poly->radius, poly->center, poly->rotation);
    } else if (const auto* hull = std::get_if<VerticesShape>(&shape)) {
      p = Polytope::convex_hull(hull->points);
    } else if (const auto* rows = std::get_if<HalfplanesShape>(&shape)) {
      p = Polytope::from_halfplanes(rows->rows);
    } else if (const auto* box = std::get_if<BoxShape>(&shape)) {
      p = Polytope::box(box->min, box->max);
    }
  } catch (const GeometryError& e) {
    fail(n, path + " is not a valid set: " + e.what() +
                "; a set needs a non-degenerate shape (see docs/scenarios.md)");
  }
  if (p.is_empty()) {
    fail(n, path + " is empty: no point satisfies all of its constraints " + p.to_string() +
                "; a set must contain at least one point");
  }
  return p;
}

SetSpec Loader::parse_set(const YamlNode& n, const std::string& path, bool allow_reference) {
  if (allow_reference && n.kind == NodeKind::kScalar) {
    const auto it = set_index_.find(n.scalar);
    if (it == set_index_.end()) {
      std::vector<std::string> names;
      for (const auto& s : sets_) names.push_back(s.name);
      fail(n, path + ": " + undefined("set", n.scalar, names));
    }
    return sets_[it->second];
  }
  static const std::vector<std::string> kShapes = {"polygon", "vertices", "halfplanes", "box"};
  if (n.kind != NodeKind::kMap) {
    fail(n, path + " must be a set: " + std::string(allow_reference ? "the name of a set under 'sets', or " : "") +
                "a mapping with one of polygon, vertices, halfplanes, box (got " + describe(n) + ")");
  }
  MapView m(*this, n, path, {"polygon", "vertices", "halfplanes", "box", "hard"});
  const YamlNode* shape_key = nullptr;
  std::string shape_name;
  for (const auto& [k, v] : n.entries()) {
    if (std::find(kShapes.begin(), kShapes.end(), k->scalar) == kShapes.end()) continue;
    if (shape_key) {
      fail(*k, path + " has both '" + shape_name + "' and '" + k->scalar +
                   "'; a set has exactly one of polygon, vertices, halfplanes, box");
    }
    shape_key = k;
    shape_name = k->scalar;
  }
  if (!shape_key) fail(n, path + " has no shape; a set has exactly one of polygon, vertices, halfplanes, box");

  SetSpec out;
  out.where = at(n);
  if (auto* h = m.get("hard")) out.hard = boolean(*h, m.path("hard"));
  const YamlNode& v = *m.get(shape_name);
  const std::string vpath = m.path(shape_name);
  if (shape_name == "polygon") {
    MapView pm(*this, v, vpath, {"facets", "radius", "center", "rotation"});
    PolygonShape s;
    s.facets = static_cast<int>(integer(pm.require("facets"), pm.path("facets"), 3, limits_.max_facets,
                                        "raise limits.max_facets to allow more"));
    s.radius = number(pm.require("radius"), pm.path("radius"), Range::positive(kMaxCoordinate, "m"));
    if (auto* c = pm.get("center")) s.center = point(*c, pm.path("center"));
    if (auto* r = pm.get("rotation")) s.rotation = number(*r, pm.path("rotation"), Range::symmetric(kMaxAngle, "rad"));
    if (s.center.cwiseAbs().maxCoeff() + s.radius > kMaxCoordinate) {
      fail(v, vpath + " reaches beyond the coordinate range; allowed: |x|, |y| <= " +
                  format_number(kMaxCoordinate) + " m");
    }
    out.shape = s;
  } else if (shape_name == "vertices") {
    VerticesShape s;
    s.points = points(v, vpath, 3, "vertices");
    out.shape = std::move(s);
  } else if (shape_name == "halfplanes") {
    expect_list(v, vpath, "rows [a1, a2, b]");
    check_count(v, vpath, v.items().size(), "rows");
    HalfplanesShape s;
    for (std::size_t i = 0; i < v.items().size(); ++i) {
      const YamlNode& row = *v.items()[i];
      const std::string rpath = index_path(vpath, i);
      if (row.kind != NodeKind::kSequence || row.items().size() != 3) {
        fail(row, rpath + " must be a row [a1, a2, b] meaning a1*x + a2*y <= b (got " + describe_shape(row) + ")");
      }
      const Range r = Range::symmetric(kMaxCoordinate, "");
      const auto abc = row.items();
      Eigen::Vector3d e(number(*abc[0], index_path(rpath, 0), r), number(*abc[1], index_path(rpath, 1), r),
                        number(*abc[2], index_path(rpath, 2), r));
      if (e[0] == 0.0 && e[1] == 0.0) {
        fail(row, rpath + " has a zero normal (a1 = a2 = 0); a half-plane needs (a1, a2) != (0, 0)");
      }
      s.rows.push_back(e);
    }
    out.shape = std::move(s);
  } else {
    MapView bm(*this, v, vpath, {"min", "max"});
    BoxShape s;
    s.min = point(bm.require("min"), bm.path("min"));
    s.max = point(bm.require("max"), bm.path("max"));
    if (!(s.min.array() < s.max.array()).all()) {
      fail(v, vpath + " has min [" + format_number(s.min.x()) + ", " + format_number(s.min.y()) + "] not below max [" +
                  format_number(s.max.x()) + ", " + format_number(s.max.y()) + "]; a box needs min < max in x and y");
    }
    out.shape = s;
  }
  out.polytope = build_polytope(v, vpath, out.shape);
  return out;
}

// ---------------------------------------------------------------- profiles --

ProfileSpec Loader::parse_profile(const YamlNode& n, const std::string& path) const {
  static const std::vector<std::string> kWords = {"forward", "turn_left", "zero", "elliptic"};
  static const std::vector<std::string> kKinds = {"constant", "goto", "sum", "scale"};
  ProfileSpec p;
  p.where = at(n);
  const auto simple = [&](ProfileSpec::Kind k) {
    ProfileSpec q;
    q.kind = k;
    q.where = at(n);
    return q;
  };
  if (n.kind == NodeKind::kScalar) {
    if (n.scalar == "forward") return simple(ProfileSpec::Kind::kForward);
    if (n.scalar == "turn_left") return simple(ProfileSpec::Kind::kTurnLeft);
    if (n.scalar == "zero") return simple(ProfileSpec::Kind::kZero);
    if (n.scalar == "elliptic") {
      p.kind = ProfileSpec::Kind::kSum;
      p.terms = {simple(ProfileSpec::Kind::kForward), simple(ProfileSpec::Kind::kTurnLeft)};
      return p;
    }
    fail(n, "unknown profile '" + truncate_utf8(n.scalar, 40) + "' at " + path +
                "; allowed: forward, turn_left, zero, elliptic, or a mapping with one of constant, goto, sum, scale" +
                suggestion(n.scalar, kWords));
  }
  if (n.kind != NodeKind::kMap) {
    fail(n, path + " must be a profile: forward, turn_left, zero, elliptic, or a mapping with one of constant, "
                "goto, sum, scale (got " + describe(n) + ")");
  }
  MapView m(*this, n, path, kKinds);
  if (n.entries().size() != 1) {
    fail(n, path + " has " + std::to_string(n.entries().size()) +
                " keys; a profile mapping has exactly one of constant, goto, sum, scale");
  }
  const std::string kind = n.entries()[0].first->scalar;
  const YamlNode& v = *n.entries()[0].second;
  const std::string vpath = m.path(kind);
  if (kind == "constant") {
    if (v.kind != NodeKind::kSequence || v.items().size() != 3) {
      fail(v, vpath + " must be [xdot, ydot, thetadot] in m/s, m/s, rad/s (got " + describe_shape(v) + ")");
    }
    p.kind = ProfileSpec::Kind::kConstant;
    p.constant = Eigen::Vector3d(number(*v.items()[0], index_path(vpath, 0), Range::symmetric(kMaxSpeed, "m/s")),
                                 number(*v.items()[1], index_path(vpath, 1), Range::symmetric(kMaxSpeed, "m/s")),
                                 number(*v.items()[2], index_path(vpath, 2), Range::symmetric(kMaxRate, "rad/s")));
  } else if (kind == "goto") {
    MapView g(*this, v, vpath, {"point", "speed", "gain", "slow_radius"});
    p.kind = ProfileSpec::Kind::kGoto;
    p.point = point(g.require("point"), g.path("point"));
    p.speed = number(g.require("speed"), g.path("speed"), Range::positive(kMaxSpeed, "m/s"));
    if (auto* x = g.get("gain")) p.gain = number(*x, g.path("gain"), Range::positive(kMaxRate, "1/s"));
    if (auto* x = g.get("slow_radius")) {
      p.slow_radius = number(*x, g.path("slow_radius"), Range::positive(kMaxCoordinate, "m"));
    }
  } else if (kind == "sum") {
    expect_list(v, vpath, "profiles");
    if (v.items().empty()) fail(v, vpath + " is empty; a sum needs at least one profile");
    p.kind = ProfileSpec::Kind::kSum;
    const auto terms = v.items();
    for (std::size_t i = 0; i < terms.size(); ++i) p.terms.push_back(parse_profile(*terms[i], index_path(vpath, i)));
  } else {
    MapView s(*this, v, vpath, {"by", "profile"});
    p.kind = ProfileSpec::Kind::kScale;
    p.factor = number(s.require("by"), s.path("by"), Range::symmetric(kMaxProfileScale, ""));
    p.terms.push_back(parse_profile(s.require("profile"), s.path("profile")));
  }
  return p;
}

// --------------------------------------------------------------- behaviors --

TimeWindow Loader::parse_window(const YamlNode& n, const std::string& path) const {
  if (n.kind != NodeKind::kSequence || n.items().size() != 2) {
    fail(n, path + " must be a time window [t0, t1] in seconds (got " + describe_shape(n) + ")");
  }
  TimeWindow w;
  w.t0 = number(*n.items()[0], index_path(path, 0), Range::non_negative(kMaxTime, "s"));
  w.t1 = number(*n.items()[1], index_path(path, 1), Range::non_negative(kMaxTime, "s"));
  if (!(w.t0 < w.t1)) {
    fail(n, path + " is empty: [" + format_number(w.t0) + ", " + format_number(w.t1) +
                "]; a window needs t0 < t1");
  }
  return w;
}

void Loader::put_in_file_order(std::vector<BehaviorSpec>& resolved) const {
  // resolved[node.index] goes to position p of its node: the permutation's
  // cycles, each moved along through one spare.
  const std::size_t n = behavior_nodes_.size();
  VIABOT_ASSERT(resolved.size() == n, "every named behavior is resolved once");
  std::vector<char> placed(n, 0);
  for (std::size_t start = 0; start < n; ++start) {
    if (placed[start]) continue;
    BehaviorSpec spare = std::move(resolved[start]);
    std::size_t p = start;
    for (;;) {
      placed[p] = 1;
      const std::size_t from = behavior_nodes_[p].index;
      if (from == start) break;
      resolved[p] = std::move(resolved[from]);
      p = from;
    }
    resolved[p] = std::move(spare);
  }
}

const BehaviorSpec& Loader::resolve_behavior(const YamlNode& ref, const std::string& path,
                                             const std::string& name) {
  const auto it = behavior_index_.find(name);
  if (it == behavior_index_.end()) {
    std::vector<std::string> names;
    for (const auto& b : behavior_nodes_) names.push_back(b.name);
    fail(ref, path + ": " + undefined("behavior", name, names));
  }
  NamedBehaviorNode& node = behavior_nodes_[it->second];
  if (node.state == NamedBehaviorNode::State::kDone) return behaviors_[node.index];
  if (node.state == NamedBehaviorNode::State::kInProgress) {
    auto start = std::find(resolving_.begin(), resolving_.end(), name);
    std::vector<std::string> cycle(start, resolving_.end());
    cycle.push_back(name);
    fail(ref, path + " closes a reference cycle: " + join(cycle, " -> ") +
                  "; a composition may not contain itself");
  }
  node.state = NamedBehaviorNode::State::kInProgress;
  resolving_.push_back(name);
  BehaviorSpec b = parse_behavior(*node.value, "behaviors." + name, name, false);
  resolving_.pop_back();
  node.state = NamedBehaviorNode::State::kDone;
  node.index = behaviors_.size();
  behaviors_.push_back(std::move(b));
  return behaviors_.back();
}

BehaviorSpec Loader::parse_behavior(const YamlNode& n, const std::string& path, const std::string& name,
                                    bool allow_reference) {
  static const std::vector<std::string> kSpecial = {"compose", "obstacle_avoidance", "avoid_robots",
                                                    "follow", "patrol", "intercept"};
  static const std::vector<std::string> kBasic = {"set", "profile", "window", "hard_set"};
  if (allow_reference && n.kind == NodeKind::kScalar) return resolve_behavior(n, path, n.scalar);
  if (n.kind != NodeKind::kMap) {
    fail(n, path + " must be a behavior: " + std::string(allow_reference ? "the name of a behavior, or " : "") +
                "a mapping with set/profile/window/hard_set or one of " + join(kSpecial) + " (got " +
                describe(n) + ")");
  }
  std::vector<std::string> allowed = kBasic;
  allowed.insert(allowed.end(), kSpecial.begin(), kSpecial.end());
  MapView m(*this, n, path, allowed);
  std::string special;
  const YamlNode* first_basic = nullptr;
  for (const auto& [k, v] : n.entries()) {
    const bool is_special = std::find(kSpecial.begin(), kSpecial.end(), k->scalar) != kSpecial.end();
    if (is_special) {
      if (!special.empty() || first_basic) {
        fail(*k, path + " mixes '" + (special.empty() ? first_basic->scalar : special) + "' with '" + k->scalar +
                     "'; a behavior is either {set, profile, window, hard_set} or exactly one of " + join(kSpecial));
      }
      special = k->scalar;
    } else {
      if (!special.empty()) {
        fail(*k, path + " mixes '" + special + "' with '" + k->scalar +
                     "'; a behavior is either {set, profile, window, hard_set} or exactly one of " + join(kSpecial));
      }
      if (!first_basic) first_basic = k;
    }
  }
  if (special.empty() && !first_basic) {
    fail(n, path + " is an empty behavior; give a set and/or a profile, or one of " + join(kSpecial));
  }

  BehaviorSpec b;
  b.name = name;
  b.where = at(n);
  if (special.empty()) {
    BasicBehavior basic;
    if (auto* s = m.get("set")) basic.set = parse_set(*s, m.path("set"), true);
    if (auto* p = m.get("profile")) basic.profile = parse_profile(*p, m.path("profile"));
    else basic.profile.where = at(n);
    if (auto* w = m.get("window")) basic.window = parse_window(*w, m.path("window"));
    if (auto* h = m.get("hard_set")) {
      basic.hard_set = parse_set(*h, m.path("hard_set"), true);
      basic.hard_set->hard = true;
    }
    b.kind = std::move(basic);
    return b;
  }
  const YamlNode& v = *m.get(special);
  const std::string vpath = m.path(special);
  if (special == "compose") {
    expect_list(v, vpath, "behavior names");
    if (v.items().empty()) fail(v, vpath + " is empty; a composition needs at least one behavior name");
    check_count(v, vpath, v.items().size(), "parts");
    ComposeBehavior c;
    for (std::size_t i = 0; i < v.items().size(); ++i) {
      const std::string ipath = index_path(vpath, i);
      const std::string part = identifier(*v.items()[i], ipath);
      c.names.push_back(part);
      c.parts.push_back(resolve_behavior(*v.items()[i], ipath, part));
    }
    check_composition(c, v, vpath);
    b.kind = std::move(c);
  } else if (special == "obstacle_avoidance") {
    MapView o(*this, v, vpath, {"obstacles", "polygons", "safety_distance", "width"});
    ObstacleAvoidanceBehavior oa;
    if (auto* x = o.get("obstacles")) oa.points = points(*x, o.path("obstacles"), 0, "obstacles");
    if (auto* x = o.get("polygons")) {
      const std::string ppath = o.path("polygons");
      expect_list(*x, ppath, "polygons [[x, y], ...]");
      check_count(*x, ppath, x->items().size(), "polygons");
      for (std::size_t i = 0; i < x->items().size(); ++i) {
        ObstaclePolygon poly;
        poly.vertices = points(*x->items()[i], index_path(ppath, i), 3, "vertices");
        poly.polytope = build_polytope(*x->items()[i], index_path(ppath, i), VerticesShape{poly.vertices});
        oa.polygons.push_back(std::move(poly));
      }
    }
    oa.safety_distance = number(o.require("safety_distance"), o.path("safety_distance"),
                                Range::positive(kMaxCoordinate, "m"));
    oa.width = number(o.require("width"), o.path("width"), Range::positive(kMaxCoordinate, "m"));
    b.kind = std::move(oa);
  } else if (special == "avoid_robots") {
    MapView a(*this, v, vpath, {"radius", "range", "pass_gain", "yield_gain", "slide_speed"});
    AvoidRobotsBehavior ar;
    ar.radius = number(a.require("radius"), a.path("radius"), Range::positive(kMaxCoordinate, "m"));
    ar.range = number(a.require("range"), a.path("range"), Range::positive(kMaxCoordinate, "m"));
    if (!(ar.range > 2.0 * ar.radius)) {
      fail(a.require("range"), a.path("range") + " must be > 2*radius = " + format_number(2.0 * ar.radius) +
                                   " m (got " + format_number(ar.range) +
                                   "), so that a neighbour is seen before the safety disks touch");
    }
    // The liveness gains (docs/fleet.md); optional, the task's defaults.
    if (auto* x = a.get("pass_gain")) {
      ar.pass_gain = number(*x, a.path("pass_gain"), Range::non_negative(kMaxRate, "rad/s"));
    }
    if (auto* x = a.get("yield_gain")) {
      ar.yield_gain = number(*x, a.path("yield_gain"), Range::non_negative(kMaxSpeed, "m/s"));
    }
    if (auto* x = a.get("slide_speed")) {
      ar.slide_speed = number(*x, a.path("slide_speed"), Range::non_negative(kMaxSpeed, "m/s"));
    }
    b.kind = ar;
  } else if (special == "follow") {
    MapView f(*this, v, vpath, {"leader", "offset", "set", "delay", "profile"});
    FollowBehavior fb;
    const YamlNode& leader = f.require("leader");
    fb.leader = identifier(leader, f.path("leader"));
    fb.leader_where = at(leader);
    if (std::find(robot_names_.begin(), robot_names_.end(), fb.leader) == robot_names_.end()) {
      fail(leader, f.path("leader") + ": " + undefined("robot", fb.leader, robot_names_) +
                       " (a leader must be a robot)");
    }
    fb.offset = point(f.require("offset"), f.path("offset"));
    fb.set = parse_set(f.require("set"), f.path("set"), true);
    if (auto* d = f.get("delay")) fb.delay = number(*d, f.path("delay"), Range::non_negative(kMaxTime, "s"));
    if (auto* p = f.get("profile")) fb.profile = parse_profile(*p, f.path("profile"));
    b.kind = std::move(fb);
  } else if (special == "patrol") {
    MapView p(*this, v, vpath, {"waypoints", "closed", "width", "speed", "tolerance"});
    PatrolBehavior pb;
    const YamlNode& wp = p.require("waypoints");
    pb.waypoints = points(wp, p.path("waypoints"), 2, "waypoints");
    for (std::size_t i = 1; i < pb.waypoints.size(); ++i) {
      if (pb.waypoints[i] == pb.waypoints[i - 1]) {
        fail(*wp.items()[i], index_path(p.path("waypoints"), i) +
                               " repeats the previous waypoint; consecutive waypoints must differ (a leg needs a length)");
      }
    }
    if (auto* c = p.get("closed")) pb.closed = boolean(*c, p.path("closed"));
    if (pb.closed && pb.waypoints.size() > 2 && pb.waypoints.back() == pb.waypoints.front()) {
      fail(*wp.items().back(), index_path(p.path("waypoints"), pb.waypoints.size() - 1) +
                                 " repeats the first waypoint of a closed route; closed routes return to the "
                                 "first waypoint by themselves");
    }
    pb.width = number(p.require("width"), p.path("width"), Range::positive(kMaxCoordinate, "m"));
    pb.speed = number(p.require("speed"), p.path("speed"), Range::positive(kMaxSpeed, "m/s"));
    pb.tolerance = pb.width / 2.0;
    if (auto* t = p.get("tolerance")) pb.tolerance = number(*t, p.path("tolerance"), Range::positive(kMaxCoordinate, "m"));
    b.kind = std::move(pb);
  } else {  // intercept
    MapView i(*this, v, vpath, {"intruder", "slots", "radius", "facets"});
    InterceptBehavior ib;
    const YamlNode& who = i.require("intruder");
    ib.intruder = identifier(who, i.path("intruder"));
    ib.intruder_where = at(who);
    if (std::find(intruder_names_.begin(), intruder_names_.end(), ib.intruder) == intruder_names_.end()) {
      fail(who, i.path("intruder") + ": " + undefined("intruder", ib.intruder, intruder_names_));
    }
    if (auto* s = i.get("slots")) ib.slots = points(*s, i.path("slots"), 1, "slots");
    ib.radius = number(i.require("radius"), i.path("radius"), Range::positive(kMaxCoordinate, "m"));
    if (auto* f = i.get("facets")) {
      ib.facets = static_cast<int>(integer(*f, i.path("facets"), 3, limits_.max_facets,
                                           "raise limits.max_facets to allow more"));
    }
    b.kind = std::move(ib);
  }
  return b;
}

// The static parts of a composition (Def. 6): their windows and sets must
// intersect. Moving sets (formation, interception, obstacle avoidance) are
// only known at run time and are not checked here.
void Loader::check_composition(const ComposeBehavior& c, const YamlNode& n, const std::string& path) const {
  struct Leaf {
    std::string name;
    const BasicBehavior* basic;
  };
  std::vector<Leaf> leaves;
  const auto walk = [&](const auto& self, const BehaviorSpec& b) -> void {
    if (const auto* basic = std::get_if<BasicBehavior>(&b.kind)) leaves.push_back({b.name, basic});
    if (const auto* comp = std::get_if<ComposeBehavior>(&b.kind)) {
      for (const auto& part : comp->parts) self(self, part);
    }
  };
  for (const auto& part : c.parts) walk(walk, part);

  const Leaf* latest_start = nullptr;
  const Leaf* earliest_end = nullptr;
  for (const auto& leaf : leaves) {
    if (!leaf.basic->window) continue;
    if (!latest_start || leaf.basic->window->t0 > latest_start->basic->window->t0) latest_start = &leaf;
    if (!earliest_end || leaf.basic->window->t1 < earliest_end->basic->window->t1) earliest_end = &leaf;
  }
  if (latest_start && !(latest_start->basic->window->t0 < earliest_end->basic->window->t1)) {
    const auto& a = *latest_start->basic->window;
    const auto& e = *earliest_end->basic->window;
    fail(n, path + ": the time windows of '" + earliest_end->name + "' [" + format_number(e.t0) + ", " +
                format_number(e.t1) + "] and '" + latest_start->name + "' [" + format_number(a.t0) + ", " +
                format_number(a.t1) + "] do not overlap; composed windows must intersect (Def. 6: tau = [max t0, min t1])");
  }

  struct NamedSet {
    std::string label;
    const Polytope* set;
  };
  std::vector<NamedSet> sets;
  for (const auto& leaf : leaves) {
    const auto label = [&](const SetSpec& s, const char* role) {
      return "'" + leaf.name + "' (" + role + (s.name.empty() ? std::string(" inline") : " '" + s.name + "'") + ")";
    };
    if (leaf.basic->set) sets.push_back({label(*leaf.basic->set, "set"), &leaf.basic->set->polytope});
    if (leaf.basic->hard_set) sets.push_back({label(*leaf.basic->hard_set, "hard_set"), &leaf.basic->hard_set->polytope});
  }
  if (sets.size() < 2) return;
  Polytope all = *sets[0].set;
  for (std::size_t i = 1; i < sets.size(); ++i) all = all.intersect(*sets[i].set);
  if (!all.is_empty()) return;
  // Helly's theorem in the plane: some three (or fewer) of the sets already
  // have an empty intersection. Name the smallest such subset.
  const auto report = [&](std::vector<std::size_t> idx) {
    std::vector<std::string> labels;
    for (auto i : idx) labels.push_back(sets[i].label);
    fail(n, path + ": the sets of " + join(labels, " and ") +
                " have an empty intersection; the sets of a composition must intersect (Def. 6: C = C1 ∩ C2 ∩ ...)");
  };
  const std::size_t k = sets.size();
  for (std::size_t i = 0; i < k; ++i) {
    for (std::size_t j = i + 1; j < k; ++j) {
      if (sets[i].set->intersect(*sets[j].set).is_empty()) report({i, j});
    }
  }
  for (std::size_t i = 0; i < k; ++i) {
    for (std::size_t j = i + 1; j < k; ++j) {
      const Polytope ij = sets[i].set->intersect(*sets[j].set);
      for (std::size_t l = j + 1; l < k; ++l) {
        if (ij.intersect(*sets[l].set).is_empty()) report({i, j, l});
      }
    }
  }
  fail(n, path + ": the sets of the composition have an empty intersection; the sets of a composition must "
              "intersect (Def. 6)");
}

// ------------------------------------------------------- robots, intruders --

ModelSpec Loader::parse_model(const YamlNode& n, const std::string& path) const {
  if (n.kind != NodeKind::kMap) {
    fail(n, path + " must be a mapping {type: unicycle|car, ...} (got " + describe(n) + ")");
  }
  const YamlNode* type = nullptr;
  for (const auto& [k, v] : n.entries()) {
    if (k->scalar == "type") type = v;
  }
  if (!type) fail(n, path + " is missing the required key 'type'; allowed types: unicycle, car");
  const std::string t = type->kind == NodeKind::kScalar ? type->scalar : std::string();
  // What the models refuse beyond each parameter's own range (src/models):
  // a bound below the smallest normal double, and a bound on |omega| made of
  // two parameters that under- or overflows. Refused here, at the file's
  // line, as the model would refuse it later without one.
  const auto model_bound = [&](const YamlNode& at, const std::string& what, double value, double hi,
                               const char* unit) {
    if (!(value >= std::numeric_limits<double>::min() && value <= hi)) {
      fail(at, path + ": " + what + " = " + format_exact(value) + " " + unit + " is not allowed; allowed: [" +
                   format_exact(std::numeric_limits<double>::min()) + ", " + format_number(hi) + "] " + unit +
                   " (the models' bound, which must not under- or overflow)");
    }
  };
  if (t == "unicycle") {
    MapView m(*this, n, path, {"type", "v_max", "w_max", "w_scale"});
    UnicycleModelSpec u;
    u.v_max = number(m.require("v_max"), m.path("v_max"), Range::positive(kMaxSpeed, "m/s"));
    model_bound(m.require("v_max"), "v_max", u.v_max, kMaxSpeed, "m/s");
    u.w_max = number(m.require("w_max"), m.path("w_max"), Range::positive(kMaxRate, "rad/s"));
    const YamlNode* w = m.get("w_scale");
    if (w) u.w_scale = number(*w, m.path("w_scale"), Range::positive(1.0, ""));
    model_bound(w ? *w : m.require("w_max"), "w_scale * w_max", u.w_scale * u.w_max, kMaxRate, "rad/s");
    return u;
  }
  if (t == "car") {
    MapView m(*this, n, path, {"type", "v_max", "r_min"});
    CarModelSpec c;
    c.v_max = number(m.require("v_max"), m.path("v_max"), Range::positive(kMaxSpeed, "m/s"));
    model_bound(m.require("v_max"), "v_max", c.v_max, kMaxSpeed, "m/s");
    c.r_min = number(m.require("r_min"), m.path("r_min"), Range::positive(kMaxCoordinate, "m"));
    model_bound(m.require("r_min"), "v_max / r_min", c.v_max / c.r_min, kMaxCoordinate, "rad/s");
    return c;
  }
  fail(*type, path + ".type must be one of unicycle, car (got " + describe(*type) + ")" +
                  suggestion(t, {"unicycle", "car"}));
}

RobotSpec Loader::parse_robot(const YamlNode& n, const std::string& path) {
  MapView m(*this, n, path, {"name", "model", "start", "behavior"});
  RobotSpec r;
  r.where = at(n);
  r.name = identifier(m.require("name"), m.path("name"));
  r.model = parse_model(m.require("model"), m.path("model"));
  const YamlNode& s = m.require("start");
  if (s.kind != NodeKind::kSequence || s.items().size() != 3) {
    fail(s, m.path("start") + " must be a pose [x, y, theta] in m, m, rad (got " + describe_shape(s) + ")");
  }
  const auto pose = s.items();
  const std::string start = m.path("start");
  r.start = Eigen::Vector3d(number(*pose[0], index_path(start, 0), Range::symmetric(kMaxCoordinate, "m")),
                            number(*pose[1], index_path(start, 1), Range::symmetric(kMaxCoordinate, "m")),
                            number(*pose[2], index_path(start, 2), Range::symmetric(kMaxAngle, "rad")));
  r.behavior = parse_behavior(m.require("behavior"), m.path("behavior"), "", true);
  return r;
}

std::vector<Eigen::Vector3d> Loader::read_trajectory(const YamlNode& n, const std::string& path,
                                                     const std::filesystem::path& file) const {
  std::ifstream in(file, std::ios::binary);
  std::error_code ec;
  const bool regular = std::filesystem::is_regular_file(file, ec);
  if (!in || !regular) {
    fail(n, path + ": cannot read trajectory file '" + file.string() + "'; it must be a readable CSV file of t,x,y");
  }
  const std::string where = file.string();
  std::vector<Eigen::Vector3d> out;
  std::string line;
  int lineno = 0;
  std::size_t bytes = 0;
  const auto bad = [&](int col, const std::string& msg) {
    throw ScenarioError(SourceLocation{where, lineno, col},
                        msg + " (trajectory_file of " + path + " in " + file_ + ")");
  };
  while (std::getline(in, line)) {
    ++lineno;
    bytes += line.size() + 1;
    if (bytes > kMaxTrajectoryBytes) bad(1, "trajectory file larger than 64 MiB; allowed: at most 64 MiB");
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty()) continue;
    if (lineno == 1 && line == "t,x,y") continue;
    if (std::count(line.begin(), line.end(), ',') != 2) bad(1, "expected 3 comma-separated numbers t,x,y");
    double v[3];
    std::size_t pos = 0;
    for (int k = 0; k < 3; ++k) {
      const std::size_t end = k < 2 ? line.find(',', pos) : line.size();
      const std::string field = line.substr(pos, end - pos);
      const auto res = std::from_chars(field.data(), field.data() + field.size(), v[k]);
      if (!looks_numeric(field) || res.ec != std::errc() || !std::isfinite(v[k])) {
        bad(static_cast<int>(pos) + 1, "'" + truncate_utf8(field, 40) + "' is not a finite number; rows are t,x,y");
      }
      if (k > 0 && std::abs(v[k]) > kMaxCoordinate) {
        bad(static_cast<int>(pos) + 1, "coordinate " + field + " beyond the allowed range |x|, |y| <= 1e6 m");
      }
      pos = end + 1;
    }
    if (v[0] < 0.0 || v[0] > kMaxTime) bad(1, "time " + format_number(v[0]) + " outside [0, 1e7] s");
    if (!out.empty() && !(v[0] > out.back()[0])) bad(1, "times must increase strictly from row to row");
    out.emplace_back(v[0], v[1], v[2]);
  }
  if (out.empty()) {
    throw ScenarioError(SourceLocation{where, 1, 1},
                        "trajectory file has no samples; it needs rows t,x,y (trajectory_file of " + path + " in " +
                            file_ + ")");
  }
  return out;
}

IntruderSpec Loader::parse_intruder(const YamlNode& n, const std::string& path) const {
  MapView m(*this, n, path, {"name", "waypoints", "speed", "loop", "trajectory_file"});
  IntruderSpec s;
  s.where = at(n);
  s.name = identifier(m.require("name"), m.path("name"));
  const YamlNode* wp = m.get("waypoints");
  const YamlNode* tf = m.get("trajectory_file");
  if ((wp != nullptr) == (tf != nullptr)) {
    fail(wp ? *m.key_node("trajectory_file") : n,
         path + (wp ? " has both 'waypoints' and 'trajectory_file'" : " has neither 'waypoints' nor 'trajectory_file'") +
             "; an intruder has exactly one of them");
  }
  if (wp) {
    s.waypoints = points(*wp, m.path("waypoints"), 1, "waypoints");
    if (s.waypoints.size() >= 2) {
      s.speed = number(m.require("speed"), m.path("speed"), Range::positive(kMaxSpeed, "m/s"));
    } else if (auto* sp = m.get("speed")) {
      s.speed = number(*sp, m.path("speed"), Range::positive(kMaxSpeed, "m/s"));
    }
    if (auto* l = m.get("loop")) s.loop = boolean(*l, m.path("loop"));
    return s;
  }
  for (const char* k : {"speed", "loop"}) {
    if (m.get(k)) {
      fail(*m.key_node(k), path + " has '" + k + "' with 'trajectory_file'; the file gives the timing, allowed "
                                 "with trajectory_file: name");
    }
  }
  const std::string rel = text(*tf, m.path("trajectory_file"));
  if (!options_.allow_external_files) {
    fail(*tf, m.path("trajectory_file") + ": external files are disabled for this load; use waypoints");
  }
  std::filesystem::path p(rel);
  if (p.is_relative()) p = base_ / p;
  s.trajectory_file = p;
  s.trajectory = read_trajectory(*tf, m.path("trajectory_file"), p);
  return s;
}

void Loader::prepass_names(const YamlNode* robots, const YamlNode* intruders) {
  std::map<std::string, std::string> seen;  // name -> path of first use
  const auto scan = [&](const YamlNode* list, const char* section, std::vector<std::string>& names) {
    if (!list) return;
    expect_list(*list, section, section == std::string("robots") ? "robots" : "intruders");
    for (std::size_t i = 0; i < list->items().size(); ++i) {
      const YamlNode& item = *list->items()[i];
      const std::string ipath = index_path(section, i);
      if (item.kind != NodeKind::kMap) continue;  // reported when parsed
      for (const auto& [k, v] : item.entries()) {
        if (k->scalar != "name") continue;
        const std::string name = identifier(*v, ipath + ".name");
        auto [it, inserted] = seen.emplace(name, ipath);
        if (!inserted) {
          fail(*v, ipath + ".name '" + name + "' is already used by " + it->second +
                       "; robot and intruder names must be unique");
        }
        names.push_back(name);
      }
    }
  };
  scan(robots, "robots", robot_names_);
  scan(intruders, "intruders", intruder_names_);
}

// Leader references: no robot follows itself, no follower chain is a cycle,
// and (a warning) a follower can outrun its slot (DESIGN.md point 8).
void Loader::check_followers(ScenarioSpec& spec) const {
  const auto leaders_of = [](const BehaviorSpec& root) {
    std::vector<const FollowBehavior*> out;
    const auto walk = [&](const auto& self, const BehaviorSpec& b) -> void {
      if (const auto* f = std::get_if<FollowBehavior>(&b.kind)) out.push_back(f);
      if (const auto* c = std::get_if<ComposeBehavior>(&b.kind)) {
        for (const auto& p : c->parts) self(self, p);
      }
    };
    walk(walk, root);
    return out;
  };
  const auto top_speed = [](const ModelSpec& m) {
    if (const auto* u = std::get_if<UnicycleModelSpec>(&m)) return std::pair{u->v_max, u->w_scale * u->w_max};
    const auto& c = std::get<CarModelSpec>(m);
    return std::pair{c.v_max, c.v_max / c.r_min};
  };
  std::unordered_map<std::string, std::size_t> index;
  for (std::size_t i = 0; i < spec.robots.size(); ++i) index[spec.robots[i].name] = i;
  std::vector<std::vector<std::size_t>> edges(spec.robots.size());
  for (std::size_t i = 0; i < spec.robots.size(); ++i) {
    const RobotSpec& r = spec.robots[i];
    for (const FollowBehavior* f : leaders_of(r.behavior)) {
      if (f->leader == r.name) {
        throw ScenarioError(f->leader_where, "robots[" + std::to_string(i) + "] ('" + r.name +
                                                 "') follows itself; a leader must be another robot");
      }
      const std::size_t l = index.at(f->leader);
      edges[i].push_back(l);
      const auto [v_l, w_l] = top_speed(spec.robots[l].model);
      const double slot_speed = v_l + w_l * f->offset.norm();
      const double v_f = top_speed(r.model).first;
      if (!(v_f > slot_speed)) {
        spec.warnings.push_back({r.where, "robot '" + r.name + "' (v_max " + format_number(v_f) +
                                              " m/s) cannot outrun its slot behind '" + f->leader +
                                              "' (top speed " + format_number(slot_speed) +
                                              " m/s); once it falls behind it may never catch up"});
      }
    }
  }
  // Cycle search: colour 0 unvisited, 1 on the path, 2 done.
  std::vector<int> colour(spec.robots.size(), 0);
  std::vector<std::size_t> path;
  const auto dfs = [&](const auto& self, std::size_t u) -> void {
    colour[u] = 1;
    path.push_back(u);
    for (std::size_t w : edges[u]) {
      if (colour[w] == 1) {
        std::vector<std::string> names;
        for (auto it = std::find(path.begin(), path.end(), w); it != path.end(); ++it) {
          names.push_back(spec.robots[*it].name);
        }
        names.push_back(spec.robots[w].name);
        throw ScenarioError(spec.robots[u].behavior.where.line ? spec.robots[u].behavior.where : spec.robots[u].where,
                            "follower cycle " + join(names, " -> ") +
                                "; leader chains must end at a robot that follows no one");
      }
      if (colour[w] == 0) self(self, w);
    }
    path.pop_back();
    colour[u] = 2;
  };
  for (std::size_t i = 0; i < spec.robots.size(); ++i) {
    if (colour[i] == 0) dfs(dfs, i);
  }
}

// ------------------------------------------------------------------- top --

ScenarioSpec Loader::load(const YamlNode* root) {
  if (!root) {
    throw ScenarioError(SourceLocation{file_, 1, 1},
                        "the scenario is empty; it must be a mapping with at least dt, duration and robots");
  }
  if (root->kind != NodeKind::kMap) {
    fail(*root, "the top level must be a mapping with keys dt, duration, robots, ... (got " + describe(*root) + ")");
  }
  MapView top(*this, *root, "",
              {"description", "dt", "duration", "seed", "supervisor_period", "limits", "sets", "behaviors",
               "robots", "intruders", "sensing", "remedy"});
  ScenarioSpec spec;
  spec.file = file_;
  parse_limits(top.get("limits"));
  spec.limits = limits_;
  if (auto* d = top.get("description")) spec.description = text(*d, "description");

  const YamlNode& dt_node = top.require("dt");
  dt_ = spec.dt = number(dt_node, "dt", Range{kMinDt, kMaxDt, false, false, "s"});
  const YamlNode& duration_node = top.require("duration");
  duration_ = spec.duration = number(duration_node, "duration", Range::positive(kMaxTime, "s"));
  if (spec.duration < spec.dt) {
    fail(duration_node, "duration must be >= dt = " + format_number(spec.dt) + " s (got " + duration_node.scalar + ")");
  }
  // A whole number of samples, by the simulator's own rule (a ratio within
  // 1e-9 of a whole number, 60 / 0.01 = 6000.000000000001, is one).
  const double samples_ratio = spec.duration / spec.dt;
  const double whole_samples = std::round(samples_ratio);
  if (std::abs(samples_ratio - whole_samples) > 1e-9 * std::max(1.0, samples_ratio)) {
    const double below = std::floor(samples_ratio) * spec.dt, above = std::ceil(samples_ratio) * spec.dt;
    fail(duration_node, "duration must be a whole multiple of dt = " + format_number(spec.dt) + " s (got " +
                            duration_node.scalar + "); allowed: " + format_number(below) + " or " +
                            format_number(above) + " s, for example");
  }
  if (auto* s = top.get("seed")) {
    if (s->kind == NodeKind::kScalar && !s->quoted && !s->scalar.empty() &&
        std::all_of(s->scalar.begin(), s->scalar.end(), [](char c) { return c >= '0' && c <= '9'; })) {
      const auto res = std::from_chars(s->scalar.data(), s->scalar.data() + s->scalar.size(), spec.seed);
      if (res.ec != std::errc()) fail(*s, "seed must be an integer in [0, 18446744073709551615] (got " + s->scalar + ")");
    } else {
      spec.seed = static_cast<std::uint64_t>(integer(*s, "seed", 0, kMaxExactInteger));
    }
  }
  spec.supervisor_period = spec.dt;
  if (auto* sp = top.get("supervisor_period")) {
    spec.supervisor_period = number(*sp, "supervisor_period", Range{spec.dt, spec.duration, false, false, "s"});
    const double k = std::round(spec.supervisor_period / spec.dt);
    if (std::abs(spec.supervisor_period - k * spec.dt) > 1e-9 * spec.supervisor_period) {
      fail(*sp, "supervisor_period must be a whole multiple of dt = " + format_number(spec.dt) + " s (got " +
                    sp->scalar + ")");
    }
  }

  const YamlNode& robots = top.require("robots");
  expect_list(robots, "robots", "robots");
  if (robots.items().empty()) fail(robots, "robots is empty; a scenario needs at least one robot");
  const auto robot_count = static_cast<std::int64_t>(robots.items().size());
  if (robot_count > limits_.max_robots) {
    fail(robots, "robots has " + std::to_string(robot_count) + " robots, more than limits.max_robots = " +
                     std::to_string(limits_.max_robots) + "; raise limits.max_robots (or the command-line limit)");
  }
  // Samples, before anything else is built: duration / dt steps.
  const auto steps = static_cast<std::int64_t>(whole_samples);
  spec.samples_per_robot = steps + 1;
  const double robot_samples = static_cast<double>(robot_count) * static_cast<double>(spec.samples_per_robot);
  if (robot_samples > static_cast<double>(limits_.max_samples)) {
    char count[32];
    std::snprintf(count, sizeof count, "%.0f", robot_samples);
    fail(duration_node, "the run needs " + std::string(count) + " robot-samples (" +
                            std::to_string(robot_count) + " robots x " + std::to_string(spec.samples_per_robot) +
                            " samples of duration/dt), more than limits.max_samples = " +
                            std::to_string(limits_.max_samples) +
                            "; raise limits.max_samples (or the command-line limit), increase dt or shorten duration");
  }
  // The rows the run will write: samples 0, K, 2K, … and the last (the
  // simulator's rule), or none.
  const std::int64_t every = std::max<std::int64_t>(1, options_.record_every);
  const std::int64_t rows_per_robot =
      options_.trajectory ? steps / every + 1 + (steps % every != 0 ? 1 : 0) : 0;
  const double bytes = static_cast<double>(robot_count) * static_cast<double>(rows_per_robot) *
                       static_cast<double>(Limits::kEstimatedBytesPerSample);
  if (bytes > static_cast<double>(limits_.max_output_bytes)) {
    fail(duration_node, "the run's trajectory is estimated at " + format_number(bytes) +
                            " bytes, more than limits.max_output_bytes = " + std::to_string(limits_.max_output_bytes) +
                            "; raise limits.max_output_bytes, record fewer rows (--record-every, --no-trajectory), "
                            "increase dt or shorten duration");
  }

  const YamlNode* intruders = top.get("intruders");
  prepass_names(&robots, intruders);

  if (auto* sets = top.get("sets")) {
    expect(*sets, NodeKind::kMap, "sets", "a mapping of set names to sets");
    for (const auto& [k, v] : sets->entries()) {
      const std::string name = identifier(*k, "sets key");
      SetSpec s = parse_set(*v, "sets." + name, false);
      s.name = name;
      set_index_[name] = sets_.size();
      sets_.push_back(std::move(s));
    }
  }
  spec.sets = sets_;

  if (intruders) {
    for (std::size_t i = 0; i < intruders->items().size(); ++i) {
      spec.intruders.push_back(parse_intruder(*intruders->items()[i], index_path("intruders", i)));
    }
  }

  if (auto* behaviors = top.get("behaviors")) {
    expect(*behaviors, NodeKind::kMap, "behaviors", "a mapping of behavior names to behaviors");
    for (const auto& [k, v] : behaviors->entries()) {
      NamedBehaviorNode node;
      node.name = identifier(*k, "behaviors key");
      node.key = k;
      node.value = v;
      behavior_index_[node.name] = behavior_nodes_.size();
      behavior_nodes_.push_back(std::move(node));
    }
    behaviors_.reserve(behavior_nodes_.size());
    for (const auto& node : behavior_nodes_) resolve_behavior(*node.key, "behaviors." + node.name, node.name);
  }

  spec.robots.reserve(robots.items().size());
  for (std::size_t i = 0; i < robots.items().size(); ++i) {
    spec.robots.push_back(parse_robot(*robots.items()[i], index_path("robots", i)));
  }
  // File order, whatever order the references resolved them in: permuted
  // in place and handed over, now that no robot will copy one. (Copied, a
  // scenario of 10⁴ robots with a behavior each held them twice.)
  put_in_file_order(behaviors_);
  spec.behaviors = std::move(behaviors_);

  spec.sensing.period = spec.supervisor_period;
  if (auto* s = top.get("sensing")) {
    MapView m(*this, *s, "sensing", {"period", "noise", "uncertainty_radius"});
    if (auto* p = m.get("period")) {
      spec.sensing.period = number(*p, m.path("period"), Range{spec.dt, spec.duration, false, false, "s"});
    }
    if (auto* x = m.get("noise")) spec.sensing.noise = number(*x, m.path("noise"), Range::non_negative(kMaxCoordinate, "m"));
    spec.sensing.uncertainty_radius = 3.0 * spec.sensing.noise;
    if (auto* x = m.get("uncertainty_radius")) {
      spec.sensing.uncertainty_radius =
          number(*x, m.path("uncertainty_radius"), Range::non_negative(kMaxCoordinate, "m"));
    }
  }
  if (auto* r = top.get("remedy")) {
    MapView m(*this, *r, "remedy", {"enabled", "stuck_time"});
    if (auto* e = m.get("enabled")) spec.remedy.enabled = boolean(*e, m.path("enabled"));
    if (auto* s = m.get("stuck_time")) {
      spec.remedy.stuck_time = number(*s, m.path("stuck_time"), Range::positive(kMaxTime, "s"));
    }
  }
  check_followers(spec);
  return spec;
}

}  // namespace

ScenarioSpec parse_scenario(std::string_view text, const std::string& file_name, const LoadOptions& options) {
  const detail::YamlNodePtr root = detail::parse_yaml_document(text, file_name);
  std::filesystem::path base = options.base_directory;
  if (base.empty()) base = std::filesystem::path(file_name).parent_path();
  Loader loader(file_name, options, base);
  return loader.load(root.get());
}

ScenarioSpec load_scenario_file(const std::filesystem::path& path, const LoadOptions& options) {
  const std::string name = path.string();
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) {
    throw ScenarioError(SourceLocation{name, 0, 0}, "file not found; give the path of a scenario YAML file");
  }
  if (std::filesystem::is_directory(path, ec)) {
    throw ScenarioError(SourceLocation{name, 0, 0}, "is a directory; give the path of a scenario YAML file");
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ScenarioError(SourceLocation{name, 0, 0}, "cannot be read (permission denied?); check the file");
  constexpr std::size_t kLimit = detail::YamlLimits{}.max_bytes;
  std::string text;
  char buf[65536];
  while (in.read(buf, sizeof buf) || in.gcount() > 0) {
    text.append(buf, static_cast<std::size_t>(in.gcount()));
    if (text.size() > kLimit) break;  // parse_yaml_document reports the size
  }
  if (in.bad()) throw ScenarioError(SourceLocation{name, 0, 0}, "read error; check the file");
  return parse_scenario(text, name, options);
}

}  // namespace viabot::io
