#include "viabot/sweep/sweep_summary.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>

#include "viabot/core/error.hpp"

namespace viabot::sweep {
namespace {

constexpr double kZ95 = 1.959963984540054;
constexpr std::size_t kMaxListedFailures = 100;

std::string number(double v) {
  char buf[64];
  const auto res = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, res.ptr);
}

// RFC 4180: quote a field holding a comma, a quote, CR or LF.
std::string csv_field(const std::string& s) {
  if (s.find_first_of(",\"\r\n") == std::string::npos) return s;
  std::string out = "\"";
  for (const char c : s) {
    if (c == '"') out += '"';
    out += c;
  }
  return out + "\"";
}

std::string opt(const std::optional<double>& v) { return v ? number(*v) : "n/a"; }

constexpr MetricColumn kMetrics[] = {
    {"viability_violations",
     [](const RunRecord& r) -> std::optional<double> { return static_cast<double>(r.viability_violations); }},
    {"hard_violations",
     [](const RunRecord& r) -> std::optional<double> { return static_cast<double>(r.hard_violations); }},
    {"min_clearance", [](const RunRecord& r) { return r.min_clearance; }},
    {"time_to_enter", [](const RunRecord& r) { return r.time_to_enter; }},
    {"stuck_events", [](const RunRecord& r) -> std::optional<double> { return static_cast<double>(r.stuck_events); }},
    {"deadlock_events",
     [](const RunRecord& r) -> std::optional<double> { return static_cast<double>(r.deadlock_events); }},
    {"min_robot_distance", [](const RunRecord& r) { return r.min_robot_distance; }},
};

nlohmann::json outcome(std::int64_t k, std::int64_t n) {
  nlohmann::json j = {{"count", k}, {"of", n}};
  if (n > 0) {
    const auto [lo, hi] = wilson_interval(k, n);
    j["rate"] = static_cast<double>(k) / static_cast<double>(n);
    j["wilson95"] = {lo, hi};
  } else {
    j["rate"] = nullptr;
    j["wilson95"] = nullptr;
  }
  return j;
}

nlohmann::json distribution_json(const Distribution& d) {
  if (const auto* u = std::get_if<UniformDistribution>(&d)) return {{"uniform", {u->lo, u->hi}}};
  if (const auto* n = std::get_if<NormalDistribution>(&d)) return {{"normal", {{"mean", n->mean}, {"std", n->std}}}};
  if (const auto* c = std::get_if<ChoiceDistribution>(&d)) return {{"choice", c->values}};
  return {{"grid", std::get<GridValues>(d).values}};
}

}  // namespace

std::pair<double, double> wilson_interval(std::int64_t k, std::int64_t n) {
  VIABOT_ASSERT(n > 0 && k >= 0 && k <= n, "0 <= k <= n, n > 0");
  const double nn = static_cast<double>(n);
  const double p = static_cast<double>(k) / nn;
  const double z2 = kZ95 * kZ95;
  const double denom = 1.0 + z2 / nn;
  const double centre = (p + z2 / (2.0 * nn)) / denom;
  const double half = kZ95 / denom * std::sqrt(p * (1.0 - p) / nn + z2 / (4.0 * nn * nn));
  // At k = 0 (k = n) the bound is 0 (1) exactly; rounding would leave ±1e-18.
  const double lo = k == 0 ? 0.0 : std::max(0.0, centre - half);
  const double hi = k == n ? 1.0 : std::min(1.0, centre + half);
  return {lo, hi};
}

double quantile(std::span<const double> sorted, double q) {
  VIABOT_ASSERT(!sorted.empty(), "quantile of a non-empty sample");
  const double h = static_cast<double>(sorted.size() - 1) * q;
  const auto lo = static_cast<std::size_t>(std::floor(h));
  if (lo + 1 >= sorted.size()) return sorted.back();
  return sorted[lo] + (h - static_cast<double>(lo)) * (sorted[lo + 1] - sorted[lo]);
}

std::span<const MetricColumn> metric_columns() { return kMetrics; }

