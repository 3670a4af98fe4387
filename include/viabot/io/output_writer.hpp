#pragma once
// A run's output folder, written so that it is never mistaken for something
// it is not (issue 4 §5; the file formats are DESIGN.md's "Interfaces others
// rely on").
//
// Guarantees of OutputDirectory:
//  1. It writes only into a folder that is new, empty, or marked by an
//     earlier viabot command of the same kind (OutputKind: a run's or a
//     sweep's). The marker, the file `.viabot-run`, records that kind and
//     the name of every file viabot wrote into the folder. A non-empty folder
//     without the marker, and a folder of the other kind, are refused with
//     OutputError (exit status 2), each with what it holds, unless `force`
//     is set. With `force` a foreign folder is marked and written into (its
//     files of the names written are replaced, the others kept); a folder
//     of the other kind is started over (the other command's files deleted,
//     any others kept).
//  2. Only files that the marker lists are ever deleted, and a file of the
//     folder that it does not list (a user's) is replaced only with `force`:
//     without it, writing that name throws OutputError before anything is
//     written. On a rerun into its own folder the old summary.json goes
//     first, so a half-rewritten folder never looks complete, then every
//     other file the marker lists, so that no stale file of an older run
//     survives (a sweep that resumes keeps the ones it names in `keep`:
//     runs.log and its copies). Temporaries left by a killed command are
//     deleted in any folder. A name enters the marker's list before its file
//     appears under it, so a command killed at any instant leaves no file of
//     its own unlisted; where it replaces a user's file (with `force`), the
//     name enters right after, so a kill never lists a user's file.
//  3. Every file is written to a temporary name in the same folder
//     (`.NAME.viabot-tmp-PID`, created with O_EXCL|O_NOFOLLOW) and renamed
//     onto NAME only once it is complete and closed. A killed run leaves at
//     most a hidden temporary, never a partial NAME. A writer destroyed
//     before close() (an exception unwound it) deletes its temporary.
//  4. File names are single path components: "", ".", "..", anything with a
//     '/' or a NUL, and names starting with ".viabot" are refused
//     (OutputError), so nothing is written outside the folder. rename()
//     replaces a symbolic link planted at NAME instead of writing through it.
//  5. Every write, flush, close and rename is checked. A folder that cannot
//     be created or written, or a full disk, throws IoFailure (exit status 1)
//     naming the path and the system's reason; the temporary is removed. A
//     path that cannot name a folder (a part of it is a file, the file
//     system takes no folders there, the name is too long) is the user's
//     to change: OutputError (exit status 2), saying what is allowed.
//  6. write_summary() writes summary.json with "completed": true. Call it
//     last, after every other writer is closed (checked: writing the summary
//     while a file is still open is a bug and aborts).
//  7. One process writes a folder at a time: create() and reopen() take an
//     flock() on the folder, held while an OutputDirectory of this process
//     on it lives (shared among them: a run reopens its folder for its plot)
//     and released by the kernel when the process ends. Another process's
//     create() or reopen() is refused with OutputError before it changes
//     anything, and so is a second create() in this process while the
//     folder is open (two threads running into one folder). A file system
//     without flock() is not guarded.
//  8. A run that fails in a folder that was not there, or that it found
//     without a marker (an empty one, or a user's with `force`), leaves it
//     as it found it, as far as it can: when the last handle goes without
//     write_summary() having completed, the files it wrote where there were
//     none are deleted, and so is the marker; a folder it created, and the
//     parents it created for it, are removed if nothing else is in them
//     then. (Files of a user's that it already replaced stay
//     replaced; a process killed outright cannot tidy up, and leaves the
//     marker listing only what it wrote.) A sweep keeps what it wrote: its
//     runs.log holds finished runs, which a resume reuses, and the marker
//     lets that resume in without --force.
//
// File formats (UTF-8, '\n' line ends; CSV numbers printed as %.17g, JSON
// numbers in nlohmann_json's form that reads back to the same double (its
// Grisu2: the shortest such form for nearly every double), so both
// round-trip bit for bit; NaN and ±Inf are refused with NonFiniteValueError
// naming the file, the field and the row; locale-independent):
//
//   trajectory.csv   header `t,robot,x,y,theta,v,w,mode,behavior`, one row per
//                    robot per sample (TrajectoryRow), mode `viable` or
//                    `not_viable`.
//   events.csv       header `t,robot,kind,detail` (EventRow).
//   Text fields are RFC 4180: a field holding a comma, a double quote, a CR or
//   a LF is enclosed in double quotes, with each double quote doubled.
//
//   sets.json        {"format": "viabot-sets", "version": 1,
//                     "sets": [ {"robot": str, "behavior": str,
//                                "role": "soft"|"hard", "t": number,
//                                "vertices": [[x, y], ...],   // CCW
//                                "unbounded": bool,
//                                "clip": [x_min, y_min, x_max, y_max]}, ... ],
//                     "scene": SCENE}
//                    one set per line, in the order written (SetSnapshot).
//   scene.json       SCENE alone (optional; when present, `viabot plot` uses it
//                    instead of the "scene" of sets.json, so a scene can be
//                    redrawn with a different overlay without a rerun).
//   SCENE          = {"point_obstacles":   [{"center": [x, y], "safety_distance": d}],
//                     "polygon_obstacles": [{"vertices": [[x, y], ...], "safety_distance": d}],
//                     "routes":            [{"robot": str, "waypoints": [[x, y], ...],
//                                            "closed": bool, "corridor_width": w}],
//                     "intruders":         [{"name": str, "path": [[t, x, y], ...],
//                                            "estimates": [[t, x, y, radius], ...]}],
//                     "formation_links":   [{"leader": str, "follower": str}]}
//                    every key optional when read (missing means empty).
//   summary.json     free-form object built by the simulator, plus
//                    "completed": true; indented by 2.
#include <cstdint>
#include <filesystem>
#include <memory>
#include <nlohmann/json_fwd.hpp>
#include <span>
#include <string>
#include <string_view>

