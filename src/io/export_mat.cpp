#include "viabot/io/export_mat.hpp"

#include <matio.h>

#include <array>
#include <memory>
#include <string>
#include <vector>

#include "export_columns.hpp"
#include "output_format.hpp"
#include "viabot/core/error.hpp"

namespace viabot {
namespace {

// Ownership of libmatio's objects. A variable set into a struct or a cell
// belongs to its parent from then on (Mat_VarSetStructFieldByName,
// Mat_VarSetCell), so only the top-level variables are freed here.
struct VarFree {
  void operator()(matvar_t* v) const { Mat_VarFree(v); }
};
using Var = std::unique_ptr<matvar_t, VarFree>;

[[noreturn]] void mat_failure(const std::string& what) {
  throw IoFailure("trajectory.mat: " + what);
}

matvar_t* checked(matvar_t* v, const char* what) {
  if (v == nullptr) mat_failure(std::string("libmatio could not create ") + what);
  return v;
}

// Every Mat_VarCreate below copies its data (no MAT_F_DONT_COPY_DATA).
matvar_t* column(const std::vector<double>& values) {
  std::size_t dims[2] = {values.size(), 1};
  return checked(Mat_VarCreate(nullptr, MAT_C_DOUBLE, MAT_T_DOUBLE, 2, dims, const_cast<double*>(values.data()), 0),
                 "a column");
}

matvar_t* matrix(std::size_t rows, std::size_t cols, const std::vector<double>& column_major) {
  std::size_t dims[2] = {rows, cols};
  return checked(
      Mat_VarCreate(nullptr, MAT_C_DOUBLE, MAT_T_DOUBLE, 2, dims, const_cast<double*>(column_major.data()), 0),
      "a matrix");
}

matvar_t* scalar(double value) { return matrix(1, 1, {value}); }

matvar_t* logical(bool value) {
  std::uint8_t byte = value ? 1 : 0;
  std::size_t dims[2] = {1, 1};
  return checked(Mat_VarCreate(nullptr, MAT_C_UINT8, MAT_T_UINT8, 2, dims, &byte, MAT_F_LOGICAL), "a logical");
}

// UTF-8 to UTF-16, MATLAB's char encoding. A byte that does not start a
// valid sequence (viabot's names come from YAML, which is UTF-8, so this is
// not expected) becomes U+FFFD.
std::vector<std::uint16_t> utf16(const std::string& s) {
  std::vector<std::uint16_t> out;
  out.reserve(s.size());
  const auto byte = [&](std::size_t i) { return static_cast<std::uint8_t>(s[i]); };
  for (std::size_t i = 0; i < s.size();) {
    const std::uint8_t b = byte(i);
    const int len = b < 0x80 ? 1 : (b >> 5) == 0x6 ? 2 : (b >> 4) == 0xE ? 3 : (b >> 3) == 0x1E ? 4 : 0;
    std::uint32_t cp = len == 1 ? b : len == 2 ? (b & 0x1Fu) : len == 3 ? (b & 0x0Fu) : (b & 0x07u);
    bool ok = len > 0 && i + static_cast<std::size_t>(len) <= s.size();
    for (int k = 1; ok && k < len; ++k) {
      const std::uint8_t c = byte(i + static_cast<std::size_t>(k));
      ok = (c >> 6) == 0x2;
      cp = (cp << 6) | (c & 0x3Fu);
    }
    constexpr std::uint32_t kMin[] = {0, 0, 0x80, 0x800, 0x10000};
    ok = ok && cp >= kMin[len] && cp <= 0x10FFFF && (cp < 0xD800 || cp > 0xDFFF);
    if (!ok) {
      out.push_back(0xFFFD);
      ++i;
      continue;
    }
    if (cp >= 0x10000) {
      cp -= 0x10000;
      out.push_back(static_cast<std::uint16_t>(0xD800 + (cp >> 10)));
      out.push_back(static_cast<std::uint16_t>(0xDC00 + (cp & 0x3FF)));
    } else {
      out.push_back(static_cast<std::uint16_t>(cp));
    }
    i += static_cast<std::size_t>(len);
  }
  return out;
}

// A char row, UTF-16 as MATLAB writes it; the empty text is 0×0, as ''.
matvar_t* text(const std::string& s) {
  std::vector<std::uint16_t> units = utf16(s);
  std::size_t dims[2] = {units.empty() ? 0u : 1u, units.size()};
  return checked(Mat_VarCreate(nullptr, MAT_C_CHAR, MAT_T_UINT16, 2, dims, units.data(), 0), "a text");
}

template <class Strings>
matvar_t* text_cell(const Strings& items) {
  std::size_t dims[2] = {items.size(), 1};
  matvar_t* cell = checked(Mat_VarCreate(nullptr, MAT_C_CELL, MAT_T_CELL, 2, dims, nullptr, 0), "a cell");
  int i = 0;
  for (const auto& s : items) Mat_VarSetCell(cell, i++, text(s));
  return cell;
}

Var structure(const char* name, std::size_t n, std::vector<const char*> fields) {
  std::size_t dims[2] = {1, n};
  fields.push_back(nullptr);
  return Var(checked(Mat_VarCreateStruct2(name, 2, dims, fields.data()), name));
}

void set(matvar_t* s, const char* field, std::size_t index, matvar_t* value) {
  // The returned previous value is null for a fresh struct; a non-null one
  // would be ours to free.
  if (matvar_t* old = Mat_VarSetStructFieldByName(s, field, index, value)) Mat_VarFree(old);
}

Var robots_variable(const std::vector<export_detail::RobotColumns>& robots) {
  Var var = structure("robots", robots.size(),
                      {"name", "t", "x", "y", "theta", "v", "w", "mode", "behavior", "behavior_names"});
  for (std::size_t k = 0; k < robots.size(); ++k) {
    const auto& c = robots[k];
    matvar_t* s = var.get();
    set(s, "name", k, text(c.name));
    set(s, "t", k, column(c.t));
    set(s, "x", k, column(c.x));
    set(s, "y", k, column(c.y));
    set(s, "theta", k, column(c.theta));
    set(s, "v", k, column(c.v));
    set(s, "w", k, column(c.w));
    std::vector<double> numbers(c.mode.size());
    for (std::size_t i = 0; i < numbers.size(); ++i)
      numbers[i] = c.mode[i] == TrajectoryRow::Mode::kViable ? 0.0 : 1.0;
    set(s, "mode", k, column(numbers));
    numbers.resize(c.behavior.size());
    for (std::size_t i = 0; i < numbers.size(); ++i) numbers[i] = static_cast<double>(c.behavior[i] + 1);
    set(s, "behavior", k, column(numbers));
    set(s, "behavior_names", k, text_cell(c.behavior_names));
  }
  return var;
}

Var events_variable(const std::vector<EventRow>& events) {
  Var var = structure("events", 1, {"t", "robot", "kind", "detail"});
  std::vector<double> t;
  std::vector<std::string> robot, kind, detail;
  for (const auto& e : events) {
    t.push_back(e.t);
    robot.push_back(e.robot);
    kind.push_back(e.kind);
    detail.push_back(e.detail);
  }
  set(var.get(), "t", 0, column(t));
  set(var.get(), "robot", 0, text_cell(robot));
  set(var.get(), "kind", 0, text_cell(kind));
  set(var.get(), "detail", 0, text_cell(detail));
  return var;
}

Var sets_variable(const std::vector<SetSnapshot>& sets) {
  Var var = structure("sets", sets.size(), {"robot", "behavior", "role", "t", "vertices", "unbounded", "clip"});
  for (std::size_t k = 0; k < sets.size(); ++k) {
    const SetSnapshot& s = sets[k];
    output_format::check_finite(s, "trajectory.mat: set " + std::to_string(k));
    const std::size_t n = s.vertices.size();
    std::vector<double> vertices(2 * n);
    for (std::size_t i = 0; i < n; ++i) {
      vertices[i] = s.vertices[i].x();
      vertices[n + i] = s.vertices[i].y();
    }
    matvar_t* v = var.get();
    set(v, "robot", k, text(s.robot));
    set(v, "behavior", k, text(s.behavior));
    set(v, "role", k, text(to_string(s.role)));
    set(v, "t", k, scalar(s.t));
    set(v, "vertices", k, matrix(n, 2, vertices));
    set(v, "unbounded", k, logical(s.unbounded));
    set(v, "clip", k, matrix(1, 4, {s.clip.x_min, s.clip.y_min, s.clip.x_max, s.clip.y_max}));
  }
  return var;
}

Var info_variable() {
  Var var = structure("viabot", 1, {"format", "version", "mode_names"});
  set(var.get(), "format", 0, text("viabot-trace"));
  set(var.get(), "version", 0, scalar(1.0));
  set(var.get(), "mode_names", 0, text_cell(std::array<std::string, 2>{"viable", "not_viable"}));
  return var;
}

struct MatClose {
  void operator()(mat_t* m) const { Mat_Close(m); }
};

}  // namespace

void write_trace_mat(OutputDirectory& dir, const RunOutput& run) {
  // Everything is built (and checked) before the file exists.
  std::vector<Var> vars;
  vars.push_back(info_variable());
  vars.push_back(robots_variable(export_detail::robot_columns(run.trajectory, "trajectory.mat")));
  export_detail::check_events_finite(run.events, "trajectory.mat");
  vars.push_back(events_variable(run.events));
  vars.push_back(sets_variable(run.sets));

  PathFileWriter file = dir.open_by_path(kTraceMatName);
  const std::string path = file.temporary_path().string();
  {
    std::unique_ptr<mat_t, MatClose> mat(
        Mat_CreateVer(path.c_str(), "MATLAB 5.0 MAT-file, written by viabot", MAT_FT_MAT5));
    if (!mat) mat_failure("libmatio could not create '" + path + "'");
    for (const Var& v : vars) {
      if (Mat_VarWrite(mat.get(), v.get(), MAT_COMPRESSION_ZLIB) != 0)
        mat_failure(std::string("libmatio could not write the variable '") + v->name + "' into '" + path +
                    "' (a full disk, or more than the 2^31 bytes a level-5 variable may hold)");
    }
    if (Mat_Close(mat.release()) != 0) mat_failure("libmatio could not close '" + path + "'");
  }
  file.commit();
}

}  // namespace viabot
