#include "viabot/io/output_writer.hpp"

#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <map>
#include <mutex>
#include <nlohmann/json.hpp>
#include <optional>
#include <set>
#include <system_error>
#include <vector>

#include "atomic_file.hpp"
#include "folder_lock.hpp"
#include "folder_marker.hpp"
#include "output_format.hpp"

namespace viabot {
namespace fs = std::filesystem;
using output_format::append_double;
using output_format::append_field;

const char* to_string(TrajectoryRow::Mode mode) {
  return mode == TrajectoryRow::Mode::kViable ? "viable" : "not_viable";
}

const char* to_string(SetRole role) { return role == SetRole::kSoft ? "soft" : "hard"; }

namespace {

[[noreturn, gnu::noinline, gnu::cold]] void throw_not_finite(double v, const char* file, const char* field,
                                                           std::uint64_t row, std::string_view robot, double t) {
  std::string msg = std::string(file) + ": row " + std::to_string(row + 1) + " (robot '" + std::string(robot) +
                    "', t = ";
  append_double(msg, t);
  msg += std::string("): field '") + field + "' is " + (std::isnan(v) ? "NaN" : "infinite") +
         "; output files hold finite numbers only";
  throw NonFiniteValueError(msg);
}

// Inlined: every number of every row passes here.
inline void finite_or_throw(double v, const char* file, const char* field, std::uint64_t row, std::string_view robot,
                            double t) {
  if (!std::isfinite(v)) throw_not_finite(v, file, field, row, robot, t);
}

[[noreturn]] void io_failure(const std::string& what, const fs::path& p, const std::error_code& ec) {
  throw IoFailure(what + " '" + p.string() + "': " + ec.message());
}

void remove_if_present(const fs::path& p) {
  std::error_code ec;
  fs::remove(p, ec);
  if (ec && ec != std::errc::no_such_file_or_directory) io_failure("cannot delete", p, ec);
}

}  // namespace

void check_output_file_name(std::string_view name) {
  const bool ok = !name.empty() && name != "." && name != ".." &&
                  name.find('/') == std::string_view::npos && name.find('\0') == std::string_view::npos &&
                  name.substr(0, 7) != ".viabot";
  if (!ok)
    throw OutputError("output file name '" + std::string(name) +
                      "' is not allowed: it must be a single file name inside the output directory (no '/', "
                      "not '.' or '..', not starting with '.viabot')");
}

// ---------------------------------------------------------------- writers

TrajectoryWriter::TrajectoryWriter(std::unique_ptr<AtomicFile> file) : file_(std::move(file)) {
  line_.reserve(256);
  file_->write(std::string(kTrajectoryHeader) + "\n");
}
TrajectoryWriter::TrajectoryWriter(TrajectoryWriter&&) noexcept = default;
TrajectoryWriter& TrajectoryWriter::operator=(TrajectoryWriter&&) noexcept = default;
TrajectoryWriter::~TrajectoryWriter() = default;

void TrajectoryWriter::write(const TrajectoryRow& r) {
  VIABOT_ASSERT(file_ != nullptr, "TrajectoryWriter used after move");
  const char* f = "trajectory.csv";
  finite_or_throw(r.t, f, "t", rows_, r.robot, r.t);
  finite_or_throw(r.x, f, "x", rows_, r.robot, r.t);
  finite_or_throw(r.y, f, "y", rows_, r.robot, r.t);
  finite_or_throw(r.theta, f, "theta", rows_, r.robot, r.t);
  finite_or_throw(r.v, f, "v", rows_, r.robot, r.t);
  finite_or_throw(r.w, f, "w", rows_, r.robot, r.t);
  line_.clear();
  append_row(r, line_);
  file_->write(line_);
  ++rows_;
}

bool TrajectoryWriter::format(const TrajectoryRow& r, std::string& line) {
  const bool finite = std::isfinite(r.t) && std::isfinite(r.x) && std::isfinite(r.y) && std::isfinite(r.theta) &&
                      std::isfinite(r.v) && std::isfinite(r.w);
  if (!finite) return false;
  append_row(r, line);
  return true;
}

void TrajectoryWriter::write_formatted(std::string_view line) {
  VIABOT_ASSERT(file_ != nullptr, "TrajectoryWriter used after move");
  file_->write(line);
  ++rows_;
}

void TrajectoryWriter::append_row(const TrajectoryRow& r, std::string& line) {
  append_double(line, r.t);
  line.push_back(',');
  append_field(line, r.robot);
  for (double v : {r.x, r.y, r.theta, r.v, r.w}) {
    line.push_back(',');
    append_double(line, v);
  }
  line.push_back(',');
  line.append(to_string(r.mode));
  line.push_back(',');
  append_field(line, r.behavior);
  line.push_back('\n');
}

void TrajectoryWriter::close() {
  VIABOT_ASSERT(file_ != nullptr, "TrajectoryWriter used after move");
  file_->commit();
}

EventWriter::EventWriter(std::unique_ptr<AtomicFile> file) : file_(std::move(file)) {
  file_->write(std::string(kEventsHeader) + "\n");
}
EventWriter::EventWriter(EventWriter&&) noexcept = default;
EventWriter& EventWriter::operator=(EventWriter&&) noexcept = default;
EventWriter::~EventWriter() = default;

void EventWriter::write(const EventRow& r) {
  VIABOT_ASSERT(file_ != nullptr, "EventWriter used after move");
  finite_or_throw(r.t, "events.csv", "t", rows_, r.robot, r.t);
  line_.clear();
  append_double(line_, r.t);
  line_.push_back(',');
  append_field(line_, r.robot);
  line_.push_back(',');
  append_field(line_, r.kind);
  line_.push_back(',');
  append_field(line_, r.detail);
  line_.push_back('\n');
  file_->write(line_);
  ++rows_;
}

void EventWriter::close() {
  VIABOT_ASSERT(file_ != nullptr, "EventWriter used after move");
  file_->commit();
}

SetsWriter::SetsWriter(std::unique_ptr<AtomicFile> file) : file_(std::move(file)) {
  file_->write("{\"format\": \"viabot-sets\", \"version\": 1,\n\"sets\": [");
}
SetsWriter::SetsWriter(SetsWriter&&) noexcept = default;
SetsWriter& SetsWriter::operator=(SetsWriter&&) noexcept = default;
SetsWriter::~SetsWriter() = default;

void SetsWriter::write(const SetSnapshot& s) {
  VIABOT_ASSERT(file_ != nullptr, "SetsWriter used after move");
  if (!output_format::is_finite(s)) {
    output_format::check_finite(
        s, "sets.json: set " + std::to_string(count_) + " (robot '" + s.robot + "', behavior '" + s.behavior + "')");
  }
  line_ = count_ == 0 ? "\n" : ",\n";
  output_format::append_json(line_, s);
  file_->write(line_);
  ++count_;
}

bool SetsWriter::format(const SetSnapshot& s, std::string& record) {
  if (!output_format::is_finite(s)) return false;
  output_format::append_json(record, s);
  return true;
}

void SetsWriter::write_formatted(std::string_view record) {
  VIABOT_ASSERT(file_ != nullptr, "SetsWriter used after move");
  line_ = count_ == 0 ? "\n" : ",\n";  // one write of the file, not two
  line_.append(record);
  file_->write(line_);
  ++count_;
}

void SetsWriter::close(const SceneOverlay& scene) {
  VIABOT_ASSERT(file_ != nullptr, "SetsWriter used after move");
  output_format::check_finite(scene, "sets.json: scene");
  file_->write("\n],\n\"scene\": " + output_format::to_json(scene).dump() + "}\n");
  file_->commit();
}

// ---------------------------------------------------------------- directory

namespace {

constexpr std::string_view kSummaryName = "summary.json";

// Rule 5: a path that cannot name a folder is the user's to change (exit
// status 2, with what is allowed); a folder that the system cannot make or
// reach (no permission, a read-only or full disk) is a failure (1).
[[noreturn]] void refuse_or_fail(const std::string& what, const fs::path& dir, const std::error_code& ec) {
  const std::string head = "output directory '" + dir.string() + "' cannot be used: ";
  switch (ec.value()) {
    case ENOTDIR: {
      // The first part of the path that exists and is not a folder.
      fs::path part;
      for (const auto& component : dir) {
        part /= component;
        std::error_code e;
        const auto st = fs::status(part, e);
        if (!e && fs::exists(st) && !fs::is_directory(st))
          throw OutputError(head + "'" + part.string() + "' is a file, not a folder; allowed: a path whose existing parts are folders");
      }
      throw OutputError(head + "a part of the path is not a folder; allowed: a path whose existing parts are folders");
    }
    case EEXIST: {
      // create_directories() met a name it could not follow: a symbolic
      // link to nothing.
      fs::path part;
      for (const auto& component : dir) {
        part /= component;
        std::error_code e, f;
        if (fs::is_symlink(fs::symlink_status(part, e)) && !fs::exists(fs::status(part, f)))
          throw OutputError(head + "'" + part.string() + "' is a symbolic link to nothing; allowed: a path whose "
                            "existing parts are folders");
      }
      io_failure(what, dir, ec);
    }
    case ENOENT:
    case EPERM:
      throw OutputError(head + "the file system there takes no new folders (" + ec.message() +
                        "); allowed: a folder on a disk that holds files");
    case ENAMETOOLONG:
      throw OutputError(head + ec.message() + "; allowed: names of at most 255 bytes in a path of at most 4095");
    case ELOOP:
      throw OutputError(head + ec.message() + "; allowed: a path without a loop of symbolic links");
    default:
      io_failure(what, dir, ec);
  }
}

// The names in `dir`, hidden ones included.
std::set<std::string> names_in(const fs::path& dir) {
  std::set<std::string> names;
  std::error_code ec;
  for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec))
    names.insert(it->path().filename().string());
  if (ec) io_failure("cannot read output directory", dir, ec);
  return names;
}

