#pragma once
// An animated replay of a run as ONE self-contained HTML file (issue 6 §2):
// the run's data embedded as JSON, the page's script and style inlined, no
// external resource of any kind (no CDN, no font, no image, no request), so
// it opens from disk in any modern browser, offline.
//
// What the page shows, at the replay time t chosen by play/pause, the
// timeline slider (scrub), the speed selector or the arrow keys:
//  - every robot as a triangle pointing along its heading θ, filled with the
//    colour of its mode at t — blue viable (z0), orange not viable (z1), the
//    Okabe–Ito colours of the plots (plot.hpp) — with its name beside it;
//  - its trail: the path up to t, coloured by mode (all of it, the last 10 s,
//    or none);
//  - the sets in force at t: for every (robot, behavior, role) the last
//    snapshot with time ≤ t (records.hpp: a snapshot holds until the next of
//    its key), drawn only while the robot runs that behavior (always, for a
//    behavior name the robot's trajectory never shows). Soft sets pale
//    blue with a blue outline; hard sets dark grey with hatch marks on the
//    forbidden side. Of an unbounded set only its real facets are drawn, never
//    the edges of its drawing box;
//  - point obstacles with their dashed safety circle, polygon obstacles with
//    their safety band, patrol routes (corridor, legs, numbered waypoints),
//    the intruder's true path and its position at t, the estimates received
//    up to t (the latest with its uncertainty circle), formation links at t;
//  - the time, events as markers on the timeline (click one to jump to it),
//    the events near t in a list, and a legend.
// The view has an equal aspect ratio (one metre is the same number of pixels
// on both axes) and first fits every bounded thing drawn with a margin; the
// mouse wheel zooms about the cursor, a drag pans, a double click refits.
//
// Between two embedded samples a robot's drawn pose is interpolated linearly
// (θ along the shorter arc) and its mode is that of the earlier sample; at an
// embedded sample time it is drawn exactly at the logged pose.
//
// Size budget. A long run would make a page too heavy to open, so the
// embedded data are thinned, never rounded:
//  - trajectory: if the run has more than `max_points` rows (all robots
//    together), every robot keeps its samples 0, k, 2k, … and its last one,
//    with the smallest stride k that fits the budget. Kept samples hold their
//    exact logged values (doubles printed in the shortest form that reads back
//    to the same double);
//  - moving sets: if the snapshots hold more than `max_set_vertices` vertices,
//    every (robot, behavior, role) keeps its snapshots 0, k, 2k, … and its
//    last one, with the smallest k that fits, counting each snapshot of a key
//    at the key's mean vertex count (a key keeps at least its first and last
//    snapshot even if that is over budget);
//  - events: at most `max_events`, the earliest.
// The page states what was thinned ("sampling" in the data, shown under the
// legend).
//
// Test hook: the page defines window.viabotReplay = {times, robots, t0, t1,
// seek(t), time(), play(), pause(), worldToPixel(x, y), robotPixel(name),
// robotState(name), setLayer(name, visible), layers, ready}. Pixels are CSS
// pixels from the canvas's top-left corner (multiply by devicePixelRatio for
// the canvas's backing store). tests/replay/ uses it.
//
// Embedded data (the element <script type="application/json"
// id="viabot-data">; every '<' in it written as \u003c so that no text in a
// name or an event can end the element):
//   {"format": "viabot-replay", "version": 1, "title": str,
//    "time": [t_first, t_last],
//    "sampling": {"rows": n, "rows_kept": n, "stride": k,
//                 "set_vertices": n, "set_vertices_kept": n, "set_stride": k,
//                 "events": n, "events_kept": n},
//    "robots": [{"name": str, "behaviors": [str, ...],
//                "t": [...], "x": [...], "y": [...], "theta": [...],
//                "mode": [0 viable | 1 not_viable, ...],
//                "behavior": [index into behaviors, ...]}, ...],
//    "sets": [{"robot": str, "behavior": str, "role": "soft"|"hard",
//              "unbounded": bool, "clip": [x_min, y_min, x_max, y_max],
//              "t": [...], "vertices": [[[x, y], ...], ...]}, ...],
//    "events": [[t, robot, kind, detail], ...],
//    "scene": SCENE of output_writer.hpp}
// Robots appear in the order of their first row; a robot's samples are in
// time order.
#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>

#include "viabot/io/output_reader.hpp"

namespace viabot {

class OutputDirectory;

struct ReplayOptions {
  std::int64_t max_points = 200000;        ///< trajectory rows embedded, all robots together
  std::int64_t max_set_vertices = 200000;  ///< set vertices embedded, all snapshots together
  std::int64_t max_events = 20000;         ///< events embedded
  /// The page's title. Empty: the summary's "title" or "scenario" string,
  /// else (replay_output_directory) the folder's name, else "viabot replay".
  std::string title;

  /// Throws InputError naming the option if a value is out of range
  /// (max_points in [2, 100000000], max_set_vertices and max_events in
  /// [0, 100000000]).
  void validate() const;
};

/// The file's text. Throws InputError if the options are out of range or if
/// `max_points` is less than two samples per robot (first and last).
std::string render_html_replay(const RunOutput& run, const ReplayOptions& options = {});

/// Writes `name` (default replay.html) atomically into `dir`.
void write_html_replay(OutputDirectory& dir, const RunOutput& run, const ReplayOptions& options = {},
                       std::string_view name = "replay.html");

/// `viabot replay DIR [--out FILE]` and `viabot run --html`: reads the folder
/// (read_output_directory, so scene.json when present replaces the scene of
/// sets.json) and writes the replay atomically (a hidden temporary renamed
/// onto the name when complete). DIR must be a viabot folder
/// (OutputDirectory::reopen) unless `force`. `out` empty: DIR/replay.html;
/// otherwise the file `out` (its folder must exist), which may replace an
/// existing file only if that is a replay viabot wrote (its generator tag)
/// or with `force`: a user's file of that name is never overwritten
/// silently (OutputError). Returns the path written.
std::filesystem::path replay_output_directory(const std::filesystem::path& dir, const ReplayOptions& options = {},
                                              bool force = false, const std::filesystem::path& out = {});

}  // namespace viabot
