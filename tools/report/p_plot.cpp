// P-plots: polar panels of a criterion's statistics over the wave heading.
#include "tools/report/p_plot.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <numeric>

#include <fmt/format.h>

#include "tools/report/plot_canvas.hpp"

namespace ctvsim::report {

namespace {

constexpr double kTitle_px = 40.0;
constexpr double kLegend_px = 40.0;
constexpr double kFont_px = 12.0;
constexpr double kDegree = std::numbers::pi / 180.0;

// Screen position of (heading, radius) about the centre (cx, cy): 0 deg up, clockwise.
struct Polar {
  double cx, cy, scale_px;  // centre (px) and px per displayed unit
  // Screen x of (heading, radius).
  double x(double heading_deg, double r) const { return cx + r * scale_px * std::sin(heading_deg * kDegree); }
  // Screen y of (heading, radius).
  double y(double heading_deg, double r) const { return cy - r * scale_px * std::cos(heading_deg * kDegree); }
};

// One heading's displayed values.
struct Spoke {
  double heading_deg, mean, std, p10, p90, min, max;
};

// The panel's headings with displayed statistics, sorted by heading, skipping headings without runs.
std::vector<Spoke> spokes_of(const PolarPanel& panel) {
  std::vector<Spoke> spokes;
  for (std::size_t i = 0; i < panel.heading_deg.size() && i < panel.stats.size(); ++i) {
    const SampleStatistics& s = panel.stats[i];
    if (s.n == 0) {
      continue;
    }
    const double f = panel.display_factor;
    spokes.push_back({panel.heading_deg[i], f * s.mean, std::isfinite(s.std) ? f * s.std : 0.0, f * s.p10,
                      f * s.p90, f * s.min, f * s.max});
  }
  std::sort(spokes.begin(), spokes.end(), [](const Spoke& a, const Spoke& b) { return a.heading_deg < b.heading_deg; });
  return spokes;
}

// The radii VALUE(spoke) along the spokes, as radial_polyline samples.
template <class Value>
std::vector<std::pair<double, double>> spoke_polyline(const std::vector<Spoke>& spokes, bool wrap, Value value) {
  std::vector<double> headings, radii;
  for (const Spoke& s : spokes) {
    headings.push_back(s.heading_deg);
    radii.push_back(value(s));
  }
  return radial_polyline(headings, radii, wrap);
}

// Fills the band between radii inner(i) and outer(i) along the sorted spokes (radial_polyline).
template <class Inner, class Outer>
void fill_band(cairo_t* cr, const Polar& polar, const std::vector<Spoke>& spokes, bool wrap, Inner inner, Outer outer) {
  if (spokes.size() < 2) {
    return;
  }
  const auto path_out = spoke_polyline(spokes, wrap, outer);
  const auto path_in = spoke_polyline(spokes, wrap, inner);
  cairo_new_path(cr);
  for (const auto& [h, r] : path_out) {
    cairo_line_to(cr, polar.x(h, std::max(r, 0.0)), polar.y(h, std::max(r, 0.0)));
  }
  if (wrap) {
    cairo_close_path(cr);
    cairo_new_sub_path(cr);
  }
  for (auto it = path_in.rbegin(); it != path_in.rend(); ++it) {
    cairo_line_to(cr, polar.x(it->first, std::max(it->second, 0.0)), polar.y(it->first, std::max(it->second, 0.0)));
  }
  cairo_close_path(cr);
  cairo_set_fill_rule(cr, CAIRO_FILL_RULE_EVEN_ODD);
  cairo_fill(cr);
  cairo_set_fill_rule(cr, CAIRO_FILL_RULE_WINDING);
}

// Draws one polar panel in the box (left, top, width, height).
void draw_panel(cairo_t* cr, const PolarPanel& panel, bool half_disc, double left, double top, double width,
                double height) {
  const std::vector<Spoke> spokes = spokes_of(panel);
  set_colour(cr, colours::kText);
  draw_text(cr, panel.title, left + 0.5 * width, top + 4.0, 14.0, 0.5, 0.0, 0.0, true);

  const bool has_limit = panel.limit.has_value();
  const double limit = has_limit ? panel.limit.value_or(0.0) * panel.display_factor : 0.0;
  const double r_max = p_plot_radial_max(panel);
  const std::vector<double> ticks = nice_ticks(0.0, r_max, 4);
  const double step = ticks.size() > 1 ? ticks[1] - ticks[0] : r_max;

  const double body_top = top + 30.0;
  const double body_height = height - 30.0;
  const double radius_px = half_disc ? std::min(body_height / 2.0 - 26.0, width - 80.0)
                                     : std::min(body_height, width) / 2.0 - 30.0;
  const Polar polar{half_disc ? left + 0.5 * (width - radius_px) : left + 0.5 * width, body_top + 0.5 * body_height,
                    radius_px / r_max};
  const double from_deg = 0.0;
  const double to_deg = half_disc ? 180.0 : 360.0;
  auto arc = [&](double r) {
    cairo_new_path(cr);
    for (int j = 0; j <= 180; ++j) {
      const double h = from_deg + (to_deg - from_deg) * j / 180.0;
      cairo_line_to(cr, polar.x(h, r), polar.y(h, r));
    }
  };

  // Grid: circles at the ticks (labelled off the data spokes), a spoke at each heading with its label.
  const double label_deg = tick_label_heading(panel.heading_deg, half_disc);
  const double label_sin = std::sin(label_deg * kDegree);
  cairo_set_line_width(cr, 1.0);
  for (double r = step; r <= r_max + 1e-9 * step; r += step) {
    set_colour(cr, colours::kGrid);
    arc(r);
    cairo_stroke(cr);
    set_colour(cr, colours::kText);
    draw_text(cr, tick_label(r, step), polar.x(label_deg, r), polar.y(label_deg, r), kFont_px - 1.0,
              label_sin >= 0.0 ? 0.0 : 1.0, 0.5);
  }
  std::vector<double> grid = panel.heading_deg;
  std::sort(grid.begin(), grid.end());
  grid.erase(std::unique(grid.begin(), grid.end()), grid.end());
  for (double h : grid) {
    set_colour(cr, colours::kGrid);
    cairo_move_to(cr, polar.cx, polar.cy);
    cairo_line_to(cr, polar.x(h, r_max), polar.y(h, r_max));
    cairo_stroke(cr);
    set_colour(cr, colours::kText);
    const double s = std::sin(h * kDegree);
    draw_text(cr, fmt::format("{:g}°", h), polar.x(h, r_max) + 14.0 * s, polar.y(h, r_max) - 12.0 * std::cos(h * kDegree),
              kFont_px, 0.5 - 0.5 * s, 0.5);
  }
  set_colour(cr, colours::kBlack);
  arc(r_max);
  cairo_stroke(cr);

  const bool wrap = !half_disc && spokes.size() > 2;
  set_colour(cr, colours::kOrange, 0.55);
  fill_band(cr, polar, spokes, wrap, [](const Spoke& s) { return s.p10; }, [](const Spoke& s) { return s.mean; });
  set_colour(cr, colours::kBlue, 0.45);
  fill_band(cr, polar, spokes, wrap, [](const Spoke& s) { return s.mean; }, [](const Spoke& s) { return s.p90; });

  // The mean along the headings, on the bands' interpolation.
  set_colour(cr, colours::kBlack);
  cairo_set_line_width(cr, 1.2);
  cairo_new_path(cr);
  for (const auto& [h, r] : spoke_polyline(spokes, wrap, [](const Spoke& s) { return s.mean; })) {
    cairo_line_to(cr, polar.x(h, std::max(r, 0.0)), polar.y(h, std::max(r, 0.0)));
  }
  if (wrap) {
    cairo_close_path(cr);
  }
  cairo_stroke(cr);

  // Per heading: red min-max segment, black std bar with end ticks, a dot at the mean.
  for (const Spoke& s : spokes) {
    const double c = std::cos(s.heading_deg * kDegree);
    const double sn = std::sin(s.heading_deg * kDegree);
    set_colour(cr, colours::kRed);
    cairo_set_line_width(cr, 1.6);
    cairo_move_to(cr, polar.x(s.heading_deg, std::max(s.min, 0.0)), polar.y(s.heading_deg, std::max(s.min, 0.0)));
    cairo_line_to(cr, polar.x(s.heading_deg, s.max), polar.y(s.heading_deg, s.max));
    cairo_stroke(cr);
    const double lo = std::max(s.mean - s.std, 0.0);
    const double hi = s.mean + s.std;
    set_colour(cr, colours::kBlack);
    cairo_set_line_width(cr, 3.0);
    cairo_move_to(cr, polar.x(s.heading_deg, lo), polar.y(s.heading_deg, lo));
    cairo_line_to(cr, polar.x(s.heading_deg, hi), polar.y(s.heading_deg, hi));
    cairo_stroke(cr);
    cairo_set_line_width(cr, 1.5);
    for (double r : {lo, hi}) {
      cairo_move_to(cr, polar.x(s.heading_deg, r) - 5.0 * c, polar.y(s.heading_deg, r) - 5.0 * sn);
      cairo_line_to(cr, polar.x(s.heading_deg, r) + 5.0 * c, polar.y(s.heading_deg, r) + 5.0 * sn);
      cairo_stroke(cr);
    }
    cairo_arc(cr, polar.x(s.heading_deg, s.mean), polar.y(s.heading_deg, s.mean), 3.0, 0.0, 2.0 * std::numbers::pi);
    cairo_fill(cr);
  }

  // The limit.
  if (has_limit) {
    set_colour(cr, colours::kBlack);
    const double dash[] = {7.0, 5.0};
    cairo_set_dash(cr, dash, 2, 0.0);
    cairo_set_line_width(cr, 1.5);
    arc(limit);
    cairo_stroke(cr);
    cairo_set_dash(cr, nullptr, 0, 0.0);
    const std::string note = fmt::format("limit {:g} {}", limit, panel.unit);
    draw_text(cr, note, left + width - 6.0, top + height - 4.0, kFont_px, 1.0, 1.0);
  }
  if (spokes.empty()) {
    set_colour(cr, colours::kText);
    draw_text(cr, "no successful runs", polar.cx, polar.cy, kFont_px, 0.5, 0.5);
  }
}

// Draws the legend of the P-plot's symbols along the bottom.
void draw_legend(cairo_t* cr, double width_px, double y) {
  struct Item {
    const char* label;
    Rgb colour;
    double alpha;
    int kind;  // 0 patch, 1 thick bar, 2 line, 3 dashed line
  };
  const Item items[] = {{"p10 to mean", colours::kOrange, 0.55, 0},
                        {"mean to p90", colours::kBlue, 0.45, 0},
                        {"mean", colours::kBlack, 1.0, 2},
                        {"mean ± std", colours::kBlack, 1.0, 1},
                        {"min to max", colours::kRed, 1.0, 2},
                        {"limit", colours::kBlack, 1.0, 3}};
  double total = 0.0;
  for (const Item& item : items) {
    total += 34.0 + text_width(cr, item.label, kFont_px) + 22.0;
  }
  double x = 0.5 * (width_px - total);
  for (const Item& item : items) {
    set_colour(cr, item.colour, item.alpha);
    if (item.kind == 0) {
      cairo_rectangle(cr, x, y - 6.0, 26.0, 12.0);
      cairo_fill(cr);
    } else {
      const double dash[] = {6.0, 4.0};
      if (item.kind == 3) {
        cairo_set_dash(cr, dash, 2, 0.0);
      }
      cairo_set_line_width(cr, item.kind == 1 ? 3.0 : 1.6);
      cairo_move_to(cr, x, y);
      cairo_line_to(cr, x + 26.0, y);
      cairo_stroke(cr);
      cairo_set_dash(cr, nullptr, 0, 0.0);
    }
    set_colour(cr, colours::kText);
    draw_text(cr, item.label, x + 32.0, y, kFont_px, 0.0, 0.5);
    x += 34.0 + text_width(cr, item.label, kFont_px) + 22.0;
  }
}

}  // namespace

std::vector<std::pair<double, double>> radial_polyline(const std::vector<double>& heading_deg,
                                                       const std::vector<double>& radius, bool wrap) {
  constexpr int kSamplesPerGap = 12;
  std::vector<std::pair<double, double>> path;
  const std::size_t n = std::min(heading_deg.size(), radius.size());
  if (n == 0) {
    return path;
  }
  const std::size_t gaps = wrap ? n : n - 1;
  for (std::size_t k = 0; k < gaps; ++k) {
    const std::size_t next = (k + 1) % n;
    const double span = wrap && next == 0 ? heading_deg[0] + 360.0 - heading_deg[k] : heading_deg[next] - heading_deg[k];
    for (int j = 0; j < kSamplesPerGap; ++j) {
      const double u = j / static_cast<double>(kSamplesPerGap);
      path.emplace_back(heading_deg[k] + u * span, radius[k] + u * (radius[next] - radius[k]));
    }
  }
  if (!wrap) {
    path.emplace_back(heading_deg[n - 1], radius[n - 1]);
  }
  return path;
}

double p_plot_radial_max(const PolarPanel& panel) {
  double reach = 0.0;
  for (const Spoke& s : spokes_of(panel)) {
    reach = std::max({reach, s.max, s.p90, s.mean + s.std});
  }
  if (panel.limit) {
    reach = std::max(reach, *panel.limit * panel.display_factor);
  }
  if (!(reach > 0.0)) {
    reach = 1.0;
  }
  const std::vector<double> ticks = nice_ticks(0.0, reach, 4);
  const double step = ticks.size() > 1 ? ticks[1] - ticks[0] : reach;
  return std::ceil(reach / step - 1e-9) * step;
}

double tick_label_heading(std::vector<double> heading_deg, bool half_disc) {
  for (double& h : heading_deg) {
    h = std::fmod(std::fmod(h, 360.0) + 360.0, 360.0);
  }
  std::sort(heading_deg.begin(), heading_deg.end());
  heading_deg.erase(std::unique(heading_deg.begin(), heading_deg.end()), heading_deg.end());
  if (half_disc) {
    heading_deg.insert(heading_deg.begin(), 0.0);  // the disc's edges bound its gaps
    heading_deg.push_back(180.0);
  } else if (heading_deg.empty()) {
    return 45.0;
  } else {
    heading_deg.push_back(heading_deg.front() + 360.0);  // the gap across 0 deg
  }
  double best_from = 0.0, best_gap = -1.0;
  for (std::size_t k = 0; k + 1 < heading_deg.size(); ++k) {
    const double gap = heading_deg[k + 1] - heading_deg[k];
    if (gap > best_gap + 1e-9) {
      best_gap = gap;
      best_from = heading_deg[k];
    }
  }
  return std::fmod(best_from + 0.5 * best_gap, 360.0);
}

bool p_plot_half_disc(const std::vector<PolarPanel>& panels) {
  for (const PolarPanel& p : panels) {
    for (double h : p.heading_deg) {
      if (h < 0.0 || h > 180.0) {
        return false;
      }
    }
  }
  return true;
}

double p_plot_width(std::size_t panel_count, bool half_disc) {
  return static_cast<double>(std::max<std::size_t>(panel_count, 1)) * (half_disc ? 380.0 : 440.0);
}

double p_plot_height(bool half_disc) { return kTitle_px + kLegend_px + (half_disc ? 600.0 : 440.0); }

void draw_p_plot(cairo_t* cr, const std::string& title, const std::vector<PolarPanel>& panels, double width_px,
                 double height_px) {
  const bool half_disc = p_plot_half_disc(panels);
  set_colour(cr, colours::kText);
  draw_text(cr, title, 0.5 * width_px, 12.0, 15.0, 0.5, 0.0, 0.0, true);
  const double panel_width = width_px / static_cast<double>(std::max<std::size_t>(panels.size(), 1));
  for (std::size_t i = 0; i < panels.size(); ++i) {
    draw_panel(cr, panels[i], half_disc, static_cast<double>(i) * panel_width, kTitle_px, panel_width,
               height_px - kTitle_px - kLegend_px);
  }
  draw_legend(cr, width_px, height_px - 0.5 * kLegend_px);
}

void write_p_plot(const std::string& title, const std::vector<PolarPanel>& panels, const std::filesystem::path& stem) {
  const bool half_disc = p_plot_half_disc(panels);
  write_png_and_svg(stem, p_plot_width(panels.size(), half_disc), p_plot_height(half_disc),
                    [&](cairo_t* cr, double w, double h) { draw_p_plot(cr, title, panels, w, h); });
}

}  // namespace ctvsim::report
