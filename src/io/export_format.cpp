#include "viabot/io/export_format.hpp"

#include <algorithm>

#include "viabot/io/export_json.hpp"
#include "viabot/io/export_mat.hpp"

namespace viabot {
namespace {

constexpr ExportFormat kAll[] = {ExportFormat::kMat, ExportFormat::kJson};

std::string_view trim(std::string_view s) {
  const auto first = s.find_first_not_of(" \t");
  if (first == std::string_view::npos) return {};
  return s.substr(first, s.find_last_not_of(" \t") - first + 1);
}

}  // namespace

const char* to_string(ExportFormat format) { return format == ExportFormat::kMat ? "mat" : "json"; }

const char* export_file_name(ExportFormat format) {
  return format == ExportFormat::kMat ? "trajectory.mat" : "trajectory.json";
}

std::vector<ExportFormat> parse_export_formats(std::span<const std::string> items) {
  bool wanted[std::size(kAll)] = {};
  for (const std::string& item : items) {
    std::string_view rest = item;
    while (true) {
      const auto comma = rest.find(',');
      const std::string_view name = trim(rest.substr(0, comma));
      const auto* found =
          std::find_if(std::begin(kAll), std::end(kAll), [&](ExportFormat f) { return name == to_string(f); });
      if (found == std::end(kAll))
        throw OutputError("--format '" + item + "': " +
                          (name.empty() ? std::string("empty format name") : "unknown format '" + std::string(name) + "'") +
                          "; allowed: mat, json (several as a comma list or repeated --format; CSV is always written)");
      wanted[found - std::begin(kAll)] = true;
      if (comma == std::string_view::npos) break;
      rest.remove_prefix(comma + 1);
    }
  }
  std::vector<ExportFormat> formats;
  for (std::size_t i = 0; i < std::size(kAll); ++i)
    if (wanted[i]) formats.push_back(kAll[i]);
  return formats;
}

void write_exports(OutputDirectory& dir, const RunOutput& run, std::span<const ExportFormat> formats) {
  for (ExportFormat f : formats) {
    if (f == ExportFormat::kMat)
      write_trace_mat(dir, run);
    else
      write_trace_json(dir, run);
  }
}

}  // namespace viabot
