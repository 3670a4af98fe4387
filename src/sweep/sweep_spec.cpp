#include "viabot/sweep/sweep_spec.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <limits>
#include <optional>
#include <set>
#include <sstream>

#include "scenario_checks.hpp"
#include "viabot/core/counter_rng.hpp"

namespace viabot::sweep {
namespace {

constexpr std::int64_t kMaxRuns = 1'000'000'000;
constexpr std::size_t kMaxFileBytes = 16u << 20;

std::string where(const std::string& file, const YAML::Mark& m) {
  if (m.is_null()) return file;
  return file + ":" + std::to_string(m.line + 1) + ":" + std::to_string(m.column + 1);
}

[[noreturn]] void fail(const std::string& file, const YAML::Node& node, const std::string& message) {
  throw SweepError(where(file, node.Mark()) + ": " + message);
}

std::string read_text(const std::filesystem::path& path, const std::string& what) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw SweepError(path.string() + ": cannot read the " + what + " file");
  std::ostringstream s;
  s << in.rdbuf();
  std::string text = s.str();
  if (text.size() > kMaxFileBytes) {
    throw SweepError(path.string() + ": the " + what + " file is larger than 16 MiB");
  }
  return text;
}

double number(const std::string& file, const YAML::Node& node, const std::string& what) {
  if (!node.IsScalar()) fail(file, node, what + " must be a number");
  const std::string& s = node.Scalar();
  double v = 0.0;
  const char* begin = s.data();
  if (!s.empty() && s[0] == '+') ++begin;
  const auto res = std::from_chars(begin, s.data() + s.size(), v);
  if (res.ec != std::errc() || res.ptr != s.data() + s.size() || !std::isfinite(v)) {
    fail(file, node, what + " must be a finite number (got '" + s + "')");
  }
  return v;
}

std::int64_t integer(const std::string& file, const YAML::Node& node, const std::string& what, std::int64_t lo,
                     std::int64_t hi) {
  std::int64_t v = 0;
  const std::string s = node.IsScalar() ? node.Scalar() : std::string();
  const auto res = std::from_chars(s.data(), s.data() + s.size(), v);
  if (!node.IsScalar() || res.ec != std::errc() || res.ptr != s.data() + s.size() || v < lo || v > hi) {
    fail(file, node,
         what + " must be an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "] (got '" + s + "')");
  }
  return v;
}

std::vector<std::string> scalar_list(const std::string& file, const YAML::Node& node, const std::string& what) {
  if (!node.IsSequence() || node.size() == 0) fail(file, node, what + " must be a non-empty list of values");
  std::vector<std::string> values;
  for (const auto& v : node) {
    if (!v.IsScalar()) fail(file, v, what + " values must be scalars (numbers or names)");
    values.push_back(v.Scalar());
  }
  return values;
}

// Keys of a mapping, refusing duplicates (yaml-cpp keeps the last silently).
void check_keys(const std::string& file, const YAML::Node& map, const std::string& what,
                const std::set<std::string>& allowed) {
  std::set<std::string> seen;
  for (const auto& kv : map) {
    const std::string key = kv.first.IsScalar() ? kv.first.Scalar() : std::string();
    if (!seen.insert(key).second) fail(file, kv.first, what + ": duplicate key '" + key + "'");
    if (!allowed.empty() && !allowed.contains(key)) {
      std::string list;
      for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
      fail(file, kv.first, what + ": unknown key '" + key + "'; allowed: " + list);
    }
  }
}

std::string shortest(double v);

Distribution parse_distribution(const std::string& file, const YAML::Node& node, const std::string& what) {
  if (!node.IsMap() || node.size() != 1) {
    fail(file, node, what + " must be one of {uniform: [lo, hi]}, {normal: {mean: m, std: s}}, {choice: [...]}, "
                            "{grid: [...]}");
  }
  const auto kv = *node.begin();
  const std::string kind = kv.first.Scalar();
  const YAML::Node& v = kv.second;
  if (kind == "uniform") {
    if (!v.IsSequence() || v.size() != 2) fail(file, v, what + ".uniform must be [lo, hi]");
    UniformDistribution d{number(file, v[0], what + ".uniform[0]"), number(file, v[1], what + ".uniform[1]")};
    if (d.lo > d.hi) fail(file, v, what + ".uniform: lo must not exceed hi");
    // lo + (hi − lo)·u: a width that overflows draws infinities.
    if (!std::isfinite(d.hi - d.lo)) {
      fail(file, v, what + ".uniform: hi - lo overflows (lo " + shortest(d.lo) + ", hi " + shortest(d.hi) +
                        "); allowed: a range whose width is a finite number");
    }
    return d;
  }
  if (kind == "normal") {
    if (!v.IsMap()) fail(file, v, what + ".normal must be {mean: m, std: s}");
    check_keys(file, v, what + ".normal", {"mean", "std"});
    if (!v["mean"] || !v["std"]) fail(file, v, what + ".normal needs both mean and std");
    NormalDistribution d{number(file, v["mean"], what + ".normal.mean"), number(file, v["std"], what + ".normal.std")};
    if (d.std < 0) fail(file, v["std"], what + ".normal.std must be >= 0");
    // A draw is mean + std·z with |z| < 8.6 (Box–Muller from 53-bit
    // uniforms, counter_rng.hpp): within 9 std, it must be finite.
    if (!std::isfinite(std::abs(d.mean) + 9.0 * d.std)) {
      fail(file, v, what + ".normal: a draw could overflow (mean " + shortest(d.mean) + ", std " + shortest(d.std) +
                        "); allowed: |mean| + 9 std finite");
    }
    return d;
  }
  if (kind == "choice") return ChoiceDistribution{scalar_list(file, v, what + ".choice")};
  if (kind == "grid") return GridValues{scalar_list(file, v, what + ".grid")};
  fail(file, kv.first, what + ": unknown distribution '" + kind + "'; allowed: uniform, normal, choice, grid");
}

// Follows `steps` in the scenario tree; the last step may name a key that a
// mapping does not have yet (a default), never a missing index.
void check_path(const std::string& file, const YAML::Node& at, const YAML::Node& root,
                const std::vector<KeyStep>& steps, const std::string& path) {
  YAML::Node node = YAML::Clone(root);
  for (std::size_t i = 0; i < steps.size(); ++i) {
    const bool last = i + 1 == steps.size();
    const auto& s = steps[i];
    if (s.index < 0) {
      if (!node.IsMap()) fail(file, at, "key path '" + path + "': '" + s.key + "' is not inside a mapping");
      if (!node[s.key]) {
        if (last) return;
        fail(file, at, "key path '" + path + "': the scenario has no key '" + s.key + "' there");
      }
      node.reset(node[s.key]);
    } else {
      if (!node.IsSequence() || static_cast<std::size_t>(s.index) >= node.size()) {
        fail(file, at,
             "key path '" + path + "': index [" + std::to_string(s.index) + "] is not in a list of that length");
      }
      node.reset(node[static_cast<std::size_t>(s.index)]);
    }
  }
  if (!node.IsScalar()) fail(file, at, "key path '" + path + "' names a list or mapping, not a value");
}

void set_at(YAML::Node root, const std::vector<KeyStep>& steps, const std::string& value) {
  YAML::Node node = root;
  for (std::size_t i = 0; i + 1 < steps.size(); ++i) {
    const auto& s = steps[i];
    YAML::Node next = s.index < 0 ? node[s.key] : node[static_cast<std::size_t>(s.index)];
    node.reset(next);
  }
  const auto& s = steps.back();
  if (s.index < 0) {
    node[s.key] = value;
  } else {
    node[static_cast<std::size_t>(s.index)] = value;
  }
}

std::string shortest(double v) {
  char buf[64];
  const auto res = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, res.ptr);
}

}  // namespace