bool present(const fs::path& p) {
  std::error_code ec;
  return fs::exists(fs::symlink_status(p, ec));
}

// What a marker lists and the folder still holds, for messages, the files
// that say most about it first: "runs.log, summary.json, runs.csv,
// hist_deadlock_events.png and 4 more files".
std::string describe_files(const fs::path& dir, const FolderMarker& marker) {
  constexpr std::string_view kTellingFirst[] = {"runs.log",  "trajectory.csv", "summary.json",
                                                "runs.csv",  "events.csv",     "sets.json"};
  std::vector<std::string> names;
  for (auto name : kTellingFirst)
    if (marker.files.contains(std::string(name)) && present(dir / std::string(name))) names.emplace_back(name);
  for (const auto& name : marker.files)
    if (std::find(std::begin(kTellingFirst), std::end(kTellingFirst), name) == std::end(kTellingFirst) &&
        present(dir / name))
      names.push_back(name);
  if (names.empty()) return "nothing but its marker";
  constexpr std::size_t kShown = 4;
  std::string text;
  for (std::size_t i = 0; i < std::min(names.size(), kShown); ++i) text += (i ? ", " : "") + names[i];
  if (names.size() > kShown) text += " and " + std::to_string(names.size() - kShown) + " more files";
  return text;
}

