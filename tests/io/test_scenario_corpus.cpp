// The corpus of malformed scenarios (issue 4): every file in tests/data/bad/
// must be refused with one ScenarioError whose message matches the pattern on
// its first line ("# expect: REGEX", ECMAScript syntax), names the file and a
// line, and, where the file says "# line: N", points at that line.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <regex>
#include <string>
#include <vector>

#include "viabot/io/scenario.hpp"

namespace viabot::io {
namespace {

namespace fs = std::filesystem;
const fs::path kBad = fs::path(VIABOT_TEST_DATA_DIR) / "bad";

struct Case {
  fs::path path;
  std::string expect;
  int line = 0;  // 0: any line
};

std::vector<Case> corpus() {
  std::vector<Case> cases;
  for (const auto& entry : fs::directory_iterator(kBad)) {
    if (entry.path().extension() != ".yaml") continue;
    Case c;
    c.path = entry.path();
    std::ifstream in(c.path, std::ios::binary);
    std::string first;
    std::getline(in, first);
    const std::string tag = "# expect: ";
    if (first.rfind(tag, 0) == 0) c.expect = first.substr(tag.size());
    std::string second;
    if (std::getline(in, second) && second.rfind("# line: ", 0) == 0) c.line = std::stoi(second.substr(8));
    cases.push_back(c);
  }
  std::sort(cases.begin(), cases.end(), [](const Case& a, const Case& b) { return a.path < b.path; });
  return cases;
}

TEST(ScenarioCorpus, EveryMalformedFileIsRefusedWithItsMessage) {
  const std::vector<Case> cases = corpus();
  ASSERT_GE(cases.size(), 45u) << "the corpus must keep at least 45 cases";
  int checked = 0;
  for (const Case& c : cases) {
    SCOPED_TRACE(c.path.filename().string());
    ASSERT_FALSE(c.expect.empty()) << "first line must be '# expect: REGEX'";
    try {
      (void)load_scenario_file(c.path);
      ADD_FAILURE() << "accepted a malformed scenario";
    } catch (const ScenarioError& e) {
      const std::string what = e.what();
      EXPECT_TRUE(std::regex_search(what, std::regex(c.expect))) << "message: " << what << "\npattern: " << c.expect;
      EXPECT_NE(what.find(c.path.filename().string()), std::string::npos) << what;
      EXPECT_GE(e.line(), 1) << what;
      EXPECT_GE(e.column(), 1) << what;
      EXPECT_TRUE(std::regex_search(what, std::regex(":[0-9]+:[0-9]+: "))) << what;
      EXPECT_EQ(std::count(what.begin(), what.end(), '\n'), 0) << "one message, one line: " << what;
      if (c.line != 0) {
        EXPECT_EQ(e.line(), c.line) << what;
      }
      ++checked;
    } catch (const std::exception& e) {
      ADD_FAILURE() << "threw something other than ScenarioError: " << e.what();
    }
  }
  std::printf("[ corpus ] %d malformed scenarios checked in %s\n", checked, kBad.string().c_str());
}

TEST(ScenarioCorpus, MissingFileIsAnInputError) {
  const fs::path missing = kBad / "does_not_exist.yaml";
  try {
    (void)load_scenario_file(missing);
    FAIL() << "loaded a missing file";
  } catch (const ScenarioError& e) {
    EXPECT_EQ(e.file(), missing.string());
    EXPECT_NE(std::string(e.what()).find("file not found"), std::string::npos) << e.what();
  }
  EXPECT_THROW((void)load_scenario_file(kBad), InputError);  // a directory
}

}  // namespace
}  // namespace viabot::io
