#pragma once
// The marker `.viabot-run` of an output folder (private to the io layer): it
// says which kind of command made the folder and which files of the folder
// viabot wrote, so that a later command replaces or deletes those and no
// others, and a run and a sweep never take each other's folder for their own.
//
// Format (JSON, indented by 2, keys in this order):
//   {"about": "<a sentence for a person who opens the file>",
//    "files": ["events.csv", ...],     // sorted, each a single file name
//    "format": "viabot-folder",
//    "kind": "run" | "sweep"}
//
// A marker without "format": "viabot-folder" is one of an older viabot
// (its whole text was "This directory holds the output of a viabot run;
// viabot may overwrite it."). It named neither the kind nor the files, so
// both are worked out as read_folder_marker() says.
#include <filesystem>
#include <optional>
#include <set>
#include <string>

#include "viabot/io/output_writer.hpp"

namespace viabot {

struct FolderMarker {
  /// "run" or "sweep" (to_string(OutputKind)); another word is a kind this
  /// viabot does not know (a newer one's), which no command takes for its own.
  std::string kind;
  /// The files of the folder that viabot wrote (single names).
  std::set<std::string> files;
  /// Read from an older viabot's marker (kind and files worked out).
  bool legacy = false;
};

const char* to_string(OutputKind kind);

/// The marker of `dir`, or nullopt if it has none. Throws IoFailure if it
/// exists and cannot be read.
///
/// An older viabot's marker is read as follows, choosing what loses nothing:
///  - kind: a sweep's if the folder holds runs.log (an older sweep wrote it
///    right after its marker, and no run writes one), a run's otherwise.
///    Reading every old marker as a run's would make the first resume of an
///    old sweep ask for --force, which starts over and loses its runs.
///  - files: the names that kind of command wrote (a run's trajectory.csv,
///    events.csv, sets.json, plot.png, ...; a sweep's runs.log, runs.csv,
///    hist_*.png, ...; both kinds' summary.json) that are no older than the
///    marker. An older viabot rewrote its marker as a command started,
///    before it wrote anything, so every file it wrote is at least as new;
///    a user's file that a --force run found in the folder is older, and is
///    left alone. (runs.log counts also when older, by its header: a resume
///    with no run left appends nothing to it.) scene.json is never counted:
///    no command writes it; it is the overlay a user writes for `viabot plot`.
std::optional<FolderMarker> read_folder_marker(const std::filesystem::path& dir);

/// Writes `marker` as `dir`'s marker, atomically (a hidden temporary renamed
/// onto it). Throws IoFailure.
void write_folder_marker(const std::filesystem::path& dir, const FolderMarker& marker);

}  // namespace viabot
