#pragma once
// Extra formats of a run's output folder, beside the fixed CSV/JSON files of
// output_writer.hpp (which are always written: they are the interface other
// programs rely on). `viabot run … --format mat,json` asks for them.
//
//   mat    trajectory.mat   MATLAB/Octave level-5 MAT file (export_mat.hpp)
//   json   trajectory.json  the whole trace as one JSON document (export_json.hpp)
//
// Both are made from the records read back from trajectory.csv, events.csv
// and sets.json, so every number in them is bit for bit the number in those
// files; both are written atomically (rule 3 of output_writer.hpp), before
// summary.json.
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "viabot/io/output_reader.hpp"
#include "viabot/io/output_writer.hpp"

namespace viabot {

enum class ExportFormat { kMat, kJson };

/// "mat" or "json".
const char* to_string(ExportFormat format);
/// The file a format writes: "trajectory.mat" or "trajectory.json".
const char* export_file_name(ExportFormat format);

/// Parses the values of `--format`: each item is a name or a comma-separated
/// list of names ("mat", "json"; lower case; blanks around a name ignored).
/// Repeats collapse; the result is in the order of ExportFormat. Throws
/// OutputError (exit status 2) for an unknown or empty name, naming it and the
/// allowed ones.
std::vector<ExportFormat> parse_export_formats(std::span<const std::string> items);

/// Writes each of `formats` for `run` into `dir`. Call before
/// OutputDirectory::write_summary().
void write_exports(OutputDirectory& dir, const RunOutput& run, std::span<const ExportFormat> formats);

}  // namespace viabot