[[noreturn]] void refuse_users_file(const fs::path& dir, const std::string& name) {
  throw OutputError("output directory '" + dir.string() + "': '" + name +
                    "' is there and viabot did not write it (the folder's " +
                    std::string(OutputDirectory::kMarkerName) +
                    " does not list it); move it away, or use --force to replace it");
}

}  // namespace

void check_output_names(const fs::path& dir, std::span<const std::string> names, bool force) {
  if (force) return;
  const auto marker = read_folder_marker(dir);
  // A folder without a marker, or of another kind, is create()'s to refuse.
  if (!marker || marker->kind != to_string(OutputKind::kRun)) return;
  for (const auto& name : names)
    if (!marker->files.contains(name) && present(dir / name)) refuse_users_file(dir, name);
}

struct OutputDirectory::State {
  fs::path dir;
  AtomicFile::OpenCounter open = std::make_shared<int>(0);
  std::shared_ptr<const FolderLock> lock;  // held while this process writes the folder
  bool force = false;                      // a user's file may be replaced (rule 2)
  // The marker as this command keeps it. Absent only in a folder without
  // one that was reopened with force: what is written there is the user's.
  std::optional<FolderMarker> marker;
  std::mutex marker_mutex;  // one rewrite of the marker at a time
  // Rule 8: a run in a folder that was new or existed without a marker
  // takes back, if it does not finish, the files it wrote where `found` had
  // none, its marker, and the folders it created (`created`, deepest first).
  bool tidy_up_unless_finished = false;
  std::set<std::string> found;
  std::vector<fs::path> created;
  bool finished = false;
  std::pair<dev_t, ino_t> id{};

