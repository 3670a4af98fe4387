#pragma once
// Figures of a run, drawn with Cairo as PNG and SVG, in the manner of a
// printed paper figure: white background, equal aspect ratio (one metre is
// the same length on both axes), axes in metres with ticks at 1, 2 or 5 × 10ᵏ,
// a title, and a legend beside the axes listing only what the figure shows.
//
// What is drawn, back to front:
//  - polygon obstacles filled grey, with their safety band; point obstacles
//    as black dots with a dashed safety circle (Sec. 4.3);
//  - patrol routes: the corridor as a pale band, the legs dotted, waypoints
//    as squares numbered in visiting order;
//  - sets (SetSnapshot) as polygons. Soft sets: pale blue fill and blue
//    outline. Hard sets: dark grey outline with hatch marks on the forbidden
//    side. A set with several snapshots (a moving set) is drawn as faint
//    outlines of at most `max_snapshots` snapshots spread over the run, the
//    last one drawn strong. Of an unbounded set only the last snapshot is
//    drawn (earlier ones would be lines across the whole figure), and only
//    its real facets, never the edges of its drawing box (see records.hpp).
//    A polygon that several robots share is drawn once;
//  - the intruder's true path dashed red, its estimates as red crosses with
//    their uncertainty circles;
//  - formation links: thin grey segments leader–follower at sampled instants
//    (the paper's Fig. 6);
//  - trajectories coloured by mode, blue where viable (z0) and orange where
//    not (z1); the first robot drawn thicker, the others with their own
//    marker (+, ×, *, △, ◇ …) repeated along the path; a hollow circle at
//    every start. A fleet (more than 12 robots) is drawn in thin lines
//    without markers, with small starts and one legend row for all;
//  - events (events.csv) as small diamonds at the robot's position, if there
//    are at most `max_events` of them.
// The view box is the union of everything bounded above, with a margin.
// Unbounded sets do not enlarge it.
#include <filesystem>
#include <string>
#include <vector>

#include "viabot/io/records.hpp"

namespace viabot {

class OutputDirectory;

struct PlotInput {
  std::vector<TrajectoryRow> trajectory;  ///< all robots, any order of rows per robot by time
  std::vector<SetSnapshot> sets;
  std::vector<EventRow> events;
  SceneOverlay overlay;
  std::string title;  ///< empty: no title
};

struct PlotOptions {
  double width = 620.0;      ///< figure width [pt, 1/72 in]; the height follows the data
  double png_scale = 3.0;    ///< PNG pixels per point (3.0: 216 dpi)
  int max_snapshots = 12;    ///< faint snapshots drawn per moving set (plus the last)
  int max_events = 40;       ///< events are not drawn when there are more
  int link_samples = 12;     ///< formation links drawn at this many instants

  /// Throws InputError naming the option if a value is out of range
  /// (width in [100, 5000], png_scale in [0.25, 10], counts ≥ 0).
  void validate() const;
};

/// The figure as PNG bytes. Throws IoFailure if Cairo fails.
std::string render_png(const PlotInput& input, const PlotOptions& options = {});
/// The figure as SVG text (starts with "<?xml").
std::string render_svg(const PlotInput& input, const PlotOptions& options = {});

/// Writes plot.png and plot.svg atomically into `dir`.
void write_plot(OutputDirectory& dir, const PlotInput& input, const PlotOptions& options = {});

/// `viabot plot DIR`: reads the folder (read_output_directory, so scene.json
/// when present replaces the scene of sets.json), titles the figure with the
/// summary's "title" or "scenario" string if it has one, else the folder's
/// name, and writes DIR/plot.png and DIR/plot.svg. DIR must be a viabot
/// folder (OutputDirectory::reopen) unless force.
void plot_output_directory(const std::filesystem::path& dir, const PlotOptions& options = {},
                           bool force = false);

}  // namespace viabot
