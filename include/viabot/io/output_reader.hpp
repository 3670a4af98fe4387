#pragma once
// Reading a run's output folder back (for `viabot plot DIR`, replays and
// tests). The readers accept exactly what output_writer.hpp writes, and give
// back the same records bit for bit. Anything else is refused with
// OutputError naming the file and the line (CSV) or the element (JSON) and
// what was expected: a wrong header, a wrong field count, a number that is
// not a finite decimal, an unknown mode or role, an unterminated quote,
// malformed JSON (with its line and column), and a coordinate beyond what a
// run can write (with what is allowed): a robot's x or y in trajectory.csv
// beyond kMaxCoordinate (core/numeric.hpp) by more than the 1e-6 m of
// rounding a step may add; in sets.json a clip box beyond kMaxCoordinate,
// a vertex of an unbounded set beyond it by more than 1e-6 m, and a vertex
// of a bounded set beyond 1e22 m (a sharp corner of a set whose edges are
// all within the range reaches beyond it; 1e22 m bounds every crossing of
// two edges that Polytope tells apart).
#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <vector>

#include "viabot/io/output_error.hpp"
#include "viabot/io/records.hpp"

namespace viabot {

std::vector<TrajectoryRow> read_trajectory_csv(const std::filesystem::path& file);
std::vector<EventRow> read_events_csv(const std::filesystem::path& file);

struct SetsFile {
  std::vector<SetSnapshot> sets;
  SceneOverlay scene;
};
SetsFile read_sets_json(const std::filesystem::path& file);
/// A scene.json file (the SCENE object of output_writer.hpp).
SceneOverlay read_scene_json(const std::filesystem::path& file);
/// Any JSON file (summary.json), with line and column on a syntax error.
nlohmann::json read_json_file(const std::filesystem::path& file);

/// Everything in an output folder. trajectory.csv and sets.json are
/// required; events.csv, scene.json and summary.json are optional. If
/// scene.json exists it replaces the scene of sets.json.
struct RunOutput {
  std::vector<TrajectoryRow> trajectory;
  std::vector<EventRow> events;
  std::vector<SetSnapshot> sets;
  SceneOverlay scene;
  std::optional<nlohmann::json> summary;  ///< absent: the run did not complete
};
RunOutput read_output_directory(const std::filesystem::path& dir);

}  // namespace viabot
