// Operability over several sea states.
#include "tools/report/operability.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <tuple>

#include <fmt/format.h>

#include "tools/report/criteria_catalogue.hpp"
#include "tools/report/line_plot.hpp"

namespace ctvsim::report {

namespace {

// Sea states of one group share everything but their height.
using GroupKey = std::tuple<bool, double, double, double>;  // regular, period, gamma, spreading

// The group of SEA.
GroupKey group_of(const engine::SeaStateSpec& sea) {
  return sea.regular ? GroupKey{true, sea.period_s, 0.0, 0.0} : GroupKey{false, sea.tp_s, sea.gamma, sea.spreading_s};
}

// The group's label: its period, and its spectrum shape.
std::string group_label(const GroupKey& key) {
  const auto& [regular, period, gamma, spreading] = key;
  if (regular) {
    return fmt::format("T {:g} s, regular", period);
  }
  return std::isfinite(spreading) ? fmt::format("Tp {:g} s, gamma {:g}, s {:g}", period, gamma, spreading)
                                  : fmt::format("Tp {:g} s, gamma {:g}", period, gamma);
}

// The sea state's height: Hs, or H for regular waves.
double height_of(const engine::SeaStateSpec& sea) { return sea.regular ? sea.height_m : sea.hs_m; }

// The criterion's one-word name used in tables ("lateral"), or KEY itself when KEY is no criterion.
std::string criterion_word(const std::string& key) {
  for (const Quantity& q : criteria_quantities()) {
    if (key == q.key) {
      return q.short_name;
    }
  }
  return key;
}

// The criteria of case C that fail, joined by " + " (empty when every criterion passes).
std::string failing_criteria(const CaseSummary& c) {
  std::string names;
  for (const QuantitySummary& q : c.criteria) {
    if (!q.pass) {
      names += (names.empty() ? "" : " + ") + criterion_word(q.key);
    }
  }
  return names;
}

}  // namespace

bool has_operability(const ReportSummary& summary) {
  std::set<int> sea_states;
  for (const CaseSummary& c : summary.cases) {
    if (!c.not_run()) {
      sea_states.insert(c.case_info.sea_state_index);
    }
  }
  return sea_states.size() > 1;
}

OperabilityTable operability_table(const ReportSummary& summary) {
  OperabilityTable table;
  std::set<double> headings;
  // group -> heading -> height -> the failing criteria (empty: passes every criterion)
  std::map<GroupKey, std::map<double, std::map<double, std::string>>> outcomes;
  for (const CaseSummary& c : summary.cases) {
    if (c.not_run()) {
      continue;  // no statistics: neither passing nor failing
    }
    headings.insert(c.case_info.heading_deg);
    outcomes[group_of(c.case_info.sea_state)][c.case_info.heading_deg][height_of(c.case_info.sea_state)] =
        failing_criteria(c);
  }
  table.headings_deg.assign(headings.begin(), headings.end());
  for (const auto& [key, per_heading] : outcomes) {
    OperabilityRow row;
    row.label = group_label(key);
    for (double h : table.headings_deg) {
      std::optional<double> limit;
      std::string limited_by;
      const auto found = per_heading.find(h);
      if (found != per_heading.end()) {
        for (const auto& [height, failing] : found->second) {  // ascending heights
          if (!failing.empty()) {
            limited_by = failing;
            break;
          }
          limit = height;
        }
      }
      row.limit_m.push_back(limit);
      row.limited_by.push_back(limited_by);
    }
    std::set<double> heights;
    for (const auto& [heading, by_height] : per_heading) {
      for (const auto& entry : by_height) {
        heights.insert(entry.first);
      }
    }
    row.heights_m.assign(heights.begin(), heights.end());
    table.rows.push_back(row);
  }
  return table;
}

std::string operability_markdown(const OperabilityTable& table) {
  std::string out = "| sea states | heights tested [m] |";
  std::string rule = "|---|---|";
  for (double h : table.headings_deg) {
    out += fmt::format(" {:g} deg |", h);
    rule += "---|";
  }
  out += "\n" + rule + "\n";
  for (const OperabilityRow& row : table.rows) {
    std::string heights;
    for (double h : row.heights_m) {
      heights += (heights.empty() ? "" : ", ") + fmt::format("{:g}", h);
    }
    out += fmt::format("| {} | {} |", row.label, heights);
    for (std::size_t i = 0; i < row.limit_m.size(); ++i) {
      if (!row.limit_m[i] && row.limited_by[i].empty()) {
        out += " - |";  // heading not in this group
        continue;
      }
      const std::string height = row.limit_m[i] ? fmt::format("{:g} m", *row.limit_m[i])
                                                : fmt::format("< {:g} m", row.heights_m.front());
      out += row.limited_by[i].empty() ? fmt::format(" {} |", height)
                                       : fmt::format(" {}, {} |", height, row.limited_by[i]);
    }
    out += "\n";
  }
  return out;
}

PlotFile write_operability_plot(const OperabilityTable& table, const std::filesystem::path& dir) {
  LinePanel panel;
  panel.title = "Largest wave height at which every criterion passes";
  panel.x_label = "wave heading [deg] (0 = head seas)";
  panel.y_label = "Hs (or H) [m]";
  panel.y_min = 0.0;
  double top = 0.0;
  for (std::size_t r = 0; r < table.rows.size(); ++r) {
    const OperabilityRow& row = table.rows[r];
    // Earlier groups are drawn wider, so a later line on the same limits leaves them visible around it.
    const double width_px = 1.8 + 2.0 * static_cast<double>(table.rows.size() - 1 - r);
    LineSeries line{row.label, table.headings_deg, {}, series_colour(r), width_px, false, true};
    for (const std::optional<double>& limit : row.limit_m) {
      line.y.push_back(limit ? *limit : std::nan(""));
    }
    if (!row.heights_m.empty()) {
      top = std::max(top, row.heights_m.back());
    }
    panel.series.push_back(line);
  }
  panel.y_max = top > 0.0 ? 1.1 * top : 1.0;
  LineFigure figure;
  figure.title = "Operability";
  figure.panels = {panel};
  figure.panel_height_px = 380.0;
  write_line_figure(figure, dir / "operability");
  return PlotFile{"operability", "Operability",
                  "Per heading and wave period, the largest height tested at which every criterion's mean is within "
                  "its limit (and every smaller height passes too); a gap means even the smallest height fails."};
}

}  // namespace ctvsim::report