std::string runs_csv(const SweepSpec& spec, std::span<const RunRecord> records) {
  std::string out = "index,seed";
  for (const auto& p : spec.parameters) {
    out += ',';
    out += csv_field(p.path);
  }
  out +=
      ",status,viability_violations,hard_violations,min_clearance,time_to_enter,stuck_events,deadlock_events,"
      "min_robot_distance,collision,message\n";
  for (const auto& r : records) {
    std::vector<std::string> fields = {std::to_string(r.index), std::to_string(r.seed)};
    for (const auto& v : r.values) fields.push_back(csv_field(v));
    if (r.completed) {
      fields.insert(fields.end(), {"completed", std::to_string(r.viability_violations),
                                   std::to_string(r.hard_violations), opt(r.min_clearance), opt(r.time_to_enter),
                                   std::to_string(r.stuck_events), std::to_string(r.deadlock_events),
                                   opt(r.min_robot_distance), r.collision ? (*r.collision ? "yes" : "no") : "n/a", ""});
    } else {
      fields.insert(fields.end(), {"failed", "n/a", "n/a", "n/a", "n/a", "n/a", "n/a", "n/a", "n/a"});
      fields.push_back(csv_field(r.message));
    }
    for (std::size_t i = 0; i < fields.size(); ++i) {
      if (i > 0) out += ',';
      out += fields[i];
    }
    out += '\n';
  }
  return out;
}

nlohmann::json sweep_summary(const SweepSpec& spec, std::span<const RunRecord> records, const ShardInfo& shard) {
  nlohmann::json s;
  s["format"] = "viabot-sweep-summary";
  s["version"] = 1;
  s["sweep"] = spec.sweep_name;
  s["scenario"] = spec.scenario_name;
  s["runs"] = spec.runs;
  s["base_seed"] = spec.base_seed;
  if (shard.count > 1) s["shard"] = {{"index", shard.index}, {"count", shard.count}};
  nlohmann::json params = nlohmann::json::array();
  for (const auto& p : spec.parameters) params.push_back({{"key", p.path}, {"distribution", distribution_json(p.distribution)}});
  s["parameters"] = params;

  const auto n = static_cast<std::int64_t>(records.size());
  std::int64_t failed = 0, violated = 0, not_entered = 0, stuck = 0, deadlock = 0, collided = 0, collision_known = 0;
  for (const auto& r : records) {
    if (!r.completed) {
      ++failed;
      continue;
    }
    if (r.viability_violations > 0 || r.hard_violations > 0) ++violated;
    if (!r.time_to_enter) ++not_entered;
    if (r.stuck_events > 0) ++stuck;
    if (r.deadlock_events > 0) ++deadlock;
    if (r.collision) {
      ++collision_known;
      if (*r.collision) ++collided;
    }
  }
  const std::int64_t completed = n - failed;
  s["runs_in_folder"] = n;
  s["runs_completed"] = completed;
  s["runs_failed"] = failed;
  s["outcomes"] = {
      {"failed", outcome(failed, n)},
      {"viability_violated", outcome(violated, completed)},
      {"never_entered", outcome(not_entered, completed)},
      {"stuck", outcome(stuck, completed)},
      {"deadlock", outcome(deadlock, completed)},
      {"collision", outcome(collided, collision_known)},
  };

  nlohmann::json metrics = nlohmann::json::object();
  for (const auto& m : kMetrics) {
    std::vector<double> values;
    double sum = 0.0;
    for (const auto& r : records) {
      if (!r.completed) continue;
      if (const auto v = m.value(r)) {
        values.push_back(*v);
        sum += *v;
      }
    }
    nlohmann::json j = {{"count", values.size()}};
    if (!values.empty()) {
      j["mean"] = sum / static_cast<double>(values.size());
      std::sort(values.begin(), values.end());
      j["min"] = values.front();
      j["q05"] = quantile(values, 0.05);
      j["q25"] = quantile(values, 0.25);
      j["median"] = quantile(values, 0.5);
      j["q75"] = quantile(values, 0.75);
      j["q95"] = quantile(values, 0.95);
      j["max"] = values.back();
    }
    metrics[m.name] = j;
  }
  s["metrics"] = metrics;

  nlohmann::json failures = nlohmann::json::array();
  for (const auto& r : records) {
    if (r.completed) continue;
    if (failures.size() == kMaxListedFailures) break;
    failures.push_back({{"index", r.index}, {"message", r.message}});
  }
  s["failures"] = failures;
  s["failures_listed"] = failures.size();
  return s;
}

}  // namespace viabot::sweep