std::uint64_t fnv1a64(std::string_view bytes, std::uint64_t h) {
  for (const unsigned char c : bytes) {
    h ^= c;
    h *= 0x100000001b3ull;
  }
  return h;
}

std::vector<KeyStep> parse_key_path(std::string_view path) {
  std::vector<KeyStep> steps;
  std::size_t i = 0;
  auto bad = [&](const std::string& why) -> SweepError {
    return SweepError("key path '" + std::string(path) + "': " + why +
                      "; allowed: names separated by '.', with list indices [k], e.g. robots[0].start[1]");
  };
  while (i < path.size()) {
    if (path[i] == '[') {
      const auto close = path.find(']', i);
      if (close == std::string_view::npos) throw bad("unclosed '['");
      std::int64_t k = -1;
      const auto res = std::from_chars(path.data() + i + 1, path.data() + close, k);
      if (res.ec != std::errc() || res.ptr != path.data() + close || k < 0) throw bad("bad index");
      steps.push_back({"", k});
      i = close + 1;
      if (i < path.size() && path[i] != '.' && path[i] != '[') throw bad("expected '.' or '[' after ']'");
      if (i < path.size() && path[i] == '.') {
        ++i;
        if (i == path.size()) throw bad("ends with '.'");
      }
    } else {
      std::size_t j = i;
      while (j < path.size() && path[j] != '.' && path[j] != '[') ++j;
      if (j == i) throw bad("empty name");
      steps.push_back({std::string(path.substr(i, j - i)), -1});
      i = j;
      if (i < path.size() && path[i] == '.') {
        ++i;
        if (i == path.size()) throw bad("ends with '.'");
      }
    }
  }
  if (steps.empty()) throw bad("empty");
  return steps;
}

