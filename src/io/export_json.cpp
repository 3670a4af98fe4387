#include "viabot/io/export_json.hpp"

#include <algorithm>
#include <charconv>
#include <nlohmann/json.hpp>

#include "export_columns.hpp"
#include "output_format.hpp"
#include "viabot/core/error.hpp"

namespace viabot {
namespace {

// The document is assembled as text rather than as a nlohmann::json tree: a
// tree costs about ten times the text's size, and a trace can be large.
void append_number(std::string& out, double value) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, value);  // shortest round-trip form
  VIABOT_ASSERT(r.ec == std::errc(), "to_chars failed for a finite double");
  out.append(buf, r.ptr);
  // "-0" and "1" would read back as integers (nlohmann::json, Python's json):
  // -0.0 would lose its sign, and a column of whole numbers would become an
  // integer array. A ".0" keeps every number a double.
  if (std::find_if(buf, r.ptr, [](char c) { return c == '.' || c == 'e'; }) == r.ptr) out += ".0";
}

void append_string(std::string& out, const std::string& text) { out += nlohmann::json(text).dump(); }

void append_numbers(std::string& out, const char* key, const std::vector<double>& values) {
  out += ",\n   \"";
  out += key;
  out += "\": [";
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (i > 0) out += ',';
    append_number(out, values[i]);
  }
  out += ']';
}

}  // namespace

std::string trace_json(const RunOutput& run) {
  constexpr const char* kFile = "trajectory.json";
  const auto robots = export_detail::robot_columns(run.trajectory, kFile);
  export_detail::check_events_finite(run.events, kFile);
  for (std::size_t i = 0; i < run.sets.size(); ++i)
    output_format::check_finite(run.sets[i], std::string(kFile) + ": set " + std::to_string(i));
  output_format::check_finite(run.scene, std::string(kFile) + ": scene");

  std::string out;
  out.reserve(run.trajectory.size() * 96 + run.events.size() * 64 + 256);
  out += "{\"format\": \"viabot-trace\", \"version\": 1,\n\"robots\": [";
  for (std::size_t k = 0; k < robots.size(); ++k) {
    const auto& c = robots[k];
    out += k == 0 ? "\n  {\"name\": " : ",\n  {\"name\": ";
    append_string(out, c.name);
    out += ", \"samples\": " + std::to_string(c.t.size());
    append_numbers(out, "t", c.t);
    append_numbers(out, "x", c.x);
    append_numbers(out, "y", c.y);
    append_numbers(out, "theta", c.theta);
    append_numbers(out, "v", c.v);
    append_numbers(out, "w", c.w);
    out += ",\n   \"mode\": [";
    for (std::size_t i = 0; i < c.mode.size(); ++i) {
      if (i > 0) out += ',';
      out += '"';
      out += to_string(c.mode[i]);
      out += '"';
    }
    out += "],\n   \"behavior\": [";
    std::vector<std::string> quoted;
    for (const auto& name : c.behavior_names) quoted.push_back(nlohmann::json(name).dump());
    for (std::size_t i = 0; i < c.behavior.size(); ++i) {
      if (i > 0) out += ',';
      out += quoted[static_cast<std::size_t>(c.behavior[i])];
    }
    out += "]}";
  }
  out += "\n],\n\"events\": [";
  for (std::size_t i = 0; i < run.events.size(); ++i) {
    const EventRow& e = run.events[i];
    out += i == 0 ? "\n  {\"t\": " : ",\n  {\"t\": ";
    append_number(out, e.t);
    out += ", \"robot\": ";
    append_string(out, e.robot);
    out += ", \"kind\": ";
    append_string(out, e.kind);
    out += ", \"detail\": ";
    append_string(out, e.detail);
    out += '}';
  }
  out += "\n],\n\"sets\": [";
  for (std::size_t i = 0; i < run.sets.size(); ++i) {
    out += i == 0 ? "\n  " : ",\n  ";
    out += output_format::to_json(run.sets[i]).dump();
  }
  out += "\n],\n\"scene\": ";
  out += output_format::to_json(run.scene).dump();
  out += "}\n";
  return out;
}

void write_trace_json(OutputDirectory& dir, const RunOutput& run) { dir.write_file(kTraceJsonName, trace_json(run)); }

}  // namespace viabot