#include "viabot/io/output_error.hpp"
#include "viabot/io/records.hpp"

namespace viabot {

class AtomicFile;  // src/io/atomic_file.hpp

/// The exact header lines (without the newline).
inline constexpr std::string_view kTrajectoryHeader = "t,robot,x,y,theta,v,w,mode,behavior";
inline constexpr std::string_view kEventsHeader = "t,robot,kind,detail";

/// Streams trajectory.csv. Not copyable; movable.
class TrajectoryWriter {
 public:
  TrajectoryWriter(TrajectoryWriter&&) noexcept;
  TrajectoryWriter& operator=(TrajectoryWriter&&) noexcept;
  ~TrajectoryWriter();  ///< deletes the temporary if close() was not reached

  /// Appends one row. Throws NonFiniteValueError (and writes nothing) if a
  /// number is NaN or infinite, IoFailure if the write fails.
  void write(const TrajectoryRow& row);
  /// The line write() would write for `row`, its '\n' included, appended
  /// to `line`; false, appending nothing, if a number is NaN or infinite
  /// (write() then names the row). Depends on nothing but `row`, so that
  /// rows can be formatted on several threads at once.
  static bool format(const TrajectoryRow& row, std::string& line);
  /// Appends a line made by format(); the two together write what write()
  /// writes.
  void write_formatted(std::string_view line);
  /// Completes the file: flush, close, rename onto trajectory.csv.
  void close();
  std::uint64_t rows_written() const { return rows_; }

 private:
  friend class OutputDirectory;
  explicit TrajectoryWriter(std::unique_ptr<AtomicFile> file);
  static void append_row(const TrajectoryRow& row, std::string& line);  // format() without the check
  std::unique_ptr<AtomicFile> file_;
  std::string line_;  // reused, so that a row costs no allocation once warm
  std::uint64_t rows_ = 0;
};

/// Streams events.csv. Same rules as TrajectoryWriter.
class EventWriter {
 public:
  EventWriter(EventWriter&&) noexcept;
  EventWriter& operator=(EventWriter&&) noexcept;
  ~EventWriter();

  void write(const EventRow& row);
  void close();
  std::uint64_t rows_written() const { return rows_; }

 private:
  friend class OutputDirectory;
  explicit EventWriter(std::unique_ptr<AtomicFile> file);
  std::unique_ptr<AtomicFile> file_;
  std::string line_;
  std::uint64_t rows_ = 0;
};

/// Streams sets.json: snapshots one by one as the run makes them, the scene
/// at the end (close()).
class SetsWriter {
 public:
  SetsWriter(SetsWriter&&) noexcept;
  SetsWriter& operator=(SetsWriter&&) noexcept;
  ~SetsWriter();

  /// Throws NonFiniteValueError for a non-finite time or vertex.
  void write(const SetSnapshot& snapshot);
  /// The record write() would write for `snapshot`, without the separator
  /// before it, appended to `record`; false, appending nothing, for a
  /// non-finite number (write() then names the set). Depends on nothing but
  /// `snapshot`, like TrajectoryWriter::format().
  static bool format(const SetSnapshot& snapshot, std::string& record);
  /// Appends a record made by format(), after its separator.
  void write_formatted(std::string_view record);
  /// Writes the scene, completes and renames the file.
  void close(const SceneOverlay& scene);
  std::uint64_t sets_written() const { return count_; }

