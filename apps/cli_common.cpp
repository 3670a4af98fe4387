#include <iostream>

#include "commands.hpp"
#include "whole_number_option.hpp"

namespace viabot::cli {

void LimitOptions::add_to(CLI::App& app) {
  // Any whole number gets through to the loader, which says what range each
  // limit allows (the same message as for the scenario's `limits`).
  const CLI::Validator limit = whole_number(INT64_MIN, INT64_MAX);
  app.add_option("--max-samples", max_samples,
                 "Largest robots x samples a run may have (default 5e7); raise it for bigger runs")
      ->transform(limit)
      ->group("Limits");
  app.add_option("--max-robots", max_robots, "Largest number of robots (default 10000)")
      ->transform(limit)
      ->group("Limits");
  app.add_option("--max-facets", max_facets, "Largest number of facets of one set (default 4096)")
      ->transform(limit)
      ->group("Limits");
  app.add_option("--max-output-bytes", max_output_bytes, "Largest estimated output size (default 1e10 bytes)")
      ->transform(limit)
      ->group("Limits");
}

io::LoadOptions LimitOptions::load_options() const {
  io::LoadOptions o;
  o.max_samples = max_samples;
  o.max_robots = max_robots;
  o.max_facets = max_facets;
  o.max_output_bytes = max_output_bytes;
  return o;
}

void RecordOptions::add_to(CLI::App& app) {
  app.add_option("--record-every", every,
                 "Write trajectory.csv rows every K-th sample (and the last); counters stay exact")
      ->transform(whole_number(1, INT64_MAX));
  app.add_flag("--no-trajectory", none, "Write no trajectory rows; counters stay exact");
}

void RecordOptions::apply_to(io::LoadOptions& load) const {
  load.record_every = every;
  load.trajectory = !none;
}

void print_warnings(const io::ScenarioSpec& spec) {
  for (const auto& w : spec.warnings) std::cerr << "viabot: " << w.to_string() << "\n";
}

}  // namespace viabot::cli
