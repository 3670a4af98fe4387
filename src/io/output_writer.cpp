#include "viabot/io/output_writer.hpp"

#include <cerrno>
#include <cmath>
#include <cstring>
#include <nlohmann/json.hpp>
#include <system_error>

#include "atomic_file.hpp"
#include "folder_lock.hpp"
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

// The files a run writes; a rerun deletes them after summary.json.
constexpr std::string_view kRunFiles[] = {"trajectory.csv", "events.csv",     "sets.json",      "scene.json",
                                          "plot.png",       "plot.svg",       "trajectory.mat", "trajectory.json",
                                          "replay.html"};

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

struct OutputDirectory::State {
  fs::path dir;
  AtomicFile::OpenCounter open = std::make_shared<int>(0);
  std::shared_ptr<const FolderLock> lock;  // held while this process writes the folder
};


OutputDirectory::OutputDirectory(std::shared_ptr<State> state) : state_(std::move(state)) {}
OutputDirectory::OutputDirectory(OutputDirectory&&) noexcept = default;
OutputDirectory& OutputDirectory::operator=(OutputDirectory&&) noexcept = default;
OutputDirectory::~OutputDirectory() = default;

const fs::path& OutputDirectory::path() const { return state_->dir; }
int OutputDirectory::open_files() const { return *state_->open; }

OutputDirectory OutputDirectory::create(const fs::path& dir, bool force) {
  if (dir.empty()) throw OutputError("output directory: the path is empty");
  std::error_code ec;
  const auto st = fs::status(dir, ec);
  if (ec && ec != std::errc::no_such_file_or_directory && ec != std::errc::not_a_directory)
    io_failure("cannot inspect output directory", dir, ec);
  const bool exists = !ec && fs::exists(st);
  if (exists && !fs::is_directory(st))
    throw OutputError("output directory '" + dir.string() + "' exists and is not a directory");

  auto state = std::make_shared<State>();
  state->dir = dir;
  if (!exists) {
    fs::create_directories(dir, ec);
    if (ec) io_failure("cannot create output directory", dir, ec);
    state->lock = FolderLock::acquire(dir);
  } else {
    state->lock = FolderLock::acquire(dir);
    const bool marked = fs::exists(dir / kMarkerName, ec);
    bool empty = true;
    for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
      empty = false;
      break;
    }
    if (ec) io_failure("cannot read output directory", dir, ec);
    if (!empty && !marked && !force)
      throw OutputError("output directory '" + dir.string() +
                        "' is not empty and was not made by viabot (it has no " + std::string(kMarkerName) +
                        " marker); choose a new or empty directory, or use --force to write into it anyway");
    // Rule 2: the old summary goes first, so the folder stops looking
    // complete before anything in it changes.
    // The other files of a run are deleted only in viabot's own folder: with
    // --force in a foreign one, files this run does not rewrite are kept.
    remove_if_present(dir / "summary.json");
    if (marked)
      for (auto name : kRunFiles) remove_if_present(dir / std::string(name));
    std::vector<fs::path> temporaries;
    for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec))
      if (AtomicFile::is_temporary_name(it->path().filename().string())) temporaries.push_back(it->path());
    if (ec) io_failure("cannot read output directory", dir, ec);
    for (const auto& p : temporaries) remove_if_present(p);
  }
  OutputDirectory out(std::move(state));
  AtomicFile marker(dir, kMarkerName, nullptr);
  marker.write("This directory holds the output of a viabot run; viabot may overwrite it.\n");
  marker.commit();
  return out;
}

OutputDirectory OutputDirectory::reopen(const fs::path& dir, bool force) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) throw OutputError("output directory '" + dir.string() + "' does not exist");
  if (!force && !fs::exists(dir / kMarkerName, ec))
    throw OutputError("directory '" + dir.string() + "' was not made by viabot (it has no " +
                      std::string(kMarkerName) + " marker); use --force to write into it anyway");
  auto state = std::make_shared<State>();
  state->dir = dir;
  state->lock = FolderLock::acquire(dir);
  return OutputDirectory(std::move(state));
}

std::unique_ptr<AtomicFile> OutputDirectory::open_file(std::string_view name) {
  check_output_file_name(name);
  return std::make_unique<AtomicFile>(state_->dir, name, state_->open);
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
  write_file("summary.json", j.dump(2) + "\n");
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
