#pragma once
// Sweep files: a scenario plus distributions over its keys, a number of runs
// and a base seed (docs/sweeps.md).
//
// Run k ∈ {0, …, N−1} is a pure function of (sweep file, scenario file, k):
//   seed_k        = counter_draw(base_seed, 0, k)          (SplitMix64, counter_rng.hpp)
//   u_{j,k}       = top 53 bits of counter_draw(base_seed, 1 + j, k) · 2⁻⁵³ ∈ [0, 1)
//   uniform [a,b] : a + (b − a)·u_{j,k}
//   normal (μ,σ)  : μ + σ·z, z the first Box–Muller normal of
//                   counter_normal_pair(base_seed, 1 + j, k)
//   choice [v₀…]  : v_i, i = ⌊n·u_{j,k}⌋ (n ≤ 2⁵³ values, so every i is reached)
//   grid [v₀…]    : grids are crossed; run k is in cell c = ⌊k / repeats⌋, the
//                   cell written in mixed radix with the last grid varying fastest.
// j is the parameter's position in the file. No std::*_distribution is used,
// and nothing depends on which thread, shard or MPI rank computes run k.
//
// A run's scenario is the scenario's YAML tree with every `fixed:` value and
// every drawn value written at its key path, and `seed: seed_k`; the text is
// re-parsed by io::parse_scenario, so every run gets the loader's full
// validation. A run whose draw makes the scenario invalid is a failed run,
// not an invalid sweep.
#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "viabot/io/scenario.hpp"

namespace viabot::sweep {

/// A sweep file is invalid: "FILE:LINE:COLUMN: message".
class SweepError : public InputError {
 public:
  using InputError::InputError;
};

struct UniformDistribution {
  double lo = 0.0, hi = 0.0;  ///< lo ≤ hi, finite
};
struct NormalDistribution {
  double mean = 0.0, std = 0.0;  ///< std ≥ 0, finite
};
/// One of the values, equally likely. Values are YAML scalars, kept as written.
struct ChoiceDistribution {
  std::vector<std::string> values;  ///< ≥ 1
};
/// Every value, crossed with the other grids.
struct GridValues {
  std::vector<std::string> values;  ///< ≥ 1
};
using Distribution = std::variant<UniformDistribution, NormalDistribution, ChoiceDistribution, GridValues>;

/// One step of a key path: a mapping key or a sequence index.
struct KeyStep {
  std::string key;  ///< empty for an index step
  std::int64_t index = -1;
};

/// `robots[0].start[0]` → {robots}, {[0]}, {start}, {[0]}. Throws SweepError
/// (without location) for a malformed path.
std::vector<KeyStep> parse_key_path(std::string_view path);

struct Parameter {
  std::string path;             ///< as written, e.g. "robots[0].start[0]"
  std::vector<KeyStep> steps;
  Distribution distribution;
};

struct FixedValue {
  std::string path;
  std::vector<KeyStep> steps;
  std::string value;  ///< YAML scalar as written
};

struct SweepSpec {
  std::string sweep_name;     ///< file name of the sweep (no directory), for messages
  std::string scenario_name;  ///< file name of the scenario (no directory)
  std::filesystem::path scenario_directory;  ///< for the scenario's relative files
  std::string sweep_text;     ///< the sweep file, verbatim
  std::string scenario_text;  ///< the scenario file, verbatim
  std::int64_t runs = 0;      ///< N ≥ 1
  std::int64_t repeats = 1;   ///< runs per grid cell
  std::uint64_t base_seed = 0;
  std::vector<Parameter> parameters;  ///< file order
  std::vector<FixedValue> fixed;      ///< file order
  io::LoadOptions load_options;       ///< limits for every run's scenario
  /// 64-bit FNV-1a of the two texts: a sweep folder belongs to exactly one
  /// sweep (resume and merge check it).
  std::uint64_t identity = 0;

  /// The product of the grids' sizes (1 without grids).
  std::int64_t grid_cells() const;
};

/// Reads the sweep file and the scenario it names (relative to the sweep
/// file). Throws SweepError naming the file, line and key.
SweepSpec load_sweep_file(const std::filesystem::path& path, const io::LoadOptions& options = {});

/// The same from texts (used by merge and replay, which read the copies a
/// sweep folder keeps).
SweepSpec parse_sweep(std::string_view sweep_text, const std::string& sweep_name, std::string_view scenario_text,
                      const std::string& scenario_name, const std::filesystem::path& scenario_directory,
                      const io::LoadOptions& options = {});

/// seed_k (see the header comment).
std::uint64_t run_seed(std::uint64_t base_seed, std::int64_t run);

/// The drawn values of run k, one per parameter, as YAML scalars (numbers in
/// the shortest form that reads back bit for bit; choices as written).
std::vector<std::string> draw_parameters(const SweepSpec& spec, std::int64_t run);

/// Run k's scenario text (the edited tree, emitted).
std::string run_scenario_text(const SweepSpec& spec, std::int64_t run);

/// Run k's validated scenario. Throws io::ScenarioError (file named
/// "SCENARIO [run k]") when the drawn values make it invalid.
io::ScenarioSpec run_scenario_spec(const SweepSpec& spec, std::int64_t run);

/// 64-bit FNV-1a, continued from `h`.
std::uint64_t fnv1a64(std::string_view bytes, std::uint64_t h = 0xcbf29ce484222325ull);

}  // namespace viabot::sweep
