// Fuzz target: the scenario loader (issue 4 §3), on arbitrary bytes.
//
// Property: parse_scenario() either returns a spec or throws ScenarioError;
// nothing else escapes, nothing crashes, hangs or trips a sanitizer. A spec
// it accepts is then built (build_scenario, what `viabot validate` also does),
// which may refuse only with an InputError. External files are never read
// (allow_external_files = false), so the target touches no file system.
//
// Seeds: scenarios/**.yaml and tests/data/good/*.yaml (scripts/fuzz.sh).
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "viabot/app/scenario_builder.hpp"
#include "viabot/core/error.hpp"
#include "viabot/io/scenario.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  viabot::io::LoadOptions options;
  options.allow_external_files = false;
  // Smaller limits than the defaults keep one execution fast; the limits
  // themselves are still checked (and fuzzed through the file's `limits:`,
  // which these overrides take precedence over).
  options.max_robots = 64;
  options.max_facets = 256;
  viabot::io::ScenarioSpec spec;
  try {
    spec = viabot::io::parse_scenario(text, "fuzz.yaml", options);
  } catch (const viabot::io::ScenarioError&) {
    return 0;  // a clean refusal
  }
  try {
    (void)viabot::build_scenario(spec);
  } catch (const viabot::InputError&) {
    // a refusal that only the models and automata can make
  }
  return 0;
}