  ~State();

  // Rule 2 for a name about to be written: refuses a user's file unless
  // forced, and lists the name now if nothing is there; true if it must be
  // listed once its file has replaced the user's (list()).
  bool admit(const std::string& name);
  // Adds `name` to the marker's list (a rewrite of the marker if it is new).
  void list(const std::string& name);

  // This process's folders being written, so that a reopen() shares the
  // state of the command that has the folder open (its force, its list).
  struct Open {
    std::mutex mutex;
    std::map<std::pair<dev_t, ino_t>, std::weak_ptr<State>> states;
  };
  static Open& open_folders() {
    static Open folders;
    return folders;
  }
  static std::optional<std::pair<dev_t, ino_t>> identity(const fs::path& dir) {
    struct stat st {};
    if (::stat(dir.c_str(), &st) != 0) return std::nullopt;
    return std::pair{st.st_dev, st.st_ino};
  }
  static void enter(const std::shared_ptr<State>& state) {
    const auto id = identity(state->dir);
    if (!id) return;
    state->id = *id;
    Open& folders = open_folders();
    const std::lock_guard<std::mutex> guard(folders.mutex);
    folders.states[*id] = state;
  }
  static std::shared_ptr<State> find(const fs::path& dir) {
    const auto id = identity(dir);
    if (!id) return nullptr;
    Open& folders = open_folders();
    const std::lock_guard<std::mutex> guard(folders.mutex);
    const auto it = folders.states.find(*id);
    return it == folders.states.end() ? nullptr : it->second.lock();
  }
};

OutputDirectory::State::~State() {
  if (tidy_up_unless_finished && !finished && marker) {
    // Still under the folder's lock (a member, released after this body).
    for (const auto& name : marker->files)
      if (!found.contains(name)) ::unlink((dir / name).c_str());
    ::unlink((dir / std::string(kMarkerName)).c_str());
    // rmdir() takes only an empty folder: whatever another hand put there
    // meanwhile stays, and so do the folders above it.
    for (const auto& folder : created) ::rmdir(folder.c_str());
  }
  Open& folders = open_folders();
  const std::lock_guard<std::mutex> guard(folders.mutex);
  const auto it = folders.states.find(id);
  if (it != folders.states.end() && it->second.expired()) folders.states.erase(it);
}

bool OutputDirectory::State::admit(const std::string& name) {
  if (!marker) return false;
  {
    const std::lock_guard<std::mutex> guard(marker_mutex);
    if (marker->files.contains(name)) return false;
  }
  if (present(dir / name)) {
    if (!force) refuse_users_file(dir, name);
    return true;
  }
  list(name);
  return false;
}

void OutputDirectory::State::list(const std::string& name) {
  if (!marker) return;
  const std::lock_guard<std::mutex> guard(marker_mutex);
  if (!marker->files.insert(name).second) return;
  try {
    write_folder_marker(dir, *marker);
  } catch (...) {
    marker->files.erase(name);
    throw;
  }
}

OutputDirectory::OutputDirectory(std::shared_ptr<State> state) : state_(std::move(state)) {}
OutputDirectory::OutputDirectory(OutputDirectory&&) noexcept = default;
OutputDirectory& OutputDirectory::operator=(OutputDirectory&&) noexcept = default;
OutputDirectory::~OutputDirectory() = default;

