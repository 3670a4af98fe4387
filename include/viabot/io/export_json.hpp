#pragma once
// trajectory.json: the whole trace of a run in one JSON document, for tools
// that would rather parse one file than three (Python's json, MATLAB's
// jsondecode, JavaScript).
//
//   {"format": "viabot-trace", "version": 1,
//    "robots": [ {"name": str, "samples": n,
//                 "t": [n numbers], "x": [...], "y": [...], "theta": [...],
//                 "v": [...], "w": [...],
//                 "mode": ["viable" | "not_viable", ...],
//                 "behavior": [n strings]}, ... ],
//    "events": [ {"t": number, "robot": str, "kind": str, "detail": str}, ... ],
//    "sets":   [ the set objects of sets.json, in its order ],
//    "scene":  the SCENE object of sets.json (scene.json if present)}
//
// Robots appear in the order of their first row in trajectory.csv, and each
// robot's columns hold its rows of trajectory.csv in file order: every row,
// every event and every set is there. Numbers are printed in the shortest form
// that reads back to the same double (std::to_chars), always with a '.' or
// an exponent ("1.0", "-0.0", so that no reader takes them for integers and
// loses the sign of -0.0), so a reader with a
// correctly rounded parser (nlohmann::json, Python, V8) gets every double bit
// for bit. Text is UTF-8 with JSON escapes. Non-finite numbers are refused
// (NonFiniteValueError), as in every output file.
#include <string>

#include "viabot/io/output_reader.hpp"
#include "viabot/io/output_writer.hpp"

namespace viabot {

inline constexpr std::string_view kTraceJsonName = "trajectory.json";

/// The document above, as text ending in a newline.
std::string trace_json(const RunOutput& run);

/// Writes trace_json(run) as `dir/trajectory.json`, atomically.
void write_trace_json(OutputDirectory& dir, const RunOutput& run);

}  // namespace viabot
