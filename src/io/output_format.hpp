#pragma once
// Shared text encoding of the output files (private to the io layer):
// locale-independent numbers, RFC 4180 fields, JSON forms of the records.
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>
#include <vector>

#include "viabot/io/records.hpp"

namespace viabot::output_format {

/// Appends `value` as %.17g would print it in the "C" locale. Precondition:
/// finite (checked by the callers, who know the field's name).
void append_double(std::string& out, double value);
/// Appends a text field, quoted per RFC 4180 when it holds , " CR or LF.
void append_field(std::string& out, std::string_view field);

/// One CSV record and the line it started on (1-based).
struct CsvRecord {
  std::vector<std::string> fields;
  int line = 0;
};
/// Splits RFC 4180 text into records; blank trailing line ignored. Throws
/// OutputError "FILE:LINE: ..." on an unterminated quote or a stray quote.
std::vector<CsvRecord> parse_csv(std::string_view text, const std::string& file);
/// Parses a finite double; throws OutputError "FILE:LINE: field 'NAME' ...".
double parse_double(const std::string& text, const std::string& file, int line, std::string_view name);

/// Reads a whole file; throws OutputError if it cannot be opened.
std::string read_file(const std::string& file);

nlohmann::json to_json(const SetSnapshot& s);
/// Appends to_json(s).dump(), to the byte, without building the tree: a
/// fleet's run writes a set per robot at most supervisor instants, and the
/// tree cost five times the text. Numbers go through the library's own
/// formatter, the one dump() calls, and strings through dump() unless they
/// are plain printable ASCII. Precondition: is_finite(s).
void append_json(std::string& out, const SetSnapshot& s);
nlohmann::json to_json(const SceneOverlay& scene);
/// `where` prefixes messages (e.g. "sets.json: set 3").
SetSnapshot set_from_json(const nlohmann::json& j, const std::string& where);
SceneOverlay scene_from_json(const nlohmann::json& j, const std::string& where);

/// Throws NonFiniteValueError naming `what` if any number in `snapshot` /
/// `scene` / `j` is NaN or infinite.
void check_finite(const SetSnapshot& snapshot, const std::string& what);
/// Whether every number in `snapshot` is finite: check_finite() without a
/// message, so that a writer builds the message only when it is needed.
bool is_finite(const SetSnapshot& snapshot);
void check_finite(const SceneOverlay& scene, const std::string& what);
void check_finite(const nlohmann::json& j, const std::string& what);

}  // namespace viabot::output_format
