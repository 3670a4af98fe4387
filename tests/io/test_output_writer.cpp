#include "viabot/io/output_writer.hpp"

#include <gtest/gtest.h>
#include <fcntl.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <bit>
#include <csignal>
#include <cstring>
#include <ctime>
#include <limits>
#include <nlohmann/json.hpp>
#include <random>

#include "support/test_seed.hpp"
#include "test_output_support.hpp"
#include "viabot/io/output_reader.hpp"

namespace viabot {
namespace {

namespace fs = std::filesystem;
using testing::ScratchDir;

class OutputWriter : public ScratchDir {};

// A finite double with random bits (any exponent, sign, subnormals), from
// the raw engine output.
double random_double(std::mt19937_64& rng) {
  for (;;) {
    const double d = std::bit_cast<double>(rng());
    if (std::isfinite(d)) return d;
  }
}

// A finite double with random bits and |value| <= kMaxCoordinate.
double random_coordinate(std::mt19937_64& rng) {
  for (;;) {
    const double d = random_double(rng);
    if (std::abs(d) <= kMaxCoordinate) return d;
  }
}

bool same_bits(double a, double b) { return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b); }

TrajectoryRow sample_row(double t, std::string robot) {
  return {t, std::move(robot), 0.5, -0.25, 1.0, 0.1, -0.5, TrajectoryRow::Mode::kViable, "elliptic"};
}

TEST_F(OutputWriter, HeadersAreExactlyTheDesignedOnes) {
  auto dir = OutputDirectory::create(root_ / "run");
  auto traj = dir.open_trajectory();
  traj.close();
  auto ev = dir.open_events();
  ev.close();
  EXPECT_EQ(slurp(root_ / "run" / "trajectory.csv"), "t,robot,x,y,theta,v,w,mode,behavior\n");
  EXPECT_EQ(slurp(root_ / "run" / "events.csv"), "t,robot,kind,detail\n");
}

TEST_F(OutputWriter, RowsUse17SignificantDigits) {
  auto dir = OutputDirectory::create(root_ / "run");
  auto traj = dir.open_trajectory();
  traj.write({0.1, "r1", 1.0 / 3.0, -0.0, 1e-300, 2.5e8, 0.0, TrajectoryRow::Mode::kNotViable, "go, home"});
  traj.close();
  EXPECT_EQ(slurp(root_ / "run" / "trajectory.csv"),
            "t,robot,x,y,theta,v,w,mode,behavior\n"
            "0.10000000000000001,r1,0.33333333333333331,-0,1e-300,250000000,0,not_viable,"
            "\"go, home\"\n");
}

TEST_F(OutputWriter, TrajectoryRoundTripsBitForBit) {
  constexpr std::uint64_t kSeed = 20240611;
  std::mt19937_64 rng(viabot::test_support::test_seed(kSeed));
  std::vector<TrajectoryRow> rows;
  for (int i = 0; i < 2000; ++i) {
    TrajectoryRow r;
    r.t = random_double(rng);
    r.robot = i % 3 == 0 ? "leader" : "f\"1,\n";
    // A robot's position within the coordinate range (the reader refuses
    // one beyond it), with every exponent below it.
    r.x = random_coordinate(rng);
    r.y = random_coordinate(rng);
    r.theta = random_double(rng);
    r.v = random_double(rng);
    r.w = random_double(rng);
    r.mode = (rng() & 1) ? TrajectoryRow::Mode::kViable : TrajectoryRow::Mode::kNotViable;
    r.behavior = i % 2 ? "" : "careful";
    rows.push_back(r);
  }
  {
    auto dir = OutputDirectory::create(root_ / "run");
    auto w = dir.open_trajectory();
    for (const auto& r : rows) w.write(r);
    EXPECT_EQ(w.rows_written(), rows.size());
    w.close();
    dir.write_summary(nlohmann::json::object());  // complete: the folder stays (rule 8)
  }
  const auto back = read_trajectory_csv(root_ / "run" / "trajectory.csv");
  ASSERT_EQ(back.size(), rows.size());
  for (std::size_t i = 0; i < rows.size(); ++i) {
    SCOPED_TRACE("seed " + std::to_string(kSeed) + ", row " + std::to_string(i));
    EXPECT_TRUE(same_bits(back[i].t, rows[i].t));
    EXPECT_TRUE(same_bits(back[i].x, rows[i].x));
    EXPECT_TRUE(same_bits(back[i].y, rows[i].y));
    EXPECT_TRUE(same_bits(back[i].theta, rows[i].theta));
    EXPECT_TRUE(same_bits(back[i].v, rows[i].v));
    EXPECT_TRUE(same_bits(back[i].w, rows[i].w));
    EXPECT_EQ(back[i].robot, rows[i].robot);
    EXPECT_EQ(back[i].mode, rows[i].mode);
    EXPECT_EQ(back[i].behavior, rows[i].behavior);
  }
}

TEST_F(OutputWriter, EventsQuoteDetailPerRfc4180AndRoundTrip) {
  const std::vector<EventRow> events = {
      {0.25, "r1", "mode_switch", "not_viable -> viable"},
      {1.5, "r1", "stuck", "at rest, p = (0.1, 0)"},
      {2.0, "r2", "note", "said \"hello\"\nthen left"},
      {3.0, "r2", "empty", ""},
  };
  {
    auto dir = OutputDirectory::create(root_ / "run");
    auto w = dir.open_events();
    for (const auto& e : events) w.write(e);
    w.close();
    dir.write_summary(nlohmann::json::object());
  }
  EXPECT_EQ(slurp(root_ / "run" / "events.csv"),
            "t,robot,kind,detail\n"
            "0.25,r1,mode_switch,not_viable -> viable\n"
            "1.5,r1,stuck,\"at rest, p = (0.1, 0)\"\n"
            "2,r2,note,\"said \"\"hello\"\"\nthen left\"\n"
            "3,r2,empty,\n");
  EXPECT_EQ(read_events_csv(root_ / "run" / "events.csv"), events);
}

SceneOverlay sample_scene() {
  SceneOverlay s;
  s.point_obstacles = {{Vector2(0, 0), 0.05}};
  s.polygon_obstacles = {{{Vector2(1, 1), Vector2(2, 1), Vector2(2, 1.5)}, 0.1}};
  s.routes = {{"patroller", {Vector2(0, 0), Vector2(1, 0), Vector2(1, 1)}, true, 0.2}};
  s.intruders = {{"thief", {{0.0, Vector2(3, 3)}, {1.0, Vector2(2.9, 3.1)}}, {{0.5, Vector2(2.95, 3.0), 0.1}}}};
  s.formation_links = {{"leader", "f1"}};
  return s;
}

TEST_F(OutputWriter, SetsAndSceneRoundTrip) {
  constexpr std::uint64_t kSeed = 7;
  std::mt19937_64 rng(viabot::test_support::test_seed(kSeed));
  std::vector<SetSnapshot> sets;
  for (int i = 0; i < 50; ++i) {
    SetSnapshot s;
    s.robot = std::to_string(i % 3);
    s.robot.insert(0, 1, 'r');
    s.behavior = "b\"";
    s.behavior += std::to_string(i);
    s.role = i % 2 ? SetRole::kHard : SetRole::kSoft;
    s.t = random_double(rng);
    // Coordinates within the range, with every exponent below it (the
    // reader refuses what no run writes).
    for (int k = 0; k < i % 7; ++k) s.vertices.push_back(Vector2{random_coordinate(rng), random_coordinate(rng)});
    s.unbounded = i % 5 == 0;
    if (s.unbounded) s.clip = {-random_coordinate(rng), -1, 1, 2};
    sets.push_back(s);
  }
  const SceneOverlay scene = sample_scene();
  {
    auto dir = OutputDirectory::create(root_ / "run");
    dir.write_sets(sets, scene);
    dir.write_scene(scene);
    dir.write_summary(nlohmann::json::object());
  }
  const SetsFile back = read_sets_json(root_ / "run" / "sets.json");
  ASSERT_EQ(back.sets.size(), sets.size());
  for (std::size_t i = 0; i < sets.size(); ++i) {
    SCOPED_TRACE("seed " + std::to_string(kSeed) + ", set " + std::to_string(i));
    EXPECT_TRUE(same_bits(back.sets[i].t, sets[i].t));
    EXPECT_EQ(back.sets[i], sets[i]);  // Eigen == compares exactly
  }
  EXPECT_EQ(back.scene, scene);
  EXPECT_EQ(read_scene_json(root_ / "run" / "scene.json"), scene);
}

TEST_F(OutputWriter, SummaryIsWrittenWithCompletedTrue) {
  auto dir = OutputDirectory::create(root_ / "run");
  dir.write_summary({{"robots", 2}, {"violations", 0}, {"min_clearance", 0.0512}});
  const auto j = read_json_file(root_ / "run" / "summary.json");
  EXPECT_EQ(j["completed"], true);
  EXPECT_EQ(j["robots"], 2);
  EXPECT_EQ(j["min_clearance"].get<double>(), 0.0512);
}

TEST_F(OutputWriter, SummaryRefusesReservedKeyNonObjectAndNonFinite) {
  auto dir = OutputDirectory::create(root_ / "run");
  EXPECT_THROW(
      {
        try {
          dir.write_summary({{"completed", false}});
        } catch (const OutputError& e) {
          EXPECT_CONTAINS(e.what(), "'completed' is reserved");
          throw;
        }
      },
      OutputError);
  EXPECT_THROW(dir.write_summary(nlohmann::json::array()), OutputError);
  EXPECT_THROW(
      {
        try {
          dir.write_summary({{"clearance", {{"obstacle", std::numeric_limits<double>::quiet_NaN()}}}});
        } catch (const NonFiniteValueError& e) {
          EXPECT_CONTAINS(e.what(), "summary.json.clearance.obstacle");
          throw;
        }
      },
      NonFiniteValueError);
  EXPECT_FALSE(fs::exists(root_ / "run" / "summary.json"));
}

TEST_F(OutputWriter, SummaryWhileAFileIsOpenIsABug) {
  EXPECT_DEATH(
      {
        auto dir = OutputDirectory::create(root_ / "run");
        auto traj = dir.open_trajectory();
        dir.write_summary(nlohmann::json::object());
      },
      "after every other output file is closed");
}

TEST_F(OutputWriter, NanOrInfIsRefusedNamingFieldRobotAndRow) {
  auto dir = OutputDirectory::create(root_ / "run");
  auto traj = dir.open_trajectory();
  traj.write(sample_row(0.0, "r1"));
  TrajectoryRow bad = sample_row(0.01, "r2");
  bad.theta = std::numeric_limits<double>::quiet_NaN();
  try {
    traj.write(bad);
    FAIL() << "NaN accepted";
  } catch (const NonFiniteValueError& e) {
    EXPECT_STREQ(e.what(),
                 "trajectory.csv: row 2 (robot 'r2', t = 0.01): field 'theta' is NaN; output files hold finite "
                 "numbers only");
  }
  bad.theta = 0;
  bad.v = std::numeric_limits<double>::infinity();
  EXPECT_THROW(traj.write(bad), NonFiniteValueError);
  EXPECT_EQ(traj.rows_written(), 1u);

  auto ev = dir.open_events();
  EXPECT_THROW(ev.write({-std::numeric_limits<double>::infinity(), "r", "k", ""}), NonFiniteValueError);

  auto sets = dir.open_sets();
  SetSnapshot s;
  s.vertices = {Vector2(0, std::numeric_limits<double>::quiet_NaN())};
  EXPECT_THROW(sets.write(s), NonFiniteValueError);
  SceneOverlay scene;
  scene.point_obstacles = {{Vector2(0, 0), std::numeric_limits<double>::infinity()}};
  EXPECT_THROW(sets.close(scene), NonFiniteValueError);
}

TEST_F(OutputWriter, NoFileAppearsBeforeCloseAndNoTemporaryIsLeft) {
  const fs::path run = root_ / "run";
  auto dir = OutputDirectory::create(run);
  {
    auto traj = dir.open_trajectory();
    traj.write(sample_row(0, "r"));
    EXPECT_FALSE(fs::exists(run / "trajectory.csv"));  // only the hidden temporary exists
    EXPECT_EQ(dir.open_files(), 1);
    traj.close();
    EXPECT_TRUE(fs::exists(run / "trajectory.csv"));
  }
  {
    auto ev = dir.open_events();
    ev.write({0, "r", "k", "d"});
  }  // destroyed without close(): abandoned
  EXPECT_FALSE(fs::exists(run / "events.csv"));
  EXPECT_EQ(dir.open_files(), 0);
  dir.write_sets({}, {});
  dir.write_summary(nlohmann::json::object());
  EXPECT_EQ(listing(run), (std::vector<std::string>{".viabot-run", "sets.json", "summary.json", "trajectory.csv"}));
}

TEST_F(OutputWriter, RefusesAForeignNonEmptyDirectoryUnlessForced) {
  const fs::path mine = root_ / "thesis";
  fs::create_directories(mine);
  spit(mine / "chapter1.tex", "precious");
  try {
    OutputDirectory::create(mine);
    FAIL() << "foreign directory accepted";
  } catch (const OutputError& e) {
    EXPECT_CONTAINS(e.what(), "'" + mine.string() + "' is not empty and was not made by viabot");
    EXPECT_CONTAINS(e.what(), "--force");
  }
  static_assert(std::is_base_of_v<InputError, OutputError>, "exit status 2");
  EXPECT_EQ(listing(mine), std::vector<std::string>{"chapter1.tex"});

  spit(mine / "plot.png", "my own picture");
  auto dir = OutputDirectory::create(mine, /*force=*/true);
  EXPECT_TRUE(fs::exists(mine / ".viabot-run"));
  EXPECT_EQ(slurp(mine / "chapter1.tex"), "precious");
  EXPECT_EQ(slurp(mine / "plot.png"), "my own picture");  // not a file of ours: kept
}

TEST_F(OutputWriter, AcceptsNewAndEmptyDirectories) {
  {
    auto dir = OutputDirectory::create(root_ / "a" / "b" / "c");
    EXPECT_TRUE(fs::exists(root_ / "a" / "b" / "c" / ".viabot-run"));
  }
  // A run that ends without its summary takes back the folders it created.
  EXPECT_FALSE(fs::exists(root_ / "a"));
  fs::create_directories(root_ / "empty");
  {
    auto dir = OutputDirectory::create(root_ / "empty");
    EXPECT_TRUE(fs::exists(root_ / "empty" / ".viabot-run"));
  }
  // A run that ends without its summary leaves the user's empty folder empty.
  EXPECT_EQ(listing(root_ / "empty"), std::vector<std::string>{});
}

// A complete run's folder, as `viabot run --plot` leaves it.
void write_complete_run(const fs::path& run, bool force = false) {
  auto dir = OutputDirectory::create(run, force);
  auto traj = dir.open_trajectory();
  traj.write(sample_row(0.0, "robot"));
  traj.close();
  auto ev = dir.open_events();
  ev.close();
  dir.write_sets({}, {});
  dir.write_file("plot.png", "the run's picture");
  dir.write_summary(nlohmann::json::object());
}

TEST_F(OutputWriter, TheMarkerNamesTheKindAndEveryFileViabotWrote) {
  const fs::path run = root_ / "run";
  write_complete_run(run);
  const auto marker = nlohmann::json::parse(slurp(run / ".viabot-run"));
  EXPECT_EQ(marker["format"], "viabot-folder");
  EXPECT_EQ(marker["kind"], "run");
  EXPECT_EQ(marker["files"], nlohmann::json::array({"events.csv", "plot.png", "sets.json", "summary.json",
                                                    "trajectory.csv"}));
}

TEST_F(OutputWriter, ARunAndASweepNeverTakeEachOthersFolder) {
  // Before, both kinds wrote the same marker: a sweep into a run's folder
  // deleted the run's files without a word, and a run into a sweep's
  // replaced its summary.
  const fs::path run = root_ / "run";
  write_complete_run(run);
  spit(run / "notes.txt", "the user's");
  const auto before = listing(run);
  try {
    OutputDirectory::create(run, false, OutputKind::kSweep);
    FAIL() << "a sweep took a run's folder";
  } catch (const OutputError& e) {
    EXPECT_CONTAINS(e.what(), "'" + run.string() + "' holds the output of a viabot run (trajectory.csv, summary.json");
    EXPECT_CONTAINS(e.what(), "not of a sweep");
    EXPECT_CONTAINS(e.what(), "--force to start over");
  }
  EXPECT_EQ(listing(run), before);
  EXPECT_EQ(slurp(run / "plot.png"), "the run's picture");
  {
    // --force starts over: the run's files go, the user's stays.
    auto dir = OutputDirectory::create(run, true, OutputKind::kSweep);
    EXPECT_EQ(listing(run), (std::vector<std::string>{".viabot-run", "notes.txt"}));
    dir.write_file("runs.csv", "a table");
    dir.write_summary(nlohmann::json::object());
  }
  EXPECT_EQ(nlohmann::json::parse(slurp(run / ".viabot-run"))["kind"], "sweep");
  try {
    OutputDirectory::create(run);
    FAIL() << "a run took a sweep's folder";
  } catch (const OutputError& e) {
    EXPECT_CONTAINS(e.what(), "holds the output of a viabot sweep (summary.json, runs.csv), not of a run");
  }
  EXPECT_THROW(OutputDirectory::reopen(run), OutputError);  // `viabot plot` of a sweep's folder
  EXPECT_EQ(slurp(run / "runs.csv"), "a table");
  // Each kind still reopens its own folder as before.
  EXPECT_NO_THROW(OutputDirectory::create(run, false, OutputKind::kSweep));
}

TEST_F(OutputWriter, OnlyFilesViabotWroteAreDeletedOrReplaced) {
  // Before, --force marked a user's folder, and the next plain run deleted
  // every file there with a name of a run's output.
  const fs::path mine = root_ / "mine";
  fs::create_directories(mine);
  for (const char* name : {"plot.png", "trajectory.json", "notes.txt", "scene.json"}) spit(mine / name, "mine");
  {
    auto dir = OutputDirectory::create(mine, /*force=*/true);
    auto traj = dir.open_trajectory();
    traj.close();
    dir.write_summary(nlohmann::json::object());
  }
  {
    auto dir = OutputDirectory::create(mine);  // no force: the folder is marked now
    EXPECT_EQ(listing(mine), (std::vector<std::string>{".viabot-run", "notes.txt", "plot.png", "scene.json",
                                                       "trajectory.json"}));
    try {
      dir.write_file("plot.png", "a run's picture");
      FAIL() << "a user's file was replaced without --force";
    } catch (const OutputError& e) {
      EXPECT_CONTAINS(e.what(), "'plot.png' is there and viabot did not write it");
      EXPECT_CONTAINS(e.what(), "--force to replace it");
    }
    EXPECT_EQ(listing(mine), (std::vector<std::string>{".viabot-run", "notes.txt", "plot.png", "scene.json",
                                                       "trajectory.json"}));
  }
  for (const char* name : {"plot.png", "trajectory.json", "notes.txt", "scene.json"})
    EXPECT_EQ(slurp(mine / name), "mine") << name;
  // With --force it is replaced, and from then on it is viabot's.
  {
    auto dir = OutputDirectory::create(mine, /*force=*/true);
    dir.write_file("plot.png", "a run's picture");
    dir.write_summary(nlohmann::json::object());
  }
  auto dir = OutputDirectory::create(mine);
  EXPECT_FALSE(fs::exists(mine / "plot.png"));
  EXPECT_EQ(slurp(mine / "trajectory.json"), "mine");
}

TEST_F(OutputWriter, ANameIsListedBeforeItsFileAppearsButAUsersFileOnlyOnceReplaced) {
  // A run killed at any instant leaves no file of its own unlisted, and
  // never lists a user's file it had not yet replaced.
  const fs::path mine = root_ / "mine";
  fs::create_directories(mine);
  spit(mine / "plot.png", "mine");
  auto dir = OutputDirectory::create(mine, /*force=*/true);
  const auto listed = [&] { return nlohmann::json::parse(slurp(mine / ".viabot-run"))["files"]; };
  auto traj = dir.open_trajectory();
  EXPECT_EQ(listed(), nlohmann::json::array({"trajectory.csv"}));  // its temporary is being written
  auto picture = dir.open_by_path("plot.png");
  EXPECT_EQ(listed(), nlohmann::json::array({"trajectory.csv"}));
  spit(picture.temporary_path(), "a run's picture");
  picture.commit();
  EXPECT_EQ(listed(), nlohmann::json::array({"plot.png", "trajectory.csv"}));
  traj.close();
}

TEST_F(OutputWriter, AFailedRunLeavesAUsersFolderAsItFoundIt) {
  // Before, a --force run that failed left its marker (and its files) in
  // the user's folder.
  const fs::path mine = root_ / "mine";
  fs::create_directories(mine);
  spit(mine / "notes.txt", "mine");
  spit(mine / "summary.json", "my own summary");
  spit(mine / "events.csv", "my own events");
  {
    auto dir = OutputDirectory::create(mine, /*force=*/true);
    auto traj = dir.open_trajectory();
    traj.close();
    auto ev = dir.open_events();
    ev.close();
    dir.write_file("plot.png", "a run's picture");
    // ... and the run fails here, before its summary.
  }
  EXPECT_EQ(listing(mine), (std::vector<std::string>{"events.csv", "notes.txt", "summary.json"}));
  EXPECT_EQ(slurp(mine / "summary.json"), "my own summary");
  EXPECT_EQ(slurp(mine / "notes.txt"), "mine");
  // A run into its own folder that fails keeps what it wrote (no summary):
  // the folder is viabot's, and looks unfinished.
  const fs::path own = root_ / "own";
  write_complete_run(own);
  {
    auto dir = OutputDirectory::create(own);
    auto traj = dir.open_trajectory();
    traj.close();
  }
  EXPECT_EQ(listing(own), (std::vector<std::string>{".viabot-run", "trajectory.csv"}));
}

TEST_F(OutputWriter, AFailedRunRemovesTheFoldersItCreatedUnlessSomethingElseIsThere) {
  // Before, a run that failed left the folder it had made, holding only
  // its marker (and the files it had written).
  fs::create_directories(root_ / "kept");
  const fs::path deep = root_ / "kept" / "new" / "deeper" / "run";
  {
    auto dir = OutputDirectory::create(deep);
    auto traj = dir.open_trajectory();
    traj.close();
    dir.write_file("plot.png", "a run's picture");
    // ... and the run fails here, before its summary.
  }
  EXPECT_EQ(listing(root_ / "kept"), std::vector<std::string>{});
  // A file that someone else put in a created folder meanwhile keeps that
  // folder, and the ones above it.
  {
    auto dir = OutputDirectory::create(deep);
    auto traj = dir.open_trajectory();
    traj.close();
    spit(root_ / "kept" / "new" / "notes.txt", "mine");
  }
  EXPECT_FALSE(fs::exists(root_ / "kept" / "new" / "deeper"));
  EXPECT_EQ(listing(root_ / "kept" / "new"), std::vector<std::string>{"notes.txt"});
  // A finished run keeps its folder.
  write_complete_run(deep);
  EXPECT_TRUE(fs::exists(deep / "summary.json"));
}

TEST_F(OutputWriter, AnOlderMarkerIsReadAsItsKindWithTheFilesNoOlderThanIt) {
  // An older viabot's marker named neither the kind nor the files. It was
  // rewritten as each command started, so the files that command wrote are
  // no older than it; a user's file a --force run found is.
  const auto set_age = [](const fs::path& p, std::time_t seconds) {
    const timespec times[2] = {{seconds, 0}, {seconds, 0}};
    ASSERT_EQ(::utimensat(AT_FDCWD, p.c_str(), times, 0), 0) << p;
  };
  const fs::path old_run = root_ / "old_run";
  fs::create_directories(old_run);
  spit(old_run / "plot.png", "the user's, older than the marker");
  spit(old_run / ".viabot-run", "This directory holds the output of a viabot run; viabot may overwrite it.\n");
  for (const char* name : {"trajectory.csv", "summary.json", "plot.svg", "scene.json"}) spit(old_run / name, "old");
  set_age(old_run / "plot.png", 1000);
  set_age(old_run / ".viabot-run", 2000);
  for (const char* name : {"trajectory.csv", "summary.json", "plot.svg", "scene.json"}) set_age(old_run / name, 2000);
  EXPECT_THROW(OutputDirectory::create(old_run, false, OutputKind::kSweep), OutputError);  // a run's
  {
    auto dir = OutputDirectory::create(old_run);
    EXPECT_EQ(listing(old_run), (std::vector<std::string>{".viabot-run", "plot.png", "scene.json"}));
    EXPECT_THROW(dir.write_file("plot.png", "x"), OutputError);
  }
  // A folder with runs.log is an older sweep's: it resumes, keeping its log
  // even where the log is older than the marker (a resume with nothing to
  // run appended nothing).
  const fs::path old_sweep = root_ / "old_sweep";
  fs::create_directories(old_sweep);
  spit(old_sweep / "runs.log", "{\"format\":\"viabot-sweep-log\",\"identity\":\"0\"}\t0\n");
  spit(old_sweep / "runs.csv", "old table");
  spit(old_sweep / "hist_stuck_events.png", "old plot");
  spit(old_sweep / ".viabot-run", "This directory holds the output of a viabot run; viabot may overwrite it.\n");
  set_age(old_sweep / "runs.log", 1000);
  set_age(old_sweep / ".viabot-run", 2000);
  set_age(old_sweep / "runs.csv", 3000);
  set_age(old_sweep / "hist_stuck_events.png", 3000);
  EXPECT_THROW(OutputDirectory::create(old_sweep), OutputError);  // a sweep's
  const std::vector<std::string> keep = {"runs.log"};
  auto dir = OutputDirectory::create(old_sweep, false, OutputKind::kSweep, keep);
  EXPECT_EQ(listing(old_sweep), (std::vector<std::string>{".viabot-run", "runs.log"}));
  EXPECT_NO_THROW(dir.claim("runs.log"));
}

TEST_F(OutputWriter, RefusesAPathThatIsAFile) {
  spit(root_ / "file", "x");
  try {
    OutputDirectory::create(root_ / "file");
    FAIL();
  } catch (const OutputError& e) {
    EXPECT_CONTAINS(e.what(), "exists and is not a directory");
  }
}

TEST_F(OutputWriter, RerunDeletesOldSummaryFirstThenStaleFiles) {
  const fs::path run = root_ / "run";
  {
    auto dir = OutputDirectory::create(run);
    dir.write_file("plot.png", "old picture");
    dir.write_sets({}, {});
    dir.write_summary({{"old", true}});
  }
  spit(run / ".trajectory.csv.viabot-tmp-99999", "left by a killed run");
  spit(run / "notes.txt", "the user's");
  auto dir = OutputDirectory::create(run);
  // Right after opening, before anything is written, the folder no longer
  // looks complete, and nothing of the old run is left to mix with the new.
  EXPECT_EQ(listing(run), (std::vector<std::string>{".viabot-run", "notes.txt"}));
}

TEST_F(OutputWriter, RerunFailingAfterDeletingSummaryNeverLooksComplete) {
  // If the cleanup fails midway (here: an old output name is a non-empty
  // directory that cannot be removed as a file), summary.json is already gone.
  const fs::path run = root_ / "run";
  {
    auto dir = OutputDirectory::create(run);
    auto ev = dir.open_events();
    ev.close();
    dir.write_summary(nlohmann::json::object());
  }
  fs::remove(run / "events.csv");
  fs::create_directories(run / "events.csv" / "sub");
  EXPECT_THROW(OutputDirectory::create(run), IoFailure);
  EXPECT_FALSE(fs::exists(run / "summary.json"));
}

TEST_F(OutputWriter, RefusesFileNamesThatLeaveTheDirectory) {
  auto dir = OutputDirectory::create(root_ / "run");
  for (const char* name : {"../escape.txt", "sub/file", "/etc/passwd", "", ".", "..", ".viabot-run",
                           ".viabot-anything"}) {
    SCOPED_TRACE(name);
    try {
      dir.write_file(name, "x");
      FAIL() << "accepted";
    } catch (const OutputError& e) {
      EXPECT_CONTAINS(e.what(), "output file name '" + std::string(name) + "' is not allowed");
    }
  }
  EXPECT_THROW(dir.write_file(std::string_view("a\0b", 3), "x"), OutputError);
  EXPECT_FALSE(fs::exists(root_ / "escape.txt"));
  EXPECT_NO_THROW(dir.write_file("plot.png", "x"));
}

TEST_F(OutputWriter, ASymlinkAtAnOutputNameIsReplacedNotWrittenThrough) {
  const fs::path run = root_ / "run";
  fs::create_directories(run);
  spit(root_ / "victim.txt", "keep me");
  auto dir = OutputDirectory::create(run);
  // At a name viabot wrote before (a link put in place of its file)...
  dir.write_file("plot.svg", "<svg id='first'/>");
  fs::remove(run / "plot.svg");
  fs::create_symlink(root_ / "victim.txt", run / "plot.svg");
  dir.write_file("plot.svg", "<svg/>");
  EXPECT_EQ(slurp(root_ / "victim.txt"), "keep me");
  EXPECT_FALSE(fs::is_symlink(run / "plot.svg"));
  EXPECT_EQ(slurp(run / "plot.svg"), "<svg/>");
  // ... and, with force, at a name it did not.
  fs::create_symlink(root_ / "victim.txt", run / "plot.png");
  EXPECT_THROW(dir.write_file("plot.png", "png"), OutputError);
  auto forced = OutputDirectory::create(root_ / "forced", /*force=*/true);
  fs::create_symlink(root_ / "victim.txt", root_ / "forced" / "plot.png");
  forced.write_file("plot.png", "png");
  EXPECT_EQ(slurp(root_ / "victim.txt"), "keep me");
  EXPECT_FALSE(fs::is_symlink(root_ / "forced" / "plot.png"));
}

TEST_F(OutputWriter, APathThatCannotNameAFolderIsTheUsersToChange) {
  // A path under a regular file, one where the file system takes no
  // folders, a name too long: OutputError (exit status 2), saying what is
  // allowed. Before, these were IoFailure (exit status 1), while a path
  // that is itself a file was refused with exit status 2. (An unwritable
  // folder stays an IoFailure: the unprivileged-user test is the CLI's.)
  spit(root_ / "plain", "x");
  try {
    OutputDirectory::create(root_ / "plain" / "out");
    FAIL();
  } catch (const OutputError& e) {
    EXPECT_CONTAINS(e.what(), "output directory '" + (root_ / "plain" / "out").string() + "' cannot be used: '" +
                                  (root_ / "plain").string() + "' is a file, not a folder; allowed: ");
  }
  try {
    OutputDirectory::create("/proc/viabot-out");
    FAIL();
  } catch (const OutputError& e) {
    EXPECT_CONTAINS(e.what(), "output directory '/proc/viabot-out' cannot be used: the file system there takes no new folders");
  }
  EXPECT_THROW(OutputDirectory::create(root_ / std::string(300, 'a')), OutputError);
  static_assert(!std::is_base_of_v<InputError, IoFailure>, "exit status 1");
}

TEST_F(OutputWriter, FullDiskIsAClearIoFailureAndLeavesNoFile) {
  // A full disk is simulated by a file-size limit in a child process (so the
  // limit does not touch the test runner): writes then fail with EFBIG.
  const fs::path run = root_ / "run";
  const pid_t pid = ::fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    std::signal(SIGXFSZ, SIG_IGN);
    rlimit lim{64 * 1024, 64 * 1024};
    ::setrlimit(RLIMIT_FSIZE, &lim);
    int code = 10;
    try {
      auto dir = OutputDirectory::create(run);
      auto traj = dir.open_trajectory();
      for (int i = 0; i < 100000; ++i) traj.write(sample_row(i * 0.01, "robot"));
      traj.close();
      code = 11;  // the limit did not bite
    } catch (const IoFailure& e) {
      const std::string what = e.what();
      code = what.find("cannot write output file '" + (run / "trajectory.csv").string()) != std::string::npos &&
                     what.find("File too large") != std::string::npos &&
                     what.find("the disk or the file-size limit is full") != std::string::npos
                 ? 0
                 : 12;
    } catch (...) {
      code = 13;
    }
    std::_Exit(code);
  }
  int status = 0;
  ASSERT_EQ(::waitpid(pid, &status, 0), pid);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 0);
  // No partial file, no temporary, and not the folder either: the run made
  // it and did not finish (rule 8).
  EXPECT_FALSE(fs::exists(run));
}

