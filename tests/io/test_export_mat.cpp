#include "viabot/io/export_mat.hpp"

#include <gtest/gtest.h>
#include <matio.h>

#include <algorithm>
#include <map>
#include <memory>

#include "test_export_support.hpp"

namespace viabot {
namespace {

namespace fs = std::filesystem;
using testing::same_bits;

class ExportMat : public testing::ScratchDir {};

// Reading with libmatio, as a MATLAB user's `load` would.
struct MatFile {
  explicit MatFile(const fs::path& p) : mat(Mat_Open(p.c_str(), MAT_ACC_RDONLY)) {}
  ~MatFile() {
    for (matvar_t* v : vars) Mat_VarFree(v);
    if (mat) Mat_Close(mat);
  }
  matvar_t* read(const char* name) {
    matvar_t* v = Mat_VarRead(mat, name);
    if (v) vars.push_back(v);
    return v;
  }
  mat_t* mat;
  std::vector<matvar_t*> vars;
};

matvar_t* field(matvar_t* s, const char* name, std::size_t index) {
  matvar_t* f = Mat_VarGetStructFieldByName(s, name, index);
  EXPECT_NE(f, nullptr) << "no field " << name << " at " << index;
  return f;
}

// The UTF-16 char row back to UTF-8 (the test's names are in the BMP).
std::string text(matvar_t* v) {
  EXPECT_EQ(v->class_type, MAT_C_CHAR);
  EXPECT_EQ(v->data_type, MAT_T_UINT16);
  const std::size_t n = v->dims[0] * v->dims[1];
  std::string out;
  const auto* units = static_cast<const std::uint16_t*>(v->data);
  for (std::size_t i = 0; i < n; ++i) {
    const std::uint32_t c = units[i];
    if (c < 0x80) {
      out += static_cast<char>(c);
    } else if (c < 0x800) {
      out += static_cast<char>(0xC0 | (c >> 6));
      out += static_cast<char>(0x80 | (c & 0x3F));
    } else {
      out += static_cast<char>(0xE0 | (c >> 12));
      out += static_cast<char>(0x80 | ((c >> 6) & 0x3F));
      out += static_cast<char>(0x80 | (c & 0x3F));
    }
  }
  return out;
}

std::vector<double> doubles(matvar_t* v) {
  EXPECT_EQ(v->class_type, MAT_C_DOUBLE);
  EXPECT_EQ(v->rank, 2);
  const std::size_t n = v->dims[0] * v->dims[1];
  const auto* d = static_cast<const double*>(v->data);
  return n == 0 ? std::vector<double>{} : std::vector<double>(d, d + n);
}

std::vector<std::string> texts(matvar_t* cell) {
  EXPECT_EQ(cell->class_type, MAT_C_CELL);
  std::vector<std::string> out;
  const std::size_t n = cell->dims[0] * cell->dims[1];
  for (std::size_t i = 0; i < n; ++i) out.push_back(text(Mat_VarGetCell(cell, static_cast<int>(i))));
  return out;
}

// `robots` holds every row of `rows` regrouped per robot, bit for bit.
void expect_trajectory_equal(MatFile& mat, const std::vector<TrajectoryRow>& rows) {
  matvar_t* robots = mat.read("robots");
  ASSERT_NE(robots, nullptr);
  ASSERT_EQ(robots->class_type, MAT_C_STRUCT);
  std::vector<std::string> order;
  for (const auto& r : rows)
    if (std::find(order.begin(), order.end(), r.robot) == order.end()) order.push_back(r.robot);
  ASSERT_EQ(robots->dims[0] * robots->dims[1], order.size());
  for (std::size_t k = 0; k < order.size(); ++k) {
    SCOPED_TRACE("robot " + order[k]);
    EXPECT_EQ(text(field(robots, "name", k)), order[k]);
    const auto t = doubles(field(robots, "t", k)), x = doubles(field(robots, "x", k)),
               y = doubles(field(robots, "y", k)), theta = doubles(field(robots, "theta", k)),
               v = doubles(field(robots, "v", k)), w = doubles(field(robots, "w", k)),
               mode = doubles(field(robots, "mode", k)), behavior = doubles(field(robots, "behavior", k));
    const auto names = texts(field(robots, "behavior_names", k));
    EXPECT_EQ(field(robots, "t", k)->dims[1], 1u) << "a column vector";
    std::size_t j = 0;
    for (std::size_t i = 0; i < rows.size(); ++i) {
      const TrajectoryRow& r = rows[i];
      if (r.robot != order[k]) continue;
      SCOPED_TRACE("csv row " + std::to_string(i));
      ASSERT_LT(j, t.size());
      EXPECT_TRUE(same_bits(t[j], r.t));
      EXPECT_TRUE(same_bits(x[j], r.x));
      EXPECT_TRUE(same_bits(y[j], r.y));
      EXPECT_TRUE(same_bits(theta[j], r.theta));
      EXPECT_TRUE(same_bits(v[j], r.v));
      EXPECT_TRUE(same_bits(w[j], r.w));
      EXPECT_EQ(mode[j], r.mode == TrajectoryRow::Mode::kViable ? 0.0 : 1.0);
      const auto b = static_cast<std::size_t>(behavior[j]);
      ASSERT_TRUE(b >= 1 && b <= names.size());
      EXPECT_EQ(names[b - 1], r.behavior);
      ++j;
    }
    for (const auto* c : {&t, &x, &y, &theta, &v, &w, &mode, &behavior}) EXPECT_EQ(c->size(), j);
  }
}

void expect_events_and_sets_equal(MatFile& mat, const RunOutput& run) {
  matvar_t* events = mat.read("events");
  ASSERT_NE(events, nullptr);
  const auto t = doubles(field(events, "t", 0));
  const auto robot = texts(field(events, "robot", 0)), kind = texts(field(events, "kind", 0)),
             detail = texts(field(events, "detail", 0));
  ASSERT_EQ(t.size(), run.events.size());
  ASSERT_EQ(detail.size(), run.events.size());
  for (std::size_t i = 0; i < t.size(); ++i) {
    SCOPED_TRACE("event " + std::to_string(i));
    EXPECT_TRUE(same_bits(t[i], run.events[i].t));
    EXPECT_EQ(robot[i], run.events[i].robot);
    EXPECT_EQ(kind[i], run.events[i].kind);
    EXPECT_EQ(detail[i], run.events[i].detail);
  }
  matvar_t* sets = mat.read("sets");
  ASSERT_NE(sets, nullptr);
  ASSERT_EQ(sets->dims[0] * sets->dims[1], run.sets.size());
  for (std::size_t k = 0; k < run.sets.size(); ++k) {
    SCOPED_TRACE("set " + std::to_string(k));
    const SetSnapshot& s = run.sets[k];
    EXPECT_EQ(text(field(sets, "robot", k)), s.robot);
    EXPECT_EQ(text(field(sets, "behavior", k)), s.behavior);
    EXPECT_EQ(text(field(sets, "role", k)), to_string(s.role));
    const auto st = doubles(field(sets, "t", k));
    ASSERT_EQ(st.size(), 1u);
    EXPECT_TRUE(same_bits(st[0], s.t));
    matvar_t* vertices = field(sets, "vertices", k);
    ASSERT_EQ(vertices->dims[0], s.vertices.size());
    ASSERT_EQ(vertices->dims[1], 2u);
    const auto v = doubles(vertices);
    for (std::size_t i = 0; i < s.vertices.size(); ++i) {
      EXPECT_TRUE(same_bits(v[i], s.vertices[i].x()));
      EXPECT_TRUE(same_bits(v[s.vertices.size() + i], s.vertices[i].y()));
    }
    matvar_t* unbounded = field(sets, "unbounded", k);
    EXPECT_TRUE(unbounded->isLogical);
    EXPECT_EQ(*static_cast<const std::uint8_t*>(unbounded->data), s.unbounded ? 1 : 0);
    EXPECT_EQ(doubles(field(sets, "clip", k)),
              (std::vector<double>{s.clip.x_min, s.clip.y_min, s.clip.x_max, s.clip.y_max}));
  }
}

TEST_F(ExportMat, AwkwardRecordsRoundTripBitForBit) {
  const RunOutput run = testing::awkward_run();
  OutputDirectory dir = OutputDirectory::create(root_ / "out");
  write_trace_mat(dir, run);
  EXPECT_EQ(dir.open_files(), 0);
  EXPECT_EQ(listing(root_ / "out"), (std::vector<std::string>{".viabot-run", "trajectory.mat"}));
  MatFile mat(root_ / "out" / "trajectory.mat");
  ASSERT_NE(mat.mat, nullptr);
  EXPECT_EQ(Mat_GetVersion(mat.mat), MAT_FT_MAT5);
  expect_trajectory_equal(mat, run.trajectory);
  expect_events_and_sets_equal(mat, run);
  // The robot whose behavior changed names both, in order of first use.
  matvar_t* robots = mat.read("robots");
  EXPECT_EQ(texts(field(robots, "behavior_names", 1)), (std::vector<std::string>{"follow", ""}));
  matvar_t* info = mat.read("viabot");
  ASSERT_NE(info, nullptr);
  EXPECT_EQ(text(field(info, "format", 0)), "viabot-trace");
  EXPECT_EQ(texts(field(info, "mode_names", 0)), (std::vector<std::string>{"viable", "not_viable"}));
}

TEST_F(ExportMat, AnEmptyRunHasEmptyVariables) {
  OutputDirectory dir = OutputDirectory::create(root_ / "out");
  write_trace_mat(dir, RunOutput{});
  MatFile mat(root_ / "out" / "trajectory.mat");
  ASSERT_NE(mat.mat, nullptr);
  matvar_t* robots = mat.read("robots");
  ASSERT_NE(robots, nullptr);
  EXPECT_EQ(robots->dims[0] * robots->dims[1], 0u);
  matvar_t* events = mat.read("events");
  ASSERT_NE(events, nullptr);
  EXPECT_TRUE(doubles(field(events, "t", 0)).empty());
}

TEST_F(ExportMat, RefusesNonFiniteNumbersAndLeavesNoFile) {
  RunOutput run;
  run.trajectory.push_back(testing::row(0.0, "r", 0.0, 0.0, -std::numeric_limits<double>::infinity()));
  OutputDirectory dir = OutputDirectory::create(root_ / "out");
  try {
    write_trace_mat(dir, run);
    FAIL() << "no exception";
  } catch (const NonFiniteValueError& e) {
    EXPECT_STREQ(e.what(),
                 "trajectory.mat: trajectory row 1: field 'theta' is infinite; output files hold finite numbers only");
  }
  EXPECT_EQ(listing(root_ / "out"), (std::vector<std::string>{".viabot-run"}));
}

// A killed or failing export leaves no partial trajectory.mat: the library
// writes under the hidden temporary, and an uncommitted PathFileWriter
// deletes it.
TEST_F(ExportMat, PathFileWriterIsAtomic) {
  OutputDirectory dir = OutputDirectory::create(root_ / "out");
  {
    PathFileWriter w = dir.open_by_path("trajectory.mat");
    EXPECT_EQ(dir.open_files(), 1);
    EXPECT_TRUE(fs::exists(w.temporary_path()));
    EXPECT_EQ(w.temporary_path().parent_path(), root_ / "out");
    spit(w.temporary_path(), "partial");
    EXPECT_FALSE(fs::exists(root_ / "out" / "trajectory.mat"));
  }
  EXPECT_EQ(dir.open_files(), 0);
  EXPECT_EQ(listing(root_ / "out"), (std::vector<std::string>{".viabot-run"}));
  PathFileWriter w = dir.open_by_path("x.bin");
  spit(w.temporary_path(), "complete");
  w.commit();
  EXPECT_EQ(slurp(root_ / "out" / "x.bin"), "complete");
  EXPECT_THROW((void)dir.open_by_path("../x.bin"), OutputError);
}

// End to end: run_scenario with formats {"mat", "json"}; the MAT file equals
// the CSV files of the same run bit for bit, and both exports come before
// summary.json (a rerun deletes them first).
TEST_F(ExportMat, ARunsMatFileEqualsItsCsvExactly) {
  testing::run_export_scenario(root_ / "run", {"mat,json"});
  const RunOutput csv = read_output_directory(root_ / "run");
  ASSERT_TRUE(csv.summary.has_value());
  ASSERT_GT(csv.trajectory.size(), 100u);
  MatFile mat(root_ / "run" / "trajectory.mat");
  ASSERT_NE(mat.mat, nullptr);
  expect_trajectory_equal(mat, csv.trajectory);
  expect_events_and_sets_equal(mat, csv);
  EXPECT_TRUE(fs::exists(root_ / "run" / "trajectory.json"));
  // A rerun without exports leaves no stale export behind.
  testing::run_export_scenario(root_ / "run", {});
  EXPECT_FALSE(fs::exists(root_ / "run" / "trajectory.mat"));
  EXPECT_FALSE(fs::exists(root_ / "run" / "trajectory.json"));
}

}  // namespace
}  // namespace viabot
