// One run's slip events drawn for reading (docs/results.md "How slips are counted"): the fender's
// contact height with each event shaded and sized, and the friction ratio |F_t| / N against mu_s, mu_d.
#pragma once

#include <filesystem>
#include <string>

#include "engine/run_result.hpp"
#include "tools/report/plot_files.hpp"

namespace ctvsim::report {

// What the figure counts and shows.
struct SlipEventPlotSpec {
  std::string run_label;                                         // e.g. "Hs 1.75 m, Tp 11.3 s, heading 0 deg, seed 1"
  double slip_threshold_m = 0.3;                                 // events larger than this count for Gamma_f
  double min_stick_s = 0.1;                                      // a stop this long ends an event
  double mu_static = 0.8;                                        // marked on the friction-ratio panel
  double mu_dynamic = 0.6;
  double from_s = 0.0;                                           // shown window (the events are found over
  double to_s = 0.0;                                             // the whole series, as the criteria do)
};

// Writes DIR/STEM.png and .svg: z_c and eta_f over the window, every slip event marked at its start
// with its size (red and shaded when it counts for Gamma_f); below, |F_t| / N with mu_s and mu_d,
// every event shaded. Throws std::invalid_argument for an empty or ragged series or an empty window.
PlotFile write_slip_events_plot(const engine::TimeSeries& series, const SlipEventPlotSpec& spec,
                                const std::filesystem::path& dir, const std::string& stem);

}  // namespace ctvsim::report
