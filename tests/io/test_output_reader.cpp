#include "viabot/io/output_reader.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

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

class OutputReaderScratch : public testing::ScratchDir {
 protected:
  // Writes `contents` to `path` and reads it back with `read`: the reader's
  // OutputError message, or "accepted".
  template <class Read>
  static std::string refusal_of(const fs::path& path, const std::string& contents, Read read) {
    spit(path, contents);
    try {
      read(path);
    } catch (const OutputError& e) {
      return e.what();
    }
    return "accepted";
  }
};

// Coordinates beyond what a run can write are refused, naming the file, the
// line or set, the field and what is allowed. Before, trajectory.csv took
// x = 1e308 and sets.json a vertex of 1e308, and `viabot plot` then failed
// in the drawing library with its own message ("invalid value (typically
// too big) for the size of the input"), or drew unreadable axes.
TEST_F(OutputReaderScratch, CoordinatesBeyondTheRangeAreRefusedByFileLineAndField) {
  const std::string header = "t,robot,x,y,theta,v,w,mode,behavior\n";
  const auto trajectory_refusal = [&](const std::string& row) {
    return refusal_of(root_ / "trajectory.csv", header + "0,r,0,0,0,0,0,viable,b\n" + row,
                      [](const auto& path) { (void)read_trajectory_csv(path); });
  };
  const std::string file = (root_ / "trajectory.csv").string();
  EXPECT_EQ(trajectory_refusal("0.1,r,1e308,0,0,0,0,viable,b\n"),
            file + ":3: field 'x' is '1e308', beyond the coordinate range; allowed: |x| <= 1000000.000001 m "
                   "(kMaxCoordinate = 1e6 m, and 1e-6 m of rounding a robot's step may add)");
  EXPECT_CONTAINS(trajectory_refusal("0.1,r,0,-1000000.0000011,0,0,0,viable,b\n"),
                  ":3: field 'y' is '-1000000.0000011', beyond the coordinate range; allowed: |y| <= 1000000.000001 m");
  // What a run can write is read: a robot at the edge, and a micrometre past
  // it (a step's rounding).
  EXPECT_EQ(trajectory_refusal("0.1,r,1000000.000001,-1000000,1e300,1e300,1e300,viable,b\n"), "accepted");

  const auto sets_refusal = [&](const std::string& set) {
    return refusal_of(root_ / "sets.json",
                      "{\"format\": \"viabot-sets\", \"version\": 1,\n\"sets\": [\n" + set + "\n]}\n",
                      [](const auto& path) { (void)read_sets_json(path); });
  };
  const std::string sets = (root_ / "sets.json").string();
  const auto set = [](const std::string& vertices, bool unbounded, const std::string& clip) {
    return "{\"behavior\":\"b\",\"clip\":" + clip + ",\"robot\":\"r\",\"role\":\"soft\",\"t\":0.0,"
           "\"unbounded\":" + (unbounded ? "true" : "false") + ",\"vertices\":" + vertices + "}";
  };
  // The tester's tampered vertex.
  EXPECT_EQ(sets_refusal(set("[[1e308,1e308],[-1e308,0],[0,-1e308]]", false, "[0.0,0.0,0.0,0.0]")),
            sets + ": set 0 (robot 'r', behavior 'b'): 'vertices'[0][0] is 1e+308, beyond what a set of viabot's "
                   "can reach; allowed: |x| <= 1e22 m for a bounded set (the farthest that two of its edges, each "
                   "within kMaxCoordinate = 1e6 m of the origin, can cross)");
  EXPECT_CONTAINS(sets_refusal(set("[[0,0],[1,0],[0,1e100]]", false, "[0.0,0.0,0.0,0.0]")),
                  "'vertices'[2][1] is 1e+100, beyond what a set of viabot's can reach; allowed: |y| <= 1e22 m");
  EXPECT_CONTAINS(sets_refusal(set("[[0,0],[1000000.1,0],[0,1]]", true, "[-1e6,-1e6,1e6,1e6]")),
                  "'vertices'[1][0] is 1000000.1, beyond what a set of viabot's can reach; allowed: |x| <= "
                  "1000000.000001 m for an unbounded set");
  EXPECT_EQ(sets_refusal(set("[[0,0],[1,0],[0,1]]", true, "[-1e6,-1e6,1000000.5,1e6]")),
            sets + ": set 0 (robot 'r', behavior 'b'): 'clip'[2] is 1000000.5, beyond the coordinate range; "
                   "allowed: |value| <= 1e6 m (kMaxCoordinate: the drawing box an unbounded set is clipped to "
                   "lies within it)");
  // What runs write is read: a needle of a valid scenario's half-planes
  // (vertex 5e17 m: halfplanes [-1, 0, 0], [0, -1, 0], [2e-12, 1, 1e6]), an
  // unbounded set clipped to the whole range, a bounded set's empty clip.
  EXPECT_EQ(sets_refusal(set("[[-0.0,-0.0],[5e+17,-0.0],[-0.0,1000000.0]]", false, "[0.0,0.0,0.0,0.0]")),
            "accepted");
  EXPECT_EQ(sets_refusal(set("[[-1000000.0,-1000000.0],[1000000.0,-1000000.0],[1000000.0,1000000.0]]", true,
                             "[-1000000.0,-1000000.0,1000000.0,1000000.0]")),
            "accepted");
}

