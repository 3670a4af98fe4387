#include "viabot/io/html_replay.hpp"

#include <algorithm>
#include <fstream>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include "atomic_file.hpp"
#include "output_format.hpp"
#include "replay_assets.hpp"  // generated from src/io/replay_assets/ (embed_assets.cmake)
#include "viabot/io/output_writer.hpp"

namespace viabot {
namespace {

constexpr std::int64_t kMaxBudget = 100000000;

// Indices 0, k, 2k, … of [0, n) and n - 1: what a robot or a moving set keeps
// with stride k.
std::size_t kept_count(std::size_t n, std::size_t k) {
  if (n == 0) return 0;
  return (n - 1) / k + 1 + ((n - 1) % k != 0 ? 1 : 0);
}
bool is_kept(std::size_t i, std::size_t n, std::size_t k) { return i % k == 0 || i + 1 == n; }

// The smallest stride k ≥ 1 with Σ_g w_g · kept_count(n_g, k) ≤ budget, or
// the stride that leaves every group its first and last element (over budget
// only if even that does not fit). cost(k) ≥ total / k bounds k from below;
// cost is not monotone in k (the extra last element), hence the upward walk.
std::size_t smallest_stride(const std::vector<std::size_t>& sizes, const std::vector<std::size_t>& weights,
                            std::size_t budget) {
  std::size_t total = 0, largest = 1;
  for (std::size_t g = 0; g < sizes.size(); ++g) {
    total += sizes[g] * weights[g];
    largest = std::max(largest, sizes[g]);
  }
  if (total <= budget) return 1;
  auto cost = [&](std::size_t k) {
    std::size_t c = 0;
    for (std::size_t g = 0; g < sizes.size(); ++g) c += kept_count(sizes[g], k) * weights[g];
    return c;
  };
  std::size_t k = budget == 0 ? largest : std::max<std::size_t>(1, total / budget);
  while (k < largest && cost(k) > budget) ++k;
  return std::min(k, largest);
}

struct RobotSeries {
  std::string name;
  std::vector<const TrajectoryRow*> rows;
};

std::vector<RobotSeries> group_by_robot(const std::vector<TrajectoryRow>& trajectory) {
  std::vector<RobotSeries> robots;
  std::map<std::string, std::size_t> index;
  for (const auto& row : trajectory) {
    auto [it, inserted] = index.try_emplace(row.robot, robots.size());
    if (inserted) robots.push_back({row.robot, {}});
    robots[it->second].rows.push_back(&row);
  }
  for (auto& r : robots)
    std::stable_sort(r.rows.begin(), r.rows.end(),
                     [](const TrajectoryRow* a, const TrajectoryRow* b) { return a->t < b->t; });
  return robots;
}

struct SetSeries {
  const SetSnapshot* first = nullptr;
  std::vector<const SetSnapshot*> snapshots;
};

std::vector<SetSeries> group_sets(const std::vector<SetSnapshot>& sets) {
  std::vector<SetSeries> groups;
  std::map<std::tuple<std::string, std::string, SetRole>, std::size_t> index;
  for (const auto& s : sets) {
    auto [it, inserted] = index.try_emplace({s.robot, s.behavior, s.role}, groups.size());
    if (inserted) groups.push_back({&s, {}});
    groups[it->second].snapshots.push_back(&s);
  }
  for (auto& g : groups)
    std::stable_sort(g.snapshots.begin(), g.snapshots.end(),
                     [](const SetSnapshot* a, const SetSnapshot* b) { return a->t < b->t; });
  return groups;
}

nlohmann::json point(const Vector2& p) { return nlohmann::json::array({p.x(), p.y()}); }

std::string default_title(const RunOutput& run) {
  for (const char* key : {"title", "scenario"})
    if (run.summary && run.summary->is_object() && run.summary->contains(key) && (*run.summary)[key].is_string())
      return (*run.summary)[key].get<std::string>();
  return {};
}

nlohmann::json replay_data(const RunOutput& run, const ReplayOptions& options, const std::string& title) {
  nlohmann::json data;
  data["format"] = "viabot-replay";
  data["version"] = 1;
  data["title"] = title;
  nlohmann::json sampling;

  // Trajectory.
  const auto robots = group_by_robot(run.trajectory);
  std::vector<std::size_t> sizes, ones;
  for (const auto& r : robots) {
    sizes.push_back(r.rows.size());
    ones.push_back(1);
  }
  const auto budget = static_cast<std::size_t>(options.max_points);
  if (2 * robots.size() > budget)
    throw InputError("replay: max_points " + std::to_string(options.max_points) + " cannot hold the first and last " +
                     "sample of each of the run's " + std::to_string(robots.size()) +
                     " robots; allowed: at least " + std::to_string(2 * robots.size()));
  const std::size_t stride = smallest_stride(sizes, ones, budget);
  double t_first = 0.0, t_last = 0.0;
  bool any_time = false;
  auto see_time = [&](double t) {
    t_first = any_time ? std::min(t_first, t) : t;
    t_last = any_time ? std::max(t_last, t) : t;
    any_time = true;
  };
  std::size_t kept_rows = 0;
  nlohmann::json jrobots = nlohmann::json::array();
  for (const auto& r : robots) {
    std::vector<std::string> behaviors;
    std::map<std::string, int> behavior_index;
    nlohmann::json t = nlohmann::json::array(), x = t, y = t, theta = t, mode = t, behavior = t;
    for (std::size_t i = 0; i < r.rows.size(); ++i) {
      if (!is_kept(i, r.rows.size(), stride)) continue;
      const TrajectoryRow& row = *r.rows[i];
      auto [it, inserted] = behavior_index.try_emplace(row.behavior, static_cast<int>(behaviors.size()));
      if (inserted) behaviors.push_back(row.behavior);
      t.push_back(row.t);
      x.push_back(row.x);
      y.push_back(row.y);
      theta.push_back(row.theta);
      mode.push_back(row.mode == TrajectoryRow::Mode::kViable ? 0 : 1);
      behavior.push_back(it->second);
      see_time(row.t);
      ++kept_rows;
    }
    jrobots.push_back({{"name", r.name},
                       {"behaviors", behaviors},
                       {"t", std::move(t)},
                       {"x", std::move(x)},
                       {"y", std::move(y)},
                       {"theta", std::move(theta)},
                       {"mode", std::move(mode)},
                       {"behavior", std::move(behavior)}});
  }
  data["robots"] = std::move(jrobots);
  sampling["rows"] = run.trajectory.size();
  sampling["rows_kept"] = kept_rows;
  sampling["stride"] = stride;

  // Sets.
  const auto groups = group_sets(run.sets);
  std::size_t vertex_total = 0;
  std::vector<std::size_t> set_sizes, set_weights;
  for (const auto& g : groups) {
    std::size_t v = 0;
    for (const auto* s : g.snapshots) v += s->vertices.size();
    vertex_total += v;
    set_sizes.push_back(g.snapshots.size());
    // A group's cost per kept snapshot: its mean vertex count, rounded up.
    set_weights.push_back(g.snapshots.empty() ? 0 : (v + g.snapshots.size() - 1) / g.snapshots.size());
  }
  const std::size_t set_stride =
      smallest_stride(set_sizes, set_weights, static_cast<std::size_t>(options.max_set_vertices));
  std::size_t kept_vertices = 0;
  nlohmann::json jsets = nlohmann::json::array();
  for (const auto& g : groups) {
    nlohmann::json t = nlohmann::json::array(), vertices = nlohmann::json::array();
    for (std::size_t i = 0; i < g.snapshots.size(); ++i) {
      if (!is_kept(i, g.snapshots.size(), set_stride)) continue;
      const SetSnapshot& s = *g.snapshots[i];
      t.push_back(s.t);
      nlohmann::json poly = nlohmann::json::array();
      for (const auto& v : s.vertices) poly.push_back(point(v));
      vertices.push_back(std::move(poly));
      kept_vertices += s.vertices.size();
      see_time(s.t);
    }
    const SetSnapshot& f = *g.first;
    jsets.push_back({{"robot", f.robot},
                     {"behavior", f.behavior},
                     {"role", to_string(f.role)},
                     {"unbounded", f.unbounded},
                     {"clip", {f.clip.x_min, f.clip.y_min, f.clip.x_max, f.clip.y_max}},
                     {"t", std::move(t)},
                     {"vertices", std::move(vertices)}});
  }
  data["sets"] = std::move(jsets);
  sampling["set_vertices"] = vertex_total;
  sampling["set_vertices_kept"] = kept_vertices;
  sampling["set_stride"] = set_stride;

  // Events.
  std::vector<const EventRow*> events;
  for (const auto& e : run.events) events.push_back(&e);
  std::stable_sort(events.begin(), events.end(), [](const EventRow* a, const EventRow* b) { return a->t < b->t; });
  if (events.size() > static_cast<std::size_t>(options.max_events))
    events.resize(static_cast<std::size_t>(options.max_events));
  nlohmann::json jevents = nlohmann::json::array();
  for (const auto* e : events) jevents.push_back({e->t, e->robot, e->kind, e->detail});
  data["events"] = std::move(jevents);
  sampling["events"] = run.events.size();
  sampling["events_kept"] = events.size();

  for (const auto& i : run.scene.intruders) {
    for (const auto& p : i.path) see_time(p.t);
  }
  data["time"] = {t_first, t_last};
  data["sampling"] = std::move(sampling);
  data["scene"] = output_format::to_json(run.scene);
  return data;
}

std::string html_escape(std::string_view text) {
  std::string out;
  for (char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

// JSON inside <script type="application/json">: '<' can only occur inside
// JSON strings, where \u003c means the same character, so replacing it
// keeps the value and leaves no "</script" or "<!--" in the element.
std::string script_safe_json(const nlohmann::json& data) {
  const std::string text = data.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
  std::string out;
  out.reserve(text.size() + 64);
  for (char c : text) {
    if (c == '<')
      out += "\\u003c";
    else
      out += c;
  }
  return out;
}

// The tag every replay carries in its head (src/io/replay_assets/replay.html).
constexpr std::string_view kGeneratorTag = R"(<meta name="generator" content="viabot replay">)";

// Whether `path` is a replay viabot wrote: its generator tag among the first
// bytes, where the template puts it.
bool is_viabot_replay(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::string head(4096, '\0');
  in.read(head.data(), static_cast<std::streamsize>(head.size()));
  head.resize(static_cast<std::size_t>(in.gcount()));
  return head.find(kGeneratorTag) != std::string::npos;
}

// A file the user chose as --out is replaced only if it is a replay viabot
// wrote (or with `force`): anything else there may be the user's own.
void refuse_to_replace_a_foreign_file(const std::filesystem::path& out, bool force) {
  std::error_code ec;
  const auto status = std::filesystem::status(out, ec);
  if (!std::filesystem::exists(status)) return;
  if (std::filesystem::is_directory(status)) {
    throw OutputError("replay output '" + out.string() + "' is a folder; give the name of the file to write");
  }
  if (!force && !is_viabot_replay(out)) {
    throw OutputError("replay output '" + out.string() + "' exists and is not a replay viabot wrote (it has no " +
                      std::string(kGeneratorTag) + "); give another name, or --force to replace it");
  }
}

}  // namespace

void ReplayOptions::validate() const {
  auto check = [](const char* name, std::int64_t value, std::int64_t low) {
    if (value < low || value > kMaxBudget)
      throw InputError("replay option " + std::string(name) + " = " + std::to_string(value) + " is out of range; " +
                       "allowed: " + std::to_string(low) + " to " + std::to_string(kMaxBudget));
  };
  check("max_points", max_points, 2);
  check("max_set_vertices", max_set_vertices, 0);
  check("max_events", max_events, 0);
}

std::string render_html_replay(const RunOutput& run, const ReplayOptions& options) {
  options.validate();
  std::string title = options.title.empty() ? default_title(run) : options.title;
  if (title.empty()) title = "viabot replay";
  const std::string data = script_safe_json(replay_data(run, options, title));

  // One pass over the template, so that nothing substituted is scanned again.
  const std::string_view tpl = replay_assets::kTemplate;
  const std::pair<std::string_view, std::string_view> slots[] = {
      {"{{VIABOT_TITLE}}", {}}, {"{{VIABOT_STYLE}}", replay_assets::kStyle},
      {"{{VIABOT_SCRIPT}}", replay_assets::kScript}, {"{{VIABOT_DATA}}", data}};
  const std::string escaped_title = html_escape(title);
  std::string out;
  out.reserve(tpl.size() + replay_assets::kStyle.size() + replay_assets::kScript.size() + data.size() + 256);
  std::size_t pos = 0;
  while (pos < tpl.size()) {
    const std::size_t open = tpl.find("{{VIABOT_", pos);
    if (open == std::string_view::npos) {
      out += tpl.substr(pos);
      break;
    }
    out += tpl.substr(pos, open - pos);
    bool matched = false;
    for (const auto& [slot, text] : slots) {
      if (tpl.substr(open, slot.size()) == slot) {
        out += slot == "{{VIABOT_TITLE}}" ? std::string_view(escaped_title) : text;
        pos = open + slot.size();
        matched = true;
        break;
      }
    }
    VIABOT_ASSERT(matched, "unknown placeholder in the replay.html template");
  }
  return out;
}

void write_html_replay(OutputDirectory& dir, const RunOutput& run, const ReplayOptions& options,
                       std::string_view name) {
  dir.write_file(name, render_html_replay(run, options));
}

std::filesystem::path replay_output_directory(const std::filesystem::path& dir, const ReplayOptions& options,
                                              bool force, const std::filesystem::path& out) {
  options.validate();
  OutputDirectory folder = OutputDirectory::reopen(dir, force);
  const RunOutput run = read_output_directory(dir);
  ReplayOptions opts = options;
  if (opts.title.empty()) opts.title = default_title(run);
  if (opts.title.empty()) {
    const auto clean = dir.lexically_normal();
    opts.title = (clean.has_filename() ? clean.filename() : clean.parent_path().filename()).string();
  }
  if (out.empty()) {
    write_html_replay(folder, run, opts);
    return dir / "replay.html";
  }
  const std::string name = out.filename().string();
  check_output_file_name(name);
  const std::filesystem::path parent = out.has_parent_path() ? out.parent_path() : std::filesystem::path(".");
  std::error_code ec;
  if (!std::filesystem::is_directory(parent, ec))
    throw OutputError("replay output '" + out.string() + "': folder '" + parent.string() + "' does not exist");
  refuse_to_replace_a_foreign_file(out, force);
  const std::string html = render_html_replay(run, opts);
  AtomicFile file(parent, name, nullptr);
  file.write(html);
  file.commit();
  return out;
}

}  // namespace viabot
