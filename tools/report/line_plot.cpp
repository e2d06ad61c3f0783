// A reusable line plot drawn with cairo.
#include "tools/report/line_plot.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace ctvsim::report {

namespace {

constexpr double kTitleHeight_px = 36.0;
constexpr double kFont_px = 12.0;
constexpr double kBandAlpha = 0.22;  // opacity of the shaded x bands and their legend patch

// Data range [low, high] along one axis.
struct Range {
  double low = std::numeric_limits<double>::infinity();
  double high = -std::numeric_limits<double>::infinity();
  // Widens the range to hold V (non-finite values are ignored).
  void include(double v) {
    if (std::isfinite(v)) {
      low = std::min(low, v);
      high = std::max(high, v);
    }
  }
  // True while no value has been included.
  bool empty() const { return !(high >= low); }
};

// The panel's axis ranges: the data and markers, padded in y, overridden by fixed limits.
void panel_ranges(const LinePanel& p, Range& x, Range& y) {
  for (const LineSeries& s : p.series) {
    for (std::size_t i = 0; i < s.x.size() && i < s.y.size(); ++i) {
      if (std::isfinite(s.x[i]) && std::isfinite(s.y[i])) {
        x.include(s.x[i]);
        y.include(s.y[i]);
      }
    }
  }
  for (const XMarker& m : p.x_markers) x.include(m.x);
  for (const YMarker& m : p.y_markers) y.include(m.y);
  if (x.empty()) x = Range{0.0, 1.0};
  if (y.empty()) y = Range{0.0, 1.0};
  if (x.high == x.low) {
    x.low -= 0.5;
    x.high += 0.5;
  }
  const double pad = y.high > y.low ? 0.05 * (y.high - y.low) : std::max(0.5 * std::abs(y.high), 0.5);
  y.low -= pad;
  y.high += pad;
  if (p.x_min) x.low = *p.x_min;
  if (p.x_max) x.high = *p.x_max;
  if (p.y_min) y.low = *p.y_min;
  if (p.y_max) y.high = *p.y_max;
  // A fixed limit beyond the data (e.g. x from 1 when there is no run) must not leave an empty range.
  if (!(x.high > x.low)) x.high = x.low + 1.0;
  if (!(y.high > y.low)) y.high = y.low + 1.0;
}

// Draws the legend symbol of S (a short line) from (x, y) to (x + 22, y).
void draw_legend_symbol(cairo_t* cr, const LineSeries& s, double x, double y) {
  const double dash[] = {6.0, 4.0};
  set_colour(cr, s.colour);
  cairo_set_line_width(cr, std::max(2.0, s.width_px));
  if (s.dashed) {
    cairo_set_dash(cr, dash, 2, 0.0);
  }
  cairo_move_to(cr, x, y);
  cairo_line_to(cr, x + 22.0, y);
  cairo_stroke(cr);
  cairo_set_dash(cr, nullptr, 0, 0.0);
}

// The symbol of ENTRY at (x, y): its series' line, or a band patch.
void draw_legend_entry_symbol(cairo_t* cr, const LegendEntry& entry, double x, double y) {
  if (entry.series != nullptr) {
    draw_legend_symbol(cr, *entry.series, x, y);
    return;
  }
  set_colour(cr, entry.band_colour, kBandAlpha);
  cairo_rectangle(cr, x, y - 6.0, 22.0, 12.0);
  cairo_fill(cr);
}

// Rows of the shared legend of FIGURE laid out over WIDTH px.
std::vector<std::vector<LegendEntry>> shared_legend_rows(cairo_t* cr, const LineFigure& figure, double width) {
  std::vector<std::vector<LegendEntry>> rows;
  if (!figure.shared_legend) {
    return rows;
  }
  double used = width;
  for (const LegendEntry& entry : shared_legend_entries(figure)) {
    const double item = 30.0 + text_width(cr, entry.label, kFont_px) + 20.0;
    if (used + item > width - 40.0) {
      rows.emplace_back();
      used = 0.0;
    }
    rows.back().push_back(entry);
    used += item;
  }
  return rows;
}

// Draws one panel in the box (left, top, width, height); its legend at its right unless SHARED.
void draw_panel(cairo_t* cr, const LinePanel& p, bool shared, double left, double top, double width, double height) {
  std::vector<const LineSeries*> legend;
  double legend_width = 0.0;
  for (const LineSeries& s : p.series) {
    if (!s.label.empty() && !shared) {
      legend.push_back(&s);
      legend_width = std::max(legend_width, text_width(cr, s.label, kFont_px) + 34.0);
    }
  }
  // Plot area inside the panel: room for tick labels, axis labels, title and legend.
  const double x0 = left + 70.0;
  const double x1 = left + width - 16.0 - (legend.empty() ? 0.0 : legend_width + 8.0);
  const double y0 = top + (p.title.empty() ? 12.0 : 28.0);
  const double y1 = top + height - 46.0;
  Range xr, yr;
  panel_ranges(p, xr, yr);
  auto px = [&](double x) { return x0 + (x - xr.low) / (xr.high - xr.low) * (x1 - x0); };
  auto py = [&](double y) { return y1 - (y - yr.low) / (yr.high - yr.low) * (y1 - y0); };
  // Axis-parallel lines sit on pixel centres so that they stay crisp one pixel wide.
  auto snap = [](double v) { return std::floor(v) + 0.5; };

  if (!p.title.empty()) {
    set_colour(cr, colours::kText);
    draw_text(cr, p.title, 0.5 * (x0 + x1), top + 8.0, 13.0, 0.5, 0.0, 0.0, true);
  }
  // Shaded bands, then grid and ticks.
  cairo_save(cr);
  cairo_rectangle(cr, x0, y0, x1 - x0, y1 - y0);
  cairo_clip(cr);
  set_colour(cr, p.band_colour, kBandAlpha);
  for (const XBand& b : p.x_bands) {
    cairo_rectangle(cr, px(b.from), y0, px(b.to) - px(b.from), y1 - y0);
  }
  cairo_fill(cr);
  cairo_restore(cr);

  cairo_set_line_width(cr, 1.0);
  const std::vector<double> xt = nice_ticks(xr.low, xr.high, 8);
  std::vector<double> yt;
  if (p.y_tick_step && *p.y_tick_step > 0.0) {
    for (double v = std::ceil(yr.low / *p.y_tick_step - 1e-9) * *p.y_tick_step; v <= yr.high + 1e-9; v += *p.y_tick_step) {
      yt.push_back(v);
    }
  } else {
    yt = nice_ticks(yr.low, yr.high, 6);
  }
  const double x_step = xt.size() > 1 ? xt[1] - xt[0] : 1.0;
  const double y_step = yt.size() > 1 ? yt[1] - yt[0] : 1.0;
  for (double v : xt) {
    set_colour(cr, colours::kGrid);
    cairo_move_to(cr, snap(px(v)), y0);
    cairo_line_to(cr, snap(px(v)), y1);
    cairo_stroke(cr);
    set_colour(cr, colours::kText);
    draw_text(cr, tick_label(v, x_step), px(v), y1 + 6.0, kFont_px, 0.5, 0.0);
  }
  for (double v : yt) {
    set_colour(cr, colours::kGrid);
    cairo_move_to(cr, x0, snap(py(v)));
    cairo_line_to(cr, x1, snap(py(v)));
    cairo_stroke(cr);
    set_colour(cr, colours::kText);
    draw_text(cr, tick_label(v, y_step), x0 - 6.0, py(v), kFont_px, 1.0, 0.5);
  }
  set_colour(cr, colours::kText);
  draw_text(cr, p.x_label, 0.5 * (x0 + x1), y1 + 26.0, kFont_px, 0.5, 0.0);
  draw_text(cr, p.y_label, left + 14.0, 0.5 * (y0 + y1), kFont_px, 0.5, 0.5, -std::numbers::pi / 2.0);

  // Series and markers, clipped to the plot area.
  cairo_save(cr);
  cairo_rectangle(cr, x0, y0, x1 - x0, y1 - y0);
  cairo_clip(cr);
  const double dash[] = {6.0, 4.0};
  for (const XMarker& m : p.x_markers) {
    set_colour(cr, m.colour);
    cairo_set_dash(cr, dash, 2, 0.0);
    cairo_move_to(cr, snap(px(m.x)), y0);
    cairo_line_to(cr, snap(px(m.x)), y1);
    cairo_stroke(cr);
    cairo_set_dash(cr, nullptr, 0, 0.0);
    if (!m.label.empty()) {
      draw_text(cr, m.label, px(m.x) + 4.0, y0 + 4.0, kFont_px - 1.0, 0.0, 0.0);
    }
  }
  for (const YMarker& m : p.y_markers) {
    set_colour(cr, m.colour);
    cairo_set_dash(cr, dash, 2, 0.0);
    cairo_move_to(cr, x0, snap(py(m.y)));
    cairo_line_to(cr, x1, snap(py(m.y)));
    cairo_stroke(cr);
    cairo_set_dash(cr, nullptr, 0, 0.0);
    if (!m.label.empty()) {
      draw_text(cr, m.label, x1 - 4.0, py(m.y) - 4.0, kFont_px - 1.0, 1.0, 1.0);
    }
  }
  for (const LineSeries& s : p.series) {
    set_colour(cr, s.colour);
    cairo_set_line_width(cr, s.width_px);
    cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
    if (s.dashed) {
      cairo_set_dash(cr, dash, 2, 0.0);
    }
    bool drawing = false;
    for (std::size_t i = 0; i < s.x.size() && i < s.y.size(); ++i) {
      if (!std::isfinite(s.x[i]) || !std::isfinite(s.y[i])) {
        drawing = false;
        continue;
      }
      if (drawing) {
        cairo_line_to(cr, px(s.x[i]), py(s.y[i]));
      } else {
        cairo_move_to(cr, px(s.x[i]), py(s.y[i]));
        drawing = true;
      }
    }
    cairo_stroke(cr);
    cairo_set_dash(cr, nullptr, 0, 0.0);
    if (s.markers) {
      for (std::size_t i = 0; i < s.x.size() && i < s.y.size(); ++i) {
        if (std::isfinite(s.x[i]) && std::isfinite(s.y[i])) {
          cairo_arc(cr, px(s.x[i]), py(s.y[i]), 2.0 + s.width_px, 0.0, 2.0 * std::numbers::pi);
          cairo_fill(cr);
        }
      }
    }
  }
  cairo_restore(cr);

  set_colour(cr, colours::kBlack);
  cairo_set_line_width(cr, 1.0);
  cairo_rectangle(cr, x0, y0, x1 - x0, y1 - y0);
  cairo_stroke(cr);

  // Legend at the right of the plot area.
  double ly = y0 + 4.0;
  for (const LineSeries* s : legend) {
    draw_legend_symbol(cr, *s, x1 + 10.0, ly + 6.0);
    set_colour(cr, colours::kText);
    draw_text(cr, s->label, x1 + 38.0, ly + 6.0, kFont_px, 0.0, 0.5);
    ly += 18.0;
  }
}

// Height of the shared legend's rows (0 without one); needs a context to measure the labels.
double shared_legend_height(const LineFigure& figure) {
  if (!figure.shared_legend) {
    return 0.0;
  }
  cairo_surface_t* scratch = cairo_image_surface_create(CAIRO_FORMAT_ARGB32, 1, 1);
  cairo_t* cr = cairo_create(scratch);
  const auto rows = shared_legend_rows(cr, figure, figure.width_px);
  cairo_destroy(cr);
  cairo_surface_destroy(scratch);
  return rows.empty() ? 0.0 : 12.0 + 20.0 * static_cast<double>(rows.size());
}

}  // namespace

