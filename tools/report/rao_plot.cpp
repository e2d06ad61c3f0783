// RAO plots: amplitude and phase against frequency.
#include "tools/report/rao_plot.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

namespace ctvsim::report {

namespace {

// The shade of the frequency bands the database leaves out.
constexpr Rgb kMissingBandColour{0.35, 0.35, 0.35};

}  // namespace

std::vector<XBand> missing_frequency_bands(const std::vector<double>& omega_rad_s) {
  std::vector<XBand> bands;
  if (omega_rad_s.size() < 3) {
    return bands;
  }
  std::vector<double> spacing;
  for (std::size_t k = 1; k < omega_rad_s.size(); ++k) {
    spacing.push_back(omega_rad_s[k] - omega_rad_s[k - 1]);
  }
  std::vector<double> sorted = spacing;
  std::nth_element(sorted.begin(), sorted.begin() + static_cast<std::ptrdiff_t>(sorted.size() / 2), sorted.end());
  const double median = sorted[sorted.size() / 2];
  for (std::size_t k = 0; k < spacing.size(); ++k) {
    if (spacing[k] > kMissingBandSpacingFactor * median) {
      bands.push_back({omega_rad_s[k], omega_rad_s[k + 1]});
    }
  }
  return bands;
}

std::vector<double> masked_phase_deg(const RaoCurve& curve, double peak_amplitude) {
  const double peak = peak_amplitude;
  std::vector<double> phase;
  for (std::size_t k = 0; k < curve.phase_deg.size(); ++k) {
    const bool shown = k < curve.amplitude.size() && std::abs(curve.amplitude[k]) >= kPhaseMaskFraction * peak;
    phase.push_back(shown ? curve.phase_deg[k] : std::nan(""));
  }
  return phase;
}

LineFigure rao_figure(const std::string& title, const std::string& amplitude_label, const std::vector<RaoCurve>& curves,
                      std::optional<double> natural_omega_rad_s) {
  LinePanel amplitude, phase;
  amplitude.title = "Amplitude";
  phase.title = "Phase";
  amplitude.x_label = phase.x_label = "wave frequency omega [rad/s]";
  amplitude.y_label = amplitude_label;
  phase.y_label = "phase [deg]";
  phase.y_min = -180.0;
  phase.y_max = 180.0;
  phase.y_tick_step = 90.0;
  amplitude.y_min = 0.0;
  const std::vector<XBand> gaps = curves.empty() ? std::vector<XBand>{} : missing_frequency_bands(curves.front().omega_rad_s);
  for (LinePanel* panel : {&amplitude, &phase}) {
    if (!curves.empty() && !curves.front().omega_rad_s.empty()) {
      // Both panels span the database's frequencies, however much of the phase is masked.
      panel->x_min = curves.front().omega_rad_s.front();
      panel->x_max = curves.front().omega_rad_s.back();
    }
    panel->x_bands = gaps;
    panel->band_colour = kMissingBandColour;
    panel->band_label = "no frequency in the database";
  }
  // True when the gap from OMEGA_A to OMEGA_B is a missing band (the line is broken across it).
  const auto across_gap = [&gaps](double omega_a, double omega_b) {
    return std::any_of(gaps.begin(), gaps.end(), [&](const XBand& g) { return omega_a <= g.from && omega_b >= g.to; });
  };
  double peak = 0.0;
  for (const RaoCurve& c : curves) {
    for (double v : c.amplitude) {
      if (std::isfinite(v)) peak = std::max(peak, std::abs(v));
    }
  }
  for (std::size_t i = 0; i < curves.size(); ++i) {
    const RaoCurve& c = curves[i];
    const std::vector<double> shown_phase = masked_phase_deg(c, peak);
    LineSeries a{c.label, {}, {}, series_colour(i), 1.5};
    // Break the phase line where it wraps between -180 and 180 deg instead of drawing the jump.
    LineSeries p{c.label, {}, {}, series_colour(i), 1.5};
    for (std::size_t k = 0; k < c.omega_rad_s.size() && k < c.amplitude.size() && k < shown_phase.size(); ++k) {
      const bool gap = k > 0 && across_gap(c.omega_rad_s[k - 1], c.omega_rad_s[k]);
      if (gap) {
        a.x.push_back(std::nan(""));
        a.y.push_back(std::nan(""));
      }
      if (gap || (k > 0 && std::abs(shown_phase[k] - shown_phase[k - 1]) > 180.0)) {
        p.x.push_back(std::nan(""));
        p.y.push_back(std::nan(""));
      }
      a.x.push_back(c.omega_rad_s[k]);
      a.y.push_back(c.amplitude[k]);
      p.x.push_back(c.omega_rad_s[k]);
      p.y.push_back(shown_phase[k]);
    }
    amplitude.series.push_back(a);
    phase.series.push_back(p);
  }
  if (natural_omega_rad_s) {
    const std::string label = fmt::format("natural {:.3g} rad/s", *natural_omega_rad_s);
    amplitude.x_markers.push_back({*natural_omega_rad_s, label});
    phase.x_markers.push_back({*natural_omega_rad_s, ""});
  }
  LineFigure figure;
  figure.title = title;
  figure.panels = {amplitude, phase};
  figure.shared_legend = true;
  figure.width_px = 1000.0;
  figure.panel_height_px = 300.0;
  return figure;
}

void write_rao_plot(const std::string& title, const std::string& amplitude_label, const std::vector<RaoCurve>& curves,
                    std::optional<double> natural_omega_rad_s, const std::filesystem::path& stem) {
  write_line_figure(rao_figure(title, amplitude_label, curves, natural_omega_rad_s), stem);
}

}  // namespace ctvsim::report
