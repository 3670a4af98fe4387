#include "folder_marker.hpp"

#include <sys/stat.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string_view>

#include "atomic_file.hpp"

namespace viabot {
namespace fs = std::filesystem;

namespace {

constexpr std::string_view kFormat = "viabot-folder";

// What an older viabot wrote into a folder of each kind (and deleted again
// when it started over there).
constexpr std::string_view kLegacyRunFiles[] = {"trajectory.csv", "events.csv",      "sets.json",
                                                "plot.png",       "plot.svg",        "trajectory.mat",
                                                "trajectory.json", "replay.html",    "summary.json"};
constexpr std::string_view kLegacySweepFiles[] = {"runs.log", "runs.csv", "sweep.yaml", "scenario.yaml",
                                                  "summary.json"};

bool is_legacy_sweep_plot(std::string_view name) { return name.starts_with("hist_") && name.ends_with(".png"); }

// The first bytes of a sweep's runs.log: its header is a JSON object whose
// first key (nlohmann_json sorts them) is the log's format.
constexpr std::string_view kSweepLogStart = "{\"format\":\"viabot-sweep-log\"";

std::string read_text(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw IoFailure("cannot read the folder marker '" + path.string() + "': " + std::strerror(errno));
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

bool starts_with_file(const fs::path& path, std::string_view start) {
  std::ifstream in(path, std::ios::binary);
  std::string head(start.size(), '\0');
  return in && in.read(head.data(), static_cast<std::streamsize>(head.size())) && head == start;
}

// st_mtim of `path` itself (not of a link's target); false if it is gone.
bool modification_time(const fs::path& path, timespec& when) {
  struct stat st {};
  if (::lstat(path.c_str(), &st) != 0) return false;
  when = st.st_mtim;
  return true;
}

bool no_older(const timespec& a, const timespec& b) {
  return a.tv_sec != b.tv_sec ? a.tv_sec > b.tv_sec : a.tv_nsec >= b.tv_nsec;
}

// The files an older viabot's marker stands for (see the header).
FolderMarker legacy_marker(const fs::path& dir) {
  FolderMarker marker;
  marker.legacy = true;
  std::error_code ec;
  const bool sweep = fs::exists(fs::symlink_status(dir / "runs.log", ec));
  marker.kind = to_string(sweep ? OutputKind::kSweep : OutputKind::kRun);
  timespec marked_at{};
  if (!modification_time(dir / std::string(OutputDirectory::kMarkerName), marked_at)) return marker;
  const auto consider = [&](const std::string& name) {
    timespec written_at{};
    if (!modification_time(dir / name, written_at)) return;
    if (no_older(written_at, marked_at) || (name == "runs.log" && starts_with_file(dir / name, kSweepLogStart)))
      marker.files.insert(name);
  };
  if (sweep) {
    for (auto name : kLegacySweepFiles) consider(std::string(name));
    for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
      const std::string name = it->path().filename().string();
      if (is_legacy_sweep_plot(name)) consider(name);
    }
  } else {
    for (auto name : kLegacyRunFiles) consider(std::string(name));
  }
  return marker;
}

}  // namespace

const char* to_string(OutputKind kind) { return kind == OutputKind::kRun ? "run" : "sweep"; }

std::optional<FolderMarker> read_folder_marker(const fs::path& dir) {
  const fs::path path = dir / std::string(OutputDirectory::kMarkerName);
  std::error_code ec;
  if (!fs::exists(fs::symlink_status(path, ec))) return std::nullopt;
  const std::string text = read_text(path);
  const nlohmann::json j = nlohmann::json::parse(text, nullptr, /*allow_exceptions=*/false);
  const bool current = j.is_object() && j.value("format", std::string()) == kFormat && j.contains("kind") &&
                       j["kind"].is_string() && j.contains("files") && j["files"].is_array();
  if (!current) return legacy_marker(dir);
  FolderMarker marker;
  marker.kind = j["kind"].get<std::string>();
  for (const auto& name : j["files"]) {
    // A name that is no single file name in the folder is not one viabot
    // wrote (check_output_file_name() refused it): it is ignored, never
    // deleted.
    if (!name.is_string()) continue;
    const std::string n = name.get<std::string>();
    try {
      check_output_file_name(n);
    } catch (const OutputError&) {
      continue;
    }
    marker.files.insert(n);
  }
  return marker;
}

void write_folder_marker(const fs::path& dir, const FolderMarker& marker) {
  nlohmann::json j;
  j["about"] = std::string("This folder holds the output of a viabot ") + marker.kind +
               ". viabot replaces or deletes the files listed here, and no others.";
  j["files"] = marker.files;
  j["format"] = kFormat;
  j["kind"] = marker.kind;
  AtomicFile file(dir, OutputDirectory::kMarkerName, nullptr);
  file.write(j.dump(2) + "\n");
  file.commit();
}

}  // namespace viabot