// The scene's values are checked as the sets' are. Before, an obstacle's
// safety distance of 1e300 in sets.json or scene.json was drawn without a
// word, over axes nobody could read.
TEST_F(OutputReaderScratch, SceneValuesBeyondWhatARunWritesAreRefused) {
  const auto scene_refusal = [&](const std::string& scene) {
    return refusal_of(root_ / "scene.json", scene, [](const auto& path) { (void)read_scene_json(path); });
  };
  const std::string file = (root_ / "scene.json").string();
  EXPECT_EQ(scene_refusal(R"({"point_obstacles": [{"center": [0, 0], "safety_distance": 1e300}]})"),
            file + ": point_obstacles[0]: 'safety_distance' is 1e+300, beyond what a run of viabot's writes there; "
                   "allowed: 0 <= value <= 1e6 m (a scenario's distances are at most kMaxCoordinate)");
  EXPECT_EQ(scene_refusal(R"({"point_obstacles": [{"center": [0, 0], "safety_distance": 1},
                                                  {"center": [0, -1000000.5], "safety_distance": 1}]})"),
            file + ": point_obstacles[1]: 'center'[0][1] is -1000000.5, beyond what a run of viabot's writes "
                   "there; allowed: |value| <= 1e6 m (kMaxCoordinate: a scenario's points lie within it)");
  EXPECT_CONTAINS(scene_refusal(R"({"polygon_obstacles": [{"vertices": [[0, 0], [1, 0], [0, 2e6]]}]})"),
                  ": polygon_obstacles[0]: 'vertices'[2][1] is 2e+06, beyond what a run");
  EXPECT_CONTAINS(scene_refusal(R"({"polygon_obstacles": [{"vertices": [[0, 0]], "safety_distance": -1}]})"),
                  ": polygon_obstacles[0]: 'safety_distance' is -1, beyond what a run of viabot's writes there; "
                  "allowed: 0 <= value <= 1e6 m");
  EXPECT_CONTAINS(scene_refusal(R"({"routes": [{"waypoints": [[0, 0], [3e6, 0]]}]})"),
                  ": routes[0]: 'waypoints'[1][0] is 3e+06, beyond");
  EXPECT_CONTAINS(scene_refusal(R"({"routes": [{"waypoints": [[0, 0]], "corridor_width": 1e7}]})"),
                  ": routes[0]: 'corridor_width' is 1e+07, beyond");
  EXPECT_CONTAINS(scene_refusal(R"({"intruders": [{"path": [[0, 0, 0], [1, 1000000.01, 0]]}]})"),
                  ": intruders[0]: 'path'[1][1] is 1000000.01, beyond what a run of viabot's writes there; "
                  "allowed: |value| <= 1000000.000001 m");
  EXPECT_CONTAINS(scene_refusal(R"({"intruders": [{"estimates": [[0, 0, -1.5e7, 1]]}]})"),
                  ": intruders[0]: 'estimates'[0][2] is -1.5e+07, beyond what a run of viabot's writes there; "
                  "allowed: |value| <= 1e7 m");
  EXPECT_CONTAINS(scene_refusal(R"({"intruders": [{"estimates": [[0, 0, 0, 4e6]]}]})"),
                  ": intruders[0]: 'estimates'[0][3] is 4e+06, beyond what a run of viabot's writes there; "
                  "allowed: 0 <= value <= 3e6 m (3 times the sensing noise");
  // sets.json's scene is checked alike, named as its part.
  EXPECT_EQ(refusal_of(root_ / "sets.json",
                       R"({"format": "viabot-sets", "version": 1, "sets": [],
                           "scene": {"point_obstacles": [{"center": [0, 0], "safety_distance": 1e300}]}})",
                       [](const auto& path) { (void)read_sets_json(path); }),
            (root_ / "sets.json").string() +
                ": scene: point_obstacles[0]: 'safety_distance' is 1e+300, beyond what a run of viabot's writes "
                "there; allowed: 0 <= value <= 1e6 m (a scenario's distances are at most kMaxCoordinate)");
  // What runs can write is read: the edges of the range, a path a
  // micrometre past it, and the farthest estimate: an intruder at the edge
  // with the largest noise (1e6 m) and the largest normal draw, whose
  // radius (from 1 - u >= 2^-53) is below 8.58.
  const double largest_draw = std::sqrt(-2.0 * std::log(0x1p-53));
  EXPECT_LT(largest_draw, 8.58);
  const std::string farthest = std::to_string(1e6 + 1e6 * largest_draw);
  EXPECT_EQ(scene_refusal(R"({"point_obstacles": [{"center": [1e6, -1e6], "safety_distance": 1e6}],
                              "polygon_obstacles": [{"vertices": [[0, 0], [1e6, 0], [0, -1e6]], "safety_distance": 0}],
                              "routes": [{"waypoints": [[-1e6, 1e6]], "corridor_width": 1e6}],
                              "intruders": [{"path": [[0, 1000000.000001, -1e6]],
                                             "estimates": [[0, )" + farthest + ", -" + farthest + R"(, 3e6]]}]})"),
            "accepted");
}

TEST(OutputReader, MissingFilesAreClearErrors) {
  EXPECT_THROW(read_output_directory(kData / "no_such_run"), OutputError);
  try {
    read_trajectory_csv(kData / "no_such.csv");
    FAIL();
  } catch (const OutputError& e) {
    EXPECT_EQ(std::string(e.what()), "cannot open '" + (kData / "no_such.csv").string() + "' for reading");
  }
}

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
