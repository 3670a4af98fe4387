#pragma once
// What a sweep checks of its scenario before any run (internal to the sweep
// layer, used by sweep_spec.cpp): the faults that are the sweep's or the
// scenario's own, which no draw changes, so that they are refused at a file
// and line (exit status 2) instead of failing every run of a sweep that
// then ends with exit status 0.
#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "viabot/sweep/sweep_spec.hpp"

namespace viabot::sweep::detail {

/// The nodes of a scenario tree that more than one place refers to: an
/// alias (*name) refers to its anchor's node (&name) again, and a value
/// written there would change every place that shares it.
class SharedNodes {
 public:
  /// Visits every node once (an alias bomb costs no more than its text).
  explicit SharedNodes(const YAML::Node& root);
  /// The first node along `steps` from `root` that is shared, written as a
  /// key path ("robots[0].model"), or "" when none is.
  std::string first_shared(const YAML::Node& root, const std::vector<KeyStep>& steps) const;

 private:
  // By the position the node was written at, which an alias shares with
  // its anchor and no two other nodes share.
  std::map<std::pair<int, int>, int> references_;
  void visit(const YAML::Node& node);
};

/// Throws SweepError for a scenario that no run can load:
///   - it fails as written, at a line that no fixed or drawn value (nor the
///     seed) replaces, and run 0 fails with the same message (the error is
///     the scenario's, reported at its own file and line);
///   - or it loads, and run 0 fails on an unknown key that a key path of
///     the sweep adds (a misspelt last key, which the sweep's path check
///     accepts as a default the scenario leaves out).
/// A run whose own draw makes it invalid is a failed run, not a refusal.
void refuse_a_scenario_that_no_run_can_load(const SweepSpec& spec, const std::filesystem::path& scenario_path);

}  // namespace viabot::sweep::detail
