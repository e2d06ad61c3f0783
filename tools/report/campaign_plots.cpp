// The campaign's statistical plots.
#include "tools/report/campaign_plots.hpp"

#include <algorithm>
#include <map>

#include <fmt/format.h>

#include "tools/report/criteria_catalogue.hpp"
#include "tools/report/labels.hpp"
#include "tools/report/line_plot.hpp"
#include "tools/report/p_plot.hpp"

namespace ctvsim::report {

namespace {

// The P-plot's panels, the paper's order (friction, lateral, roll) then the Carbon Trust form.
constexpr const char* kPanelOrder[] = {"friction", "lateral", "roll_rms_deg", "friction_carbon_trust"};

// The case ids of each sea state, in heading order.
std::map<int, std::vector<std::size_t>> cases_by_sea_state(const std::vector<ReportCase>& cases) {
  std::map<int, std::vector<std::size_t>> groups;
  for (std::size_t i = 0; i < cases.size(); ++i) {
    groups[cases[i].sea_state_index].push_back(i);
  }
  return groups;
}

}  // namespace

std::vector<PolarPanel> p_plot_panels(const ReportSummary& summary, int sea_state_index) {
  std::vector<PolarPanel> panels;
  const auto criteria = criteria_quantities();
  for (const char* key : kPanelOrder) {
    const auto k = static_cast<std::size_t>(
        std::find_if(criteria.begin(), criteria.end(), [&](const Quantity& q) { return std::string(key) == q.key; }) -
        criteria.begin());
    PolarPanel panel;
    panel.title = quantity_label(criteria[k]);
    panel.display_factor = display_factor(criteria[k].unit);
    panel.unit = display_unit_text(criteria[k].unit);
    for (const CaseSummary& c : summary.cases) {
      if (c.case_info.sea_state_index != sea_state_index) {
        continue;
      }
      const QuantitySummary& q = c.criteria[k];
      panel.heading_deg.push_back(c.case_info.heading_deg);
      panel.stats.push_back(q.stats);
      panel.limit = q.limit;
    }
    panels.push_back(panel);
  }
  return panels;
}

std::string p_plot_title(const ReportSummary& summary, int sea_state_index) {
  const CaseSummary* first = nullptr;
  int fewest = 0, most = 0;
  for (const CaseSummary& c : summary.cases) {
    if (c.case_info.sea_state_index != sea_state_index) {
      continue;
    }
    fewest = first == nullptr ? c.runs : std::min(fewest, c.runs);
    most = first == nullptr ? c.runs : std::max(most, c.runs);
    first = first == nullptr ? &c : first;
  }
  if (first == nullptr) {
    return sea_state_name(sea_state_index);
  }
  const std::string runs = fewest == most ? fmt::format("{}", most) : fmt::format("{} to {}", fewest, most);
  return fmt::format("{}: {}, {}; {} runs per heading", sea_state_name(sea_state_index),
                     sea_state_label(first->case_info.sea_state), spectrum_label(first->case_info.sea_state), runs);
}

std::vector<PlotFile> write_p_plots(const ReportSummary& summary, const std::filesystem::path& dir) {
  std::vector<ReportCase> cases;
  for (const CaseSummary& c : summary.cases) {
    cases.push_back(c.case_info);
  }
  std::vector<PlotFile> files;
  for (const auto& [sea_state_index, members] : cases_by_sea_state(cases)) {
    const CaseSummary& first = summary.cases[members.front()];
    const std::string label = fmt::format("{}: {}", sea_state_name(sea_state_index), sea_state_label(first.case_info.sea_state));
    PlotFile file{fmt::format("p_plot_sea_state_{}", sea_state_index), fmt::format("P-plots, {}", label),
                  "Per heading (0 deg = head seas, at the top; 90 deg = waves from starboard): orange from the first "
                  "decile to the mean, blue from the mean to the last decile, black line and dots the mean, black bars "
                  "mean +- one standard deviation, red segments min to max, dashed circle the limit; a grid spoke at "
                  "each heading of the campaign."};
    write_p_plot(p_plot_title(summary, sea_state_index), p_plot_panels(summary, sea_state_index), dir / file.stem);
    files.push_back(file);
  }
  return files;
}

std::vector<PlotFile> write_convergence_plots(const ReportInput& input, const std::filesystem::path& dir) {
  std::vector<PlotFile> files;
  for (const auto& [sea_state_index, members] : cases_by_sea_state(input.cases)) {
    LineFigure figure;
    figure.columns = 2;
    figure.shared_legend = true;
    figure.panel_height_px = 260.0;
    const std::string label = fmt::format("{}: {}", sea_state_name(sea_state_index),
                                          sea_state_label(input.cases[members.front()].sea_state));
    figure.title = fmt::format("Convergence, {}", label);
    for (const Quantity& q : criteria_quantities()) {
      LinePanel mean_panel, std_panel;
      mean_panel.title = fmt::format("{}: running mean", q.label);
      std_panel.title = fmt::format("{}: running standard deviation", q.label);
      mean_panel.x_label = std_panel.x_label = "runs";
      mean_panel.y_label = fmt::format("mean [{}]", display_unit_text(q.unit));
      std_panel.y_label = fmt::format("std [{}]", display_unit_text(q.unit));
      for (std::size_t m = 0; m < members.size(); ++m) {
        const ReportCase& c = input.cases[members[m]];
        const RunningStatistics running = running_statistics(case_values(input, c.case_id, q.key));
        // Past the palette's 10 colours, lines are dashed so that every heading stays distinct.
        LineSeries mean_line{fmt::format("{:g} deg", c.heading_deg), {}, {}, series_colour(m), 1.4, m >= 10, false};
        LineSeries std_line = mean_line;
        for (std::size_t k = 0; k < running.mean.size(); ++k) {
          mean_line.x.push_back(static_cast<double>(k + 1));
          mean_line.y.push_back(running.mean[k] * display_factor(q.unit));
          std_line.x.push_back(static_cast<double>(k + 1));
          std_line.y.push_back(running.std[k] * display_factor(q.unit));
        }
        mean_panel.series.push_back(mean_line);
        std_panel.series.push_back(std_line);
      }
      mean_panel.x_min = std_panel.x_min = 1.0;
      figure.panels.push_back(mean_panel);
      figure.panels.push_back(std_panel);
    }
    PlotFile file{fmt::format("convergence_sea_state_{}", sea_state_index), fmt::format("Convergence, {}", label),
                  "Running mean (left) and standard deviation (right) of each criterion against the number of runs, "
                  "one line per heading: flat lines mean the statistics have converged."};
    write_line_figure(figure, dir / file.stem);
    files.push_back(file);
  }
  return files;
}

}  // namespace ctvsim::report