std::vector<LegendEntry> shared_legend_entries(const LineFigure& figure) {
  std::vector<LegendEntry> entries;
  const auto listed = [&entries](const std::string& label) {
    return std::any_of(entries.begin(), entries.end(), [&](const LegendEntry& e) { return e.label == label; });
  };
  for (const LinePanel& panel : figure.panels) {
    if (!panel.x_bands.empty() && !panel.band_label.empty() && !listed(panel.band_label)) {
      entries.push_back({panel.band_label, nullptr, panel.band_colour});
    }
    for (const LineSeries& s : panel.series) {
      if (!s.label.empty() && !listed(s.label)) {
        entries.push_back({s.label, &s, {}});
      }
    }
  }
  return entries;
}

double line_figure_height(const LineFigure& figure) {
  const int columns = std::max(figure.columns, 1);
  const auto rows = (static_cast<int>(figure.panels.size()) + columns - 1) / columns;
  return (figure.title.empty() ? 8.0 : kTitleHeight_px) + rows * figure.panel_height_px + shared_legend_height(figure);
}

void draw_line_figure(cairo_t* cr, const LineFigure& figure, double width_px) {
  const int columns = std::max(figure.columns, 1);
  const double top = figure.title.empty() ? 8.0 : kTitleHeight_px;
  if (!figure.title.empty()) {
    set_colour(cr, colours::kText);
    draw_text(cr, figure.title, 0.5 * width_px, 10.0, 15.0, 0.5, 0.0, 0.0, true);
  }
  const double panel_width = width_px / columns;
  for (std::size_t i = 0; i < figure.panels.size(); ++i) {
    const auto row = static_cast<double>(i / static_cast<std::size_t>(columns));
    const auto column = static_cast<double>(i % static_cast<std::size_t>(columns));
    draw_panel(cr, figure.panels[i], figure.shared_legend, column * panel_width, top + row * figure.panel_height_px,
               panel_width, figure.panel_height_px);
  }
  const auto panel_rows = (figure.panels.size() + static_cast<std::size_t>(columns) - 1) / static_cast<std::size_t>(columns);
  double y = top + static_cast<double>(panel_rows) * figure.panel_height_px + 10.0;
  for (const auto& row : shared_legend_rows(cr, figure, width_px)) {
    double row_width = 0.0;
    for (const LegendEntry& entry : row) {
      row_width += 30.0 + text_width(cr, entry.label, kFont_px) + 20.0;
    }
    double x = 0.5 * (width_px - row_width);
    for (const LegendEntry& entry : row) {
      draw_legend_entry_symbol(cr, entry, x, y);
      set_colour(cr, colours::kText);
      draw_text(cr, entry.label, x + 30.0, y, kFont_px, 0.0, 0.5);
      x += 30.0 + text_width(cr, entry.label, kFont_px) + 20.0;
    }
    y += 20.0;
  }
}

void write_line_figure(const LineFigure& figure, const std::filesystem::path& stem) {
  write_png_and_svg(stem, figure.width_px, line_figure_height(figure),
                    [&figure](cairo_t* cr, double w, double) { draw_line_figure(cr, figure, w); });
}

}  // namespace ctvsim::report
