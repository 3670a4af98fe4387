#include <nlohmann/json.hpp>

#include "viabot/io/output_reader.hpp"
#include "viabot/io/output_writer.hpp"
#include "viabot/io/plot.hpp"

namespace viabot {

void plot_output_directory(const std::filesystem::path& dir, const PlotOptions& options, bool force) {
  options.validate();
  OutputDirectory out = OutputDirectory::reopen(dir, force);
  RunOutput run = read_output_directory(dir);
  PlotInput input;
  input.trajectory = std::move(run.trajectory);
  input.sets = std::move(run.sets);
  input.events = std::move(run.events);
  input.overlay = std::move(run.scene);
  for (const char* key : {"title", "scenario"})
    if (input.title.empty() && run.summary && run.summary->is_object() && run.summary->contains(key) &&
        (*run.summary)[key].is_string())
      input.title = (*run.summary)[key].get<std::string>();
  if (input.title.empty()) {
    const auto clean = dir.lexically_normal();
    input.title = (clean.has_filename() ? clean.filename() : clean.parent_path().filename()).string();
  }
  write_plot(out, input, options);
}

}  // namespace viabot
