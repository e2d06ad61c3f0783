// RAO plots (the paper's Figures 5 and 6): amplitude and phase against frequency, per heading,
// with the natural frequency marked; for `ctvsim hydro rao --plot` and other callers.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "tools/report/line_plot.hpp"

namespace ctvsim::report {

// One RAO curve, e.g. heave at one wave heading.
struct RaoCurve {
  std::string label;                     // legend text, e.g. "heading 0 deg"
  std::vector<double> omega_rad_s;       // wave frequencies
  std::vector<double> amplitude;         // |X| / A in the caller's unit (m/m, deg/m, ...)
  std::vector<double> phase_deg;         // phase relative to the incident elevation
};

// A curve's phase is not drawn where its amplitude is below this fraction of the largest amplitude of
// the figure's curves (every heading of the DOF): the phase of a vanishing response (a node, or a DOF
// the heading hardly excites, as roll in head seas) is numerical noise swinging between -180 and 180 deg.
inline constexpr double kPhaseMaskFraction = 0.01;

// A gap between neighbouring database frequencies wider than this many times their median spacing is
// a band the database does not cover.
inline constexpr double kMissingBandSpacingFactor = 2.0;

// The frequency bands OMEGA_RAD_S (ascending) leaves out: each gap wider than
// kMissingBandSpacingFactor x the median spacing.
std::vector<XBand> missing_frequency_bands(const std::vector<double>& omega_rad_s);

// CURVE's phase, NaN where its amplitude is below kPhaseMaskFraction x PEAK_AMPLITUDE.
std::vector<double> masked_phase_deg(const RaoCurve& curve, double peak_amplitude);

// The two-panel figure (amplitude on top, phase below) of CURVES, with a dashed vertical line at
// NATURAL_OMEGA_RAD_S when given. AMPLITUDE_LABEL names the amplitude axis with its unit. One
// legend below the panels; phases masked (masked_phase_deg); the first curve's missing frequency
// bands shaded grey and the lines broken across them.
LineFigure rao_figure(const std::string& title, const std::string& amplitude_label, const std::vector<RaoCurve>& curves,
                      std::optional<double> natural_omega_rad_s);

// Writes rao_figure(...) to STEM.png and STEM.svg.
void write_rao_plot(const std::string& title, const std::string& amplitude_label, const std::vector<RaoCurve>& curves,
                    std::optional<double> natural_omega_rad_s, const std::filesystem::path& stem);

}  // namespace ctvsim::report
