#include "viabot/io/export_format.hpp"

#include <gtest/gtest.h>

#include "test_export_support.hpp"

namespace viabot {
namespace {

std::vector<ExportFormat> parse(std::vector<std::string> items) { return parse_export_formats(items); }

TEST(ExportFormat, ParsesNamesListsAndRepeats) {
  using F = ExportFormat;
  EXPECT_TRUE(parse({}).empty());
  EXPECT_EQ(parse({"mat"}), (std::vector<F>{F::kMat}));
  EXPECT_EQ(parse({"json"}), (std::vector<F>{F::kJson}));
  EXPECT_EQ(parse({"json,mat"}), (std::vector<F>{F::kMat, F::kJson}));
  EXPECT_EQ(parse({"json", "mat", "json"}), (std::vector<F>{F::kMat, F::kJson}));
  EXPECT_EQ(parse({" mat , json "}), (std::vector<F>{F::kMat, F::kJson}));
  EXPECT_STREQ(export_file_name(F::kMat), "trajectory.mat");
  EXPECT_STREQ(export_file_name(F::kJson), "trajectory.json");
}

TEST(ExportFormat, RefusesUnknownAndEmptyNamesSayingWhatIsAllowed) {
  const std::pair<std::string, std::string> cases[] = {
      {"csv", "--format 'csv': unknown format 'csv'"},
      {"mat,JSON", "--format 'mat,JSON': unknown format 'JSON'"},
      {"mat,", "--format 'mat,': empty format name"},
      {"", "--format '': empty format name"},
  };
  for (const auto& [item, start] : cases) {
    SCOPED_TRACE(item);
    try {
      (void)parse({item});
      FAIL() << "no exception";
    } catch (const OutputError& e) {  // an InputError: exit status 2
      EXPECT_EQ(std::string(e.what()),
                start + "; allowed: mat, json (several as a comma list or repeated --format; CSV is always written)");
    }
  }
}

class RunWithFormats : public testing::ScratchDir {};

TEST_F(RunWithFormats, AnUnknownFormatIsRefusedBeforeTheRunStarts) {
  EXPECT_THROW(testing::run_export_scenario(root_ / "run", {"mat", "hdf5"}), OutputError);
  EXPECT_FALSE(std::filesystem::exists(root_ / "run"));
}

TEST_F(RunWithFormats, WritesExactlyTheRunsFiles) {
  testing::run_export_scenario(root_ / "run", {"json", "mat"});
  EXPECT_EQ(listing(root_ / "run"),
            (std::vector<std::string>{".viabot-run", "events.csv", "sets.json", "summary.json", "trajectory.csv",
                                      "trajectory.json", "trajectory.mat"}));
}

// The exports come before summary.json: when one cannot be written (here a
// non-empty folder sits at its name, in a foreign folder written with force,
// so nothing deletes it), the run fails and the folder does not look complete.
TEST_F(RunWithFormats, AFailingExportLeavesNoSummary) {
  std::filesystem::create_directories(root_ / "run" / "trajectory.json" / "keep");
  EXPECT_THROW(testing::run_export_scenario(root_ / "run", {"json"}, /*force=*/true), IoFailure);
  EXPECT_FALSE(std::filesystem::exists(root_ / "run" / "summary.json"));
  for (const auto& name : listing(root_ / "run")) EXPECT_EQ(name.find(".viabot-tmp"), std::string::npos) << name;
  // The folder was the user's: the failed run takes back what it wrote, its
  // marker too (output_writer.hpp, rule 8), and leaves the user's entry.
  EXPECT_EQ(listing(root_ / "run"), std::vector<std::string>{"trajectory.json"});
}

}  // namespace
}  // namespace viabot