const fs::path& OutputDirectory::path() const { return state_->dir; }
int OutputDirectory::open_files() const { return *state_->open; }

OutputDirectory OutputDirectory::create(const fs::path& dir, bool force, OutputKind kind,
                                        std::span<const std::string> keep) {
  if (dir.empty()) throw OutputError("output directory: the path is empty");
  std::error_code ec;
  const auto st = fs::status(dir, ec);
  if (ec && ec != std::errc::no_such_file_or_directory && ec != std::errc::not_a_directory)
    refuse_or_fail("cannot inspect output directory", dir, ec);
  const bool exists = !ec && fs::exists(st);
  if (exists && !fs::is_directory(st))
    throw OutputError("output directory '" + dir.string() + "' exists and is not a directory");

  auto state = std::make_shared<State>();
  state->dir = dir;
  state->force = force;
  const std::string wanted = to_string(kind);
  FolderMarker marker{wanted, {}, false};
  std::optional<FolderMarker> found_marker;
  std::set<std::string> found;
  std::vector<fs::path> created;
  if (!exists) {
    // The folders create_directories() is about to make, as it walks the
    // path: `dir` and each parent up to the first that exists.
    for (fs::path p = dir; !p.empty() && !fs::exists(p, ec); p = p.parent_path()) {
      created.push_back(p);
      if (p == p.parent_path()) break;
    }
    fs::create_directories(dir, ec);
    if (ec) refuse_or_fail("cannot create output directory", dir, ec);
    state->lock = FolderLock::acquire(dir, FolderLock::InProcess::kRefuse);
  } else {
    state->lock = FolderLock::acquire(dir, FolderLock::InProcess::kRefuse);
    found_marker = read_folder_marker(dir);
    found = names_in(dir);
    if (!found_marker && !found.empty() && !force)
      throw OutputError("output directory '" + dir.string() +
                        "' is not empty and was not made by viabot (it has no " + std::string(kMarkerName) +
                        " marker); choose a new or empty directory, or use --force to write into it anyway (files "
                        "of the names written are replaced, the others kept)");
    const bool other_kind = found_marker && found_marker->kind != wanted;
    if (other_kind && !force)
      throw OutputError("output directory '" + dir.string() + "' holds the output of a viabot " + found_marker->kind +
                        " (" + describe_files(dir, *found_marker) + "), not of a " + wanted +
                        "; choose another folder, or use --force to start over there (the " + found_marker->kind +
                        "'s files are deleted, any others kept)");
    // Rule 2: only what the marker lists goes, the old summary first, so
    // the folder stops looking complete before anything in it changes. A
    // folder of the other kind (forced) is started over: nothing is kept.
    const std::set<std::string> listed = found_marker ? found_marker->files : std::set<std::string>{};
    const auto kept = [&](const std::string& name) {
      return !other_kind && name != kSummaryName && std::find(keep.begin(), keep.end(), name) != keep.end();
    };
    if (listed.contains(std::string(kSummaryName))) remove_if_present(dir / std::string(kSummaryName));
    for (const auto& name : listed) {
      if (kept(name)) {
        if (present(dir / name)) marker.files.insert(name);
      } else {
        remove_if_present(dir / name);
      }
    }
    for (const auto& name : found)
      if (AtomicFile::is_temporary_name(name)) remove_if_present(dir / name);
  }
  // The marker is in place before any file of this command's appears.
  write_folder_marker(dir, marker);
  state->marker = std::move(marker);
  state->tidy_up_unless_finished = kind == OutputKind::kRun && !found_marker;
  if (state->tidy_up_unless_finished) {
    state->found = std::move(found);
    state->created = std::move(created);
  }
  State::enter(state);
  return OutputDirectory(std::move(state));
}