std::int64_t SweepSpec::grid_cells() const {
  std::int64_t cells = 1;
  for (const auto& p : parameters) {
    if (const auto* g = std::get_if<GridValues>(&p.distribution)) cells *= static_cast<std::int64_t>(g->values.size());
  }
  return cells;
}

SweepSpec parse_sweep(std::string_view sweep_text, const std::string& sweep_name, std::string_view scenario_text,
                      const std::string& scenario_name, const std::filesystem::path& scenario_directory,
                      const io::LoadOptions& options) {
  SweepSpec spec;
  spec.sweep_name = sweep_name;
  spec.scenario_name = scenario_name;
  spec.scenario_directory = scenario_directory;
  spec.sweep_text = std::string(sweep_text);
  spec.scenario_text = std::string(scenario_text);
  spec.load_options = options;
  spec.identity = fnv1a64(scenario_text, fnv1a64(std::string_view("\0", 1), fnv1a64(sweep_text)));

  const std::string& file = sweep_name;
  YAML::Node root, scenario;
  try {
    root = YAML::Load(spec.sweep_text);
  } catch (const YAML::Exception& e) {
    throw SweepError(where(file, e.mark) + ": " + e.msg);
  }
  try {
    scenario = YAML::Load(spec.scenario_text);
  } catch (const YAML::Exception& e) {
    throw SweepError(where(scenario_name, e.mark) + ": " + e.msg);
  }
  if (!root.IsMap()) throw SweepError(file + ": a sweep file is a mapping with scenario, runs, base_seed, parameters");
  if (!scenario.IsMap()) throw SweepError(scenario_name + ": the scenario is not a mapping");
  check_keys(file, root, "sweep", {"scenario", "runs", "repeats", "base_seed", "parameters", "fixed", "description"});
  if (!root["scenario"]) throw SweepError(file + ": the sweep has no 'scenario' key (a path relative to the sweep file)");

  if (const auto s = root["base_seed"]) {
    std::uint64_t v = 0;
    const std::string t = s.IsScalar() ? s.Scalar() : std::string();
    const auto res = std::from_chars(t.data(), t.data() + t.size(), v);
    if (!s.IsScalar() || res.ec != std::errc() || res.ptr != t.data() + t.size()) {
      fail(file, s, "base_seed must be an integer in [0, 18446744073709551615] (got '" + t + "')");
    }
    spec.base_seed = v;
  }

  std::set<std::string> paths;
  const detail::SharedNodes shared(scenario);
  auto add_path = [&](const YAML::Node& key) {
    const std::string path = key.Scalar();
    if (path == "seed") fail(file, key, "the scenario's seed is derived per run from base_seed; do not sweep it");
    if (!paths.insert(path).second) fail(file, key, "key path '" + path + "' appears twice");
    std::vector<KeyStep> steps;
    try {
      steps = parse_key_path(path);
    } catch (const SweepError& e) {
      fail(file, key, e.what());
    }
    check_path(file, key, scenario, steps, path);
    // yaml-cpp gives an alias its anchor's node: a value written there
    // would change every place that shares it, not the one the path names.
    if (const std::string through = shared.first_shared(scenario, steps); !through.empty()) {
      fail(file, key,
           "key path '" + path + "' runs through '" + through +
               "', which an alias shares with another place of the scenario (a value written there would change "
               "both); allowed: a path through values written out where they are used (no anchor or alias)");
    }
    return steps;
  };
  if (const auto f = root["fixed"]) {
    if (!f.IsMap()) fail(file, f, "fixed must be a mapping of key paths to values");
    check_keys(file, f, "fixed", {});
    for (const auto& kv : f) {
      auto steps = add_path(kv.first);
      if (!kv.second.IsScalar()) fail(file, kv.second, "fixed." + kv.first.Scalar() + " must be a scalar value");
      spec.fixed.push_back({kv.first.Scalar(), std::move(steps), kv.second.Scalar()});
    }
  }
  if (const auto p = root["parameters"]) {
    if (!p.IsMap()) fail(file, p, "parameters must be a mapping of key paths to distributions");
    check_keys(file, p, "parameters", {});
    for (const auto& kv : p) {
      auto steps = add_path(kv.first);
      const std::string path = kv.first.Scalar();
      spec.parameters.push_back({path, std::move(steps), parse_distribution(file, kv.second, "parameters." + path)});
    }
  }

  const std::int64_t cells = spec.grid_cells();
  const bool has_grid = cells > 1 || std::any_of(spec.parameters.begin(), spec.parameters.end(), [](const auto& q) {
                          return std::holds_alternative<GridValues>(q.distribution);
                        });
  if (const auto r = root["repeats"]) {
    if (!has_grid) fail(file, r, "repeats needs at least one grid parameter (without grids, use runs)");
    spec.repeats = integer(file, r, "repeats", 1, kMaxRuns);
  }
  if (has_grid) {
    if (cells > kMaxRuns / spec.repeats) throw SweepError(file + ": the grid has more than 1e9 runs");
    const std::int64_t n = cells * spec.repeats;
    if (const auto r = root["runs"]) {
      const auto given = integer(file, r, "runs", 1, kMaxRuns);
      if (given != n) {
        fail(file, r,
             "runs is " + std::to_string(given) + " but the grids give " + std::to_string(cells) + " cells x " +
                 std::to_string(spec.repeats) + " repeats = " + std::to_string(n) + " (leave runs out, or match it)");
      }
    }
    spec.runs = n;
  } else {
    if (!root["runs"]) throw SweepError(file + ": the sweep has no 'runs' key (an integer in [1, 1000000000])");
    spec.runs = integer(file, root["runs"], "runs", 1, kMaxRuns);
  }
  return spec;
}