TEST_F(OutputWriter, ReopenAddsFilesWithoutDeletingAndNeedsTheMarker) {
  const fs::path run = root_ / "run";
  {
    auto dir = OutputDirectory::create(run);
    dir.write_summary(nlohmann::json::object());
  }
  auto dir = OutputDirectory::reopen(run);
  dir.write_file("plot.svg", "<svg/>");
  EXPECT_TRUE(fs::exists(run / "summary.json"));
  fs::create_directories(root_ / "other");
  EXPECT_THROW(OutputDirectory::reopen(root_ / "other"), OutputError);
  EXPECT_NO_THROW(OutputDirectory::reopen(root_ / "other", true));
  EXPECT_THROW(OutputDirectory::reopen(root_ / "missing"), OutputError);
}

// Before, a second create() in the same process shared the first one's
// lock: it deleted the files the first had listed and wrote beside it, the
// two runs in one folder that the lock keeps apart between processes.
TEST_F(OutputWriter, ASecondCreateInThisProcessIsRefusedWhileTheFolderIsOpen) {
  const fs::path run = root_ / "run";
  write_complete_run(run);
  {
    auto first = OutputDirectory::create(run);
    auto traj = first.open_trajectory();
    traj.write(sample_row(0.0, "first"));
    traj.close();
    for (const bool force : {false, true}) {
      try {
        (void)OutputDirectory::create(run, force);
        ADD_FAILURE() << "a second create() was let in, force = " << force;
      } catch (const OutputError& e) {
        EXPECT_EQ(std::string(e.what()), "output directory '" + run.string() +
                                             "' is being written by this process already (a run or a sweep into "
                                             "it that has not finished); wait for it to finish, or choose another "
                                             "folder");
      }
    }
    EXPECT_THROW((void)OutputDirectory::create(run, false, OutputKind::kSweep), OutputError);
    // The first run's files are untouched, and its own reopen (its plot) is
    // let in.
    EXPECT_EQ(read_trajectory_csv(run / "trajectory.csv").at(0).robot, "first");
    auto plot = OutputDirectory::reopen(run);
    plot.write_file("plot.png", "the first run's picture");
    first.write_summary(nlohmann::json::object());
  }
  // Once the first has finished, the folder is free again.
  EXPECT_NO_THROW(write_complete_run(run));
}

}  // namespace
}  // namespace viabot