OutputDirectory OutputDirectory::reopen(const fs::path& dir, bool force) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) throw OutputError("output directory '" + dir.string() + "' does not exist");
  if (auto shared = State::find(dir)) return OutputDirectory(std::move(shared));
  auto marker = read_folder_marker(dir);
  if (!force && !marker)
    throw OutputError("directory '" + dir.string() + "' was not made by viabot (it has no " +
                      std::string(kMarkerName) + " marker); use --force to write into it anyway");
  if (!force && marker->kind != to_string(OutputKind::kRun))
    throw OutputError("directory '" + dir.string() + "' holds the output of a viabot " + marker->kind + " (" +
                      describe_files(dir, *marker) + "), not of a run; `viabot plot` and `viabot replay` read "
                      "the folder of a run (`viabot sweep replay " + dir.string() +
                      " --run K --out DIR` writes one for run K of a sweep); use --force to write into it anyway");
  auto state = std::make_shared<State>();
  state->dir = dir;
  state->force = force;
  state->lock = FolderLock::acquire(dir);
  state->marker = std::move(marker);
  State::enter(state);
  return OutputDirectory(std::move(state));
}

std::unique_ptr<AtomicFile> OutputDirectory::open_file(std::string_view name) {
  check_output_file_name(name);
  const std::string listed_name(name);
  const bool list_once_in_place = state_->admit(listed_name);
  auto file = std::make_unique<AtomicFile>(state_->dir, name, state_->open);
  if (list_once_in_place) file->after_commit([state = state_, listed_name] { state->list(listed_name); });
  return file;
}

void OutputDirectory::claim(std::string_view name) {
  check_output_file_name(name);
  const std::string listed_name(name);
  // A user's file (forced) is listed at once too: the caller replaces it
  // right away, and there is no rename to wait for.
  if (state_->admit(listed_name)) state_->list(listed_name);
}

TrajectoryWriter OutputDirectory::open_trajectory() { return TrajectoryWriter(open_file("trajectory.csv")); }
EventWriter OutputDirectory::open_events() { return EventWriter(open_file("events.csv")); }
SetsWriter OutputDirectory::open_sets() { return SetsWriter(open_file("sets.json")); }

void OutputDirectory::write_sets(std::span<const SetSnapshot> sets, const SceneOverlay& scene) {
  SetsWriter w = open_sets();
  for (const auto& s : sets) w.write(s);
  w.close(scene);
}

void OutputDirectory::write_scene(const SceneOverlay& scene) {
  output_format::check_finite(scene, "scene.json");
  write_file("scene.json", output_format::to_json(scene).dump(2) + "\n");
}

void OutputDirectory::write_summary(const nlohmann::json& summary) {
  VIABOT_ASSERT(*state_->open == 0, "summary.json must be written after every other output file is closed");
  if (!summary.is_object()) throw OutputError("summary.json: the summary must be a JSON object");
  if (summary.contains("completed"))
    throw OutputError("summary.json: the key 'completed' is reserved; write_summary() adds it");
  output_format::check_finite(summary, "summary.json");
  nlohmann::json j = summary;
  j["completed"] = true;
  write_file(kSummaryName, j.dump(2) + "\n");
  state_->finished = true;
}

PathFileWriter::PathFileWriter(std::unique_ptr<AtomicFile> file) : file_(std::move(file)) {}
PathFileWriter::PathFileWriter(PathFileWriter&&) noexcept = default;
PathFileWriter& PathFileWriter::operator=(PathFileWriter&&) noexcept = default;
PathFileWriter::~PathFileWriter() = default;

const fs::path& PathFileWriter::temporary_path() const {
  VIABOT_ASSERT(file_ != nullptr, "PathFileWriter used after move");
  return file_->temporary_path();
}

// The AtomicFile's own stream never wrote a byte, so its flush and close in
// commit() leave what the library wrote through the name untouched.
void PathFileWriter::commit() {
  VIABOT_ASSERT(file_ != nullptr, "PathFileWriter used after move");
  file_->commit();
}

PathFileWriter OutputDirectory::open_by_path(std::string_view name) { return PathFileWriter(open_file(name)); }

void OutputDirectory::write_file(std::string_view name, std::string_view bytes) {
  auto f = open_file(name);
  f->write(bytes);
  f->commit();
}

}  // namespace viabot