SweepSpec load_sweep_file(const std::filesystem::path& path, const io::LoadOptions& options) {
  const std::string sweep_text = read_text(path, "sweep");
  YAML::Node root;
  try {
    root = YAML::Load(sweep_text);
  } catch (const YAML::Exception& e) {
    throw SweepError(where(path.string(), e.mark) + ": " + e.msg);
  }
  if (!root.IsMap() || !root["scenario"] || !root["scenario"].IsScalar()) {
    throw SweepError(path.string() + ": the sweep has no 'scenario: PATH' (relative to the sweep file)");
  }
  const std::filesystem::path scenario = path.parent_path() / root["scenario"].Scalar();
  std::string scenario_text;
  try {
    scenario_text = read_text(scenario, "scenario");
  } catch (const SweepError&) {
    fail(path.string(), root["scenario"], "cannot read the scenario file '" + scenario.string() + "'");
  }
  auto dir = scenario.parent_path();
  if (dir.empty()) dir = ".";
  auto spec = parse_sweep(sweep_text, path.filename().string(), scenario_text, scenario.filename().string(),
                          std::filesystem::absolute(dir).lexically_normal(), options);
  detail::refuse_a_scenario_that_no_run_can_load(spec, scenario);
  return spec;
}

std::uint64_t run_seed(std::uint64_t base_seed, std::int64_t run) {
  return counter_draw(base_seed, 0, static_cast<std::uint64_t>(run));
}