 private:
  friend class OutputDirectory;
  explicit SetsWriter(std::unique_ptr<AtomicFile> file);
  std::unique_ptr<AtomicFile> file_;
  std::string line_;  // reused, so that a set costs no allocation once warm
  std::uint64_t count_ = 0;
};

/// A file that a library writes through its own open-by-name call (libmatio's
/// Mat_CreateVer): rule 3 still holds. temporary_path() is the hidden
/// temporary, already created empty with O_EXCL|O_NOFOLLOW; the library opens
/// it by that name, writes and closes it; commit() then renames it onto NAME.
/// Destroyed before commit(), it deletes the temporary. Until committed it
/// counts as an open file (rule 6).
class PathFileWriter {
 public:
  PathFileWriter(PathFileWriter&&) noexcept;
  PathFileWriter& operator=(PathFileWriter&&) noexcept;
  ~PathFileWriter();

  const std::filesystem::path& temporary_path() const;
  /// Renames the (closed) temporary onto NAME.
  void commit();

 private:
  friend class OutputDirectory;
  explicit PathFileWriter(std::unique_ptr<AtomicFile> file);
  std::unique_ptr<AtomicFile> file_;
};

/// Which kind of command made an output folder; recorded in its marker, so
/// that a run never takes a sweep's folder for its own, nor a sweep a run's.
enum class OutputKind { kRun, kSweep };

class OutputDirectory {
 public:
  static constexpr std::string_view kMarkerName = ".viabot-run";

  /// For a command of `kind` that fills the folder anew: creates `dir` (and
  /// its parents) if needed and applies rules 1–2 above; `keep` names
  /// listed files of an earlier command of the same kind that survive (a
  /// resumed sweep's runs.log). Throws OutputError if `dir` cannot name a
  /// folder, is a foreign non-empty folder or one of the other kind
  /// (without force), IoFailure if it cannot be created or cleaned.
  static OutputDirectory create(const std::filesystem::path& dir, bool force = false,
                                OutputKind kind = OutputKind::kRun, std::span<const std::string> keep = {});
  /// For adding files to a finished run (`viabot plot DIR`): `dir` must exist
  /// and carry a run's marker (or force); nothing is deleted. In a process
  /// that has the folder open already (a run drawing its own plot), the
  /// handle shares that one's state, and so its rules (its `force`).
  static OutputDirectory reopen(const std::filesystem::path& dir, bool force = false);

  OutputDirectory(OutputDirectory&&) noexcept;
  OutputDirectory& operator=(OutputDirectory&&) noexcept;
  ~OutputDirectory();

  const std::filesystem::path& path() const;

  TrajectoryWriter open_trajectory();  ///< trajectory.csv, header written
  EventWriter open_events();           ///< events.csv, header written
  SetsWriter open_sets();              ///< sets.json

  /// sets.json in one call.
  void write_sets(std::span<const SetSnapshot> sets, const SceneOverlay& scene);
  /// scene.json (optional overlay file; see the formats above).
  void write_scene(const SceneOverlay& scene);
  /// summary.json = `summary` (an object) + "completed": true. Last.
  /// Throws OutputError if `summary` is not an object or already has a
  /// "completed" key, NonFiniteValueError if it holds a non-finite number.
  void write_summary(const nlohmann::json& summary);
  /// Any other file (a plot), written atomically with `bytes` as contents.
  /// `name` must be a single component (rule 4).
  void write_file(std::string_view name, std::string_view bytes);
  /// Any other file, for a library that writes files by path (see
  /// PathFileWriter). `name` must be a single component (rule 4).
  PathFileWriter open_by_path(std::string_view name);
  /// Lists `name` in the marker as a file of this command's, for a file the
  /// caller creates or replaces by its own means (a sweep's runs.log, which
  /// grows in place): call it first. Rules 2 and 4 apply as to the others.
  void claim(std::string_view name);

  /// Number of writers opened and not yet closed or destroyed.
  int open_files() const;

 private:
  struct State;
  explicit OutputDirectory(std::shared_ptr<State> state);
  std::unique_ptr<AtomicFile> open_file(std::string_view name);
  std::shared_ptr<State> state_;
};

/// Rule 2 ahead of time, for a command that knows every name it will
/// write into a run's folder: throws the OutputError that writing one of
/// them would throw (a user's file of that name in a folder viabot marked,
/// without force), so that the command stops before it has changed
/// anything, not after a long run. The folder is not locked meanwhile:
/// the writes check again.
void check_output_names(const std::filesystem::path& dir, std::span<const std::string> names, bool force);

/// Checks rule 4 for `name`; throws OutputError naming it otherwise.
void check_output_file_name(std::string_view name);

}  // namespace viabot
