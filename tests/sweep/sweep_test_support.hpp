#pragma once
// Helpers shared by the sweep tests: temporary folders and small sweeps of
// short Fig. 4 runs.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace viabot::sweep::testing {

// Named with the process id too: two suites running at once (two build
// trees) must not delete each other's folders.
inline std::filesystem::path fresh_dir(const std::string& name) {
  const auto dir =
      std::filesystem::path(::testing::TempDir()) / ("viabot_sweep_" + std::to_string(::getpid()) + "_" + name);
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

inline std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

inline void write_text(const std::filesystem::path& p, const std::string& text) {
  std::ofstream out(p, std::ios::binary);
  out << text;
}

inline std::string fig4_path() { return std::string(VIABOT_SCENARIOS_DIR) + "/paper/fig4_elliptic.yaml"; }

/// A sweep of `runs` 2-second Fig. 4 runs from random starts.
inline std::string small_sweep(int runs, std::uint64_t base_seed = 5) {
  return "scenario: " + fig4_path() + "\nruns: " + std::to_string(runs) + "\nbase_seed: " +
         std::to_string(base_seed) +
         "\nfixed:\n  duration: 2\nparameters:\n"
         "  robots[0].start[0]: {uniform: [-0.8, 0.8]}\n"
         "  robots[0].start[1]: {normal: {mean: 0.3, std: 0.2}}\n"
         "  robots[0].start[2]: {choice: [0, 1.5, 3]}\n";
}

}  // namespace viabot::sweep::testing