std::vector<std::string> draw_parameters(const SweepSpec& spec, std::int64_t run) {
  VIABOT_ASSERT(run >= 0 && run < spec.runs, "run index within the sweep");
  const auto k = static_cast<std::uint64_t>(run);
  std::vector<std::string> values(spec.parameters.size());
  // Grid digits: the last grid varies fastest.
  std::int64_t cell = run / spec.repeats;
  for (std::size_t j = spec.parameters.size(); j-- > 0;) {
    if (const auto* g = std::get_if<GridValues>(&spec.parameters[j].distribution)) {
      const auto n = static_cast<std::int64_t>(g->values.size());
      values[j] = g->values[static_cast<std::size_t>(cell % n)];
      cell /= n;
    }
  }
  for (std::size_t j = 0; j < spec.parameters.size(); ++j) {
    const std::uint64_t stream = 1 + j;
    const auto& d = spec.parameters[j].distribution;
    if (const auto* u = std::get_if<UniformDistribution>(&d)) {
      values[j] = shortest(u->lo + (u->hi - u->lo) * counter_unit(spec.base_seed, stream, k));
    } else if (const auto* n = std::get_if<NormalDistribution>(&d)) {
      double z0 = 0, z1 = 0;
      counter_normal_pair(spec.base_seed, stream, k, z0, z1);
      values[j] = shortest(n->mean + n->std * z0);
    } else if (const auto* c = std::get_if<ChoiceDistribution>(&d)) {
      const double uc = counter_unit(spec.base_seed, stream, k);
      const auto i = static_cast<std::size_t>(uc * static_cast<double>(c->values.size()));
      values[j] = c->values[std::min(i, c->values.size() - 1)];
    }
  }
  return values;
}

std::string run_scenario_text(const SweepSpec& spec, std::int64_t run) {
  YAML::Node root = YAML::Load(spec.scenario_text);
  for (const auto& f : spec.fixed) set_at(root, f.steps, f.value);
  const auto values = draw_parameters(spec, run);
  for (std::size_t j = 0; j < values.size(); ++j) set_at(root, spec.parameters[j].steps, values[j]);
  root["seed"] = std::to_string(run_seed(spec.base_seed, run));
  YAML::Emitter out;
  out << root;
  return std::string(out.c_str()) + "\n";
}

io::ScenarioSpec run_scenario_spec(const SweepSpec& spec, std::int64_t run) {
  io::LoadOptions options = spec.load_options;
  if (options.base_directory.empty()) options.base_directory = spec.scenario_directory;
  return io::parse_scenario(run_scenario_text(spec, run), spec.scenario_name + " [run " + std::to_string(run) + "]",
                            options);
}

}  // namespace viabot::sweep
