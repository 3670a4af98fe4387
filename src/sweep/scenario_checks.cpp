#include "scenario_checks.hpp"

#include <optional>
#include <set>

namespace viabot::sweep::detail {
namespace {

// The node at `steps` below `root`, read through a const tree (a YAML::Clone
// has no marks, and a mutable operator[] adds the keys it asks), or nothing
// when the path leaves the tree. `visit` sees every node on the way, the
// root excluded, with the path written so far.
template <class Visit>
std::optional<YAML::Node> follow(const YAML::Node& root, const std::vector<KeyStep>& steps, Visit&& visit) {
  std::optional<YAML::Node> node = root;
  std::string path;
  for (const auto& s : steps) {
    const YAML::Node& at = *node;
    if (s.index < 0 && at.IsMap() && at[s.key]) {
      node.emplace(at[s.key]);
      if (!path.empty()) path += '.';
      path += s.key;
    } else if (s.index >= 0 && at.IsSequence() && static_cast<std::size_t>(s.index) < at.size()) {
      node.emplace(at[static_cast<std::size_t>(s.index)]);
      path += '[';  // appended piece by piece: GCC 12 warns falsely (-Wrestrict) on "[" + …
      path += std::to_string(s.index);
      path += ']';
    } else {
      return std::nullopt;
    }
    if (!visit(*node, path)) break;
  }
  return node;
}

std::vector<const std::vector<KeyStep>*> written_paths(const SweepSpec& spec) {
  std::vector<const std::vector<KeyStep>*> paths;
  for (const auto& f : spec.fixed) paths.push_back(&f.steps);
  for (const auto& p : spec.parameters) paths.push_back(&p.steps);
  return paths;
}

// The lines of the scenario's nodes that every run replaces: the fixed and
// swept values that it writes, and its seed.
std::set<int> replaced_lines(const SweepSpec& spec, const YAML::Node& root) {
  auto paths = written_paths(spec);
  const std::vector<KeyStep> seed{KeyStep{"seed", -1}};
  paths.push_back(&seed);
  std::set<int> lines;
  const auto any = [](const YAML::Node&, const std::string&) { return true; };
  for (const auto* steps : paths) {
    const auto node = follow(root, *steps, any);
    if (node && !node->Mark().is_null()) lines.insert(node->Mark().line + 1);
  }
  return lines;
}

// The last keys of the sweep's paths that the scenario does not have (a
// default it leaves out, which every run adds).
std::vector<std::string> added_keys(const SweepSpec& spec, const YAML::Node& root) {
  std::vector<std::string> keys;
  const auto any = [](const YAML::Node&, const std::string&) { return true; };
  for (const auto* steps : written_paths(spec)) {
    if (steps->back().index >= 0 || follow(root, *steps, any)) continue;
    const std::vector<KeyStep> parent(steps->begin(), steps->end() - 1);
    if (follow(root, parent, any)) keys.push_back(steps->back().key);
  }
  return keys;
}

}  // namespace

SharedNodes::SharedNodes(const YAML::Node& root) { visit(root); }

void SharedNodes::visit(const YAML::Node& node) {
  if (node.Mark().is_null()) return;
  if (++references_[{node.Mark().line, node.Mark().column}] > 1) return;  // seen: an alias
  if (node.IsMap()) {
    for (const auto& entry : node) visit(entry.second);
  } else if (node.IsSequence()) {
    for (const auto& item : node) visit(item);
  }
}

std::string SharedNodes::first_shared(const YAML::Node& root, const std::vector<KeyStep>& steps) const {
  std::string shared;
  (void)follow(root, steps, [&](const YAML::Node& node, const std::string& path) {
    const auto it = references_.find({node.Mark().line, node.Mark().column});
    if (it != references_.end() && it->second > 1) {
      shared = path;
      return false;
    }
    return true;
  });
  return shared;
}

void refuse_a_scenario_that_no_run_can_load(const SweepSpec& spec, const std::filesystem::path& scenario_path) {
  io::LoadOptions options = spec.load_options;
  if (options.base_directory.empty()) options.base_directory = spec.scenario_directory;
  const std::string name = scenario_path.lexically_normal().string();
  const YAML::Node root = YAML::Load(spec.scenario_text);
  std::optional<io::ScenarioError> as_written;
  try {
    (void)io::parse_scenario(spec.scenario_text, name, options);
  } catch (const io::ScenarioError& e) {
    as_written = e;
  }
  // The run's own text adds only the sweep's values: a scenario that loads
  // can fail in run 0 only through them.
  const std::vector<std::string> added = added_keys(spec, root);
  if (!as_written && added.empty()) return;
  if (as_written && replaced_lines(spec, root).count(as_written->line()) != 0) return;
  try {
    (void)run_scenario_spec(spec, 0);
  } catch (const io::ScenarioError& in_run) {
    if (as_written) {
      if (in_run.message() != as_written->message()) return;
      throw SweepError(std::string(as_written->what()) + " (in the scenario of " + spec.sweep_name +
                       ", where no fixed or drawn value changes it: every run would fail)");
    }
    for (const auto& key : added) {
      if (in_run.message().find("unknown key '" + key + "'") == std::string::npos) continue;
      throw SweepError(spec.sweep_name + ": a key path ends in '" + key + "', which the scenario " + name +
                       " does not have and may not have there: every run would fail with " + in_run.what());
    }
  }
}

}  // namespace viabot::sweep::detail
