#include "viabot/io/output_reader.hpp"

#include <gtest/gtest.h>

#include "test_output_support.hpp"

namespace viabot {
namespace {

namespace fs = std::filesystem;
const fs::path kData = VIABOT_TEST_OUTPUT_DATA_DIR;

TEST(OutputReader, ReadsTheSampleRun) {
  const RunOutput run = read_output_directory(kData / "sample_run");
  ASSERT_EQ(run.trajectory.size(), 2u);
  EXPECT_EQ(run.trajectory[0].robot, "leader");
  EXPECT_EQ(run.trajectory[0].x, 0.6);
  EXPECT_EQ(run.trajectory[0].mode, TrajectoryRow::Mode::kNotViable);
  EXPECT_EQ(run.trajectory[1].t, 0.01);
  EXPECT_EQ(run.trajectory[1].mode, TrajectoryRow::Mode::kViable);
  ASSERT_EQ(run.events.size(), 1u);
  EXPECT_EQ(run.events[0].detail, "not_viable -> viable, entered \"arena\"");
  ASSERT_EQ(run.sets.size(), 1u);
  EXPECT_EQ(run.sets[0].vertices.size(), 4u);
  EXPECT_EQ(run.sets[0].role, SetRole::kSoft);
  ASSERT_EQ(run.scene.point_obstacles.size(), 1u);
  EXPECT_EQ(run.scene.point_obstacles[0].safety_distance, 0.05);
  EXPECT_TRUE(run.scene.routes.empty());
  EXPECT_FALSE(run.summary.has_value());  // the sample never completed
}

struct BadCase {
  const char* file;
  const char* message;  // the whole message after the file's path
};

class MalformedFile : public ::testing::TestWithParam<BadCase> {};

TEST_P(MalformedFile, IsRefusedNamingFileLineAndWhatIsExpected) {
  const fs::path p = kData / "bad" / GetParam().file;
  const std::string name = p.filename().string();
  try {
    if (name.starts_with("trajectory")) {
      read_trajectory_csv(p);
    } else if (name.starts_with("events")) {
      read_events_csv(p);
    } else if (name.starts_with("sets")) {
      read_sets_json(p);
    } else {
      read_scene_json(p);
    }
    FAIL() << "accepted " << p;
  } catch (const OutputError& e) {
    EXPECT_EQ(std::string(e.what()), p.string() + GetParam().message);
  }
}

INSTANTIATE_TEST_SUITE_P(
    Corpus, MalformedFile,
    ::testing::Values(
        BadCase{"trajectory_header.csv",
                ":1: the header is 't,robot,x,y,theta,v,w,mode', expected 't,robot,x,y,theta,v,w,mode,behavior'"},
        BadCase{"trajectory_fields.csv", ":3: 8 fields, expected 9 (t,robot,x,y,theta,v,w,mode,behavior)"},
        BadCase{"trajectory_nan.csv", ":3: field 'theta' is 'nan', expected a finite decimal number"},
        BadCase{"trajectory_mode.csv", ":3: field 'mode' is 'z0', expected 'viable' or 'not_viable'"},
        BadCase{"trajectory_number.csv", ":2: field 'theta' is '0x1p3', expected a finite decimal number"},
        BadCase{"events_quote.csv", ":2: unterminated quoted field"},
        BadCase{"events_stray_quote.csv", ":2: stray double quote in an unquoted field"},
        BadCase{"sets_syntax.json",
                ":3:14: malformed JSON: syntax error while parsing object key - unexpected '}'; expected string "
                "literal"},
        BadCase{"sets_role.json", ": set 0: 'role': is 'medium', expected 'soft' or 'hard'"},
        BadCase{"sets_version.json", ": unsupported version 2, this viabot reads version 1"},
        BadCase{"sets_format.json",
                ": not a viabot sets file (expected an object with \"format\": \"viabot-sets\")"},
        BadCase{"scene_center.json",
                ": point_obstacles[0]: 'center'[0]: must be an array of 2 numbers, got [0.0]"}),
    [](const auto& param_info) {
      std::string n = param_info.param.file;
      for (char& c : n)
        if (c == '.') c = '_';
      return n;
    });

TEST(OutputReader, MissingFilesAreClearErrors) {
  EXPECT_THROW(read_output_directory(kData / "no_such_run"), OutputError);
  try {
    read_trajectory_csv(kData / "no_such.csv");
    FAIL();
  } catch (const OutputError& e) {
    EXPECT_EQ(std::string(e.what()), "cannot open '" + (kData / "no_such.csv").string() + "' for reading");
  }
}

class OutputReaderScratch : public testing::ScratchDir {};

TEST_F(OutputReaderScratch, EmptyFileAndCrlfLineEnds) {
  spit(root_ / "empty.csv", "");
  try {
    read_events_csv(root_ / "empty.csv");
    FAIL();
  } catch (const OutputError& e) {
    EXPECT_CONTAINS(e.what(), ":1: the file is empty; expected the header 't,robot,kind,detail'");
  }
  // A file edited on Windows still reads.
  spit(root_ / "crlf.csv", "t,robot,kind,detail\r\n1,r,k,d\r\n");
  const auto rows = read_events_csv(root_ / "crlf.csv");
  ASSERT_EQ(rows.size(), 1u);
  EXPECT_EQ(rows[0].detail, "d");
}

}  // namespace
}  // namespace viabot
