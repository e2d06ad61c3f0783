// The statistics as a text table, CSV and Markdown.
#include "tools/report/report_text.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

#include <fmt/format.h>

#include "tools/report/criteria_catalogue.hpp"
#include "tools/report/labels.hpp"
#include "tools/report/operability.hpp"
#include "tools/report/report_warnings.hpp"

namespace ctvsim::report {

namespace {

// The catalogue entry of criterion KEY.
const Quantity& criterion(const std::string& key) {
  const auto list = criteria_quantities();
  return *std::find_if(list.begin(), list.end(), [&](const Quantity& q) { return key == q.key; });
}

// The displayed cells of one (case, criterion) row, after the sea state and heading.
std::vector<std::string> statistic_cells(const CaseSummary& c, const QuantitySummary& q) {
  const DisplayUnit unit = criterion(q.key).unit;
  const SampleStatistics& s = q.stats;
  const std::string ci = std::isfinite(s.ci95_low) ? fmt::format("{} .. {}", display_number(s.ci95_low, unit),
                                                                 display_number(s.ci95_high, unit))
                                                   : "-";
  return {quantity_label(criterion(q.key)), std::to_string(s.n), std::to_string(c.failed_runs),
          display_number(s.mean, unit), display_number(s.std, unit), display_number(s.p10, unit),
          display_number(s.p90, unit), display_number(s.min, unit), display_number(s.max, unit), ci,
          display_number(*q.limit, unit), c.not_run() ? "not run" : q.pass ? "yes" : "NO"};
}

const std::array<const char*, 14> kColumns{"sea state", "heading [deg]", "criterion", "n", "failed", "mean",
                                           "std", "p10", "p90", "min", "max", "95% CI of mean", "limit",
                                           "pass"};

// Every row of cells, sea state and heading first.
std::vector<std::vector<std::string>> table_rows(const ReportSummary& summary) {
  std::vector<std::vector<std::string>> rows;
  for (const CaseSummary& c : summary.cases) {
    for (const QuantitySummary& q : c.criteria) {
      std::vector<std::string> row{sea_state_label(c.case_info.sea_state),
                                   fmt::format("{:g}", c.case_info.heading_deg)};
      const std::vector<std::string> cells = statistic_cells(c, q);
      row.insert(row.end(), cells.begin(), cells.end());
      rows.push_back(row);
    }
  }
  return rows;
}

// FIELD quoted for CSV when it holds a comma, quote or line break.
std::string csv_field(const std::string& field) {
  if (field.find_first_of(",\"\n") == std::string::npos) {
    return field;
  }
  std::string quoted = "\"";
  for (char ch : field) {
    quoted += ch == '"' ? std::string("\"\"") : std::string(1, ch);
  }
  return quoted + "\"";
}

// TEXT for a Markdown table cell: '|' escaped.
std::string markdown_cell(const std::string& text) {
  std::string cell;
  for (char ch : text) {
    cell += ch == '|' ? std::string("\\|") : std::string(1, ch);
  }
  return cell;
}

// VALUE in display units for CSV: full precision, empty when undefined.
std::string csv_number(double value, DisplayUnit unit) {
  return std::isfinite(value) ? fmt::format("{}", value * display_factor(unit)) : std::string();
}

// Returns the sentence that counts and names the corrupt runs of SUMMARY left out ("" when none).
std::string corrupt_runs_sentence(const ReportSummary& summary) {
  if (summary.corrupt_runs.empty()) {
    return {};
  }
  std::string out = fmt::format("{} corrupt run(s) left out of the statistics:", summary.corrupt_runs.size());
  for (const CorruptRun& run : summary.corrupt_runs) {
    out += fmt::format(" case {} seed {} ({});", run.case_id, run.seed, run.reason);
  }
  out.back() = '.';
  return out + "\n";
}

}  // namespace

std::vector<std::string> failure_lines(const ReportSummary& summary) {
  std::vector<std::string> lines;
  for (const CaseSummary& c : summary.cases) {
    if (c.failed_runs == 0) {
      continue;
    }
    std::string line = fmt::format("{} ({}), heading {:g} deg: {} of {} runs failed{}:",
                                   sea_state_name(c.case_info.sea_state_index), sea_state_label(c.case_info.sea_state),
                                   c.case_info.heading_deg, c.failed_runs, c.runs,
                                   c.all_failed() ? " (all: no statistics)" : "");
    const char* separator = " ";
    for (const auto& [kind, count] : c.failure_reasons) {
      line += fmt::format("{}{} x {}", separator, count, kind);
      separator = "; ";
    }
    lines.push_back(line);
  }
  return lines;
}

std::string report_table(const ReportSummary& summary) {
  const auto rows = table_rows(summary);
  std::vector<std::size_t> widths;
  for (const char* column : kColumns) {
    widths.push_back(std::string(column).size());
  }
  for (const auto& row : rows) {
    for (std::size_t i = 0; i < row.size(); ++i) {
      widths[i] = std::max(widths[i], row[i].size());
    }
  }
  std::string out = fmt::format("Campaign {} (fingerprint {})\n", summary.campaign_name, summary.fingerprint);
  out += "Friction and lateral criteria in % (lateral: of the bollard pull); pass: mean <= limit.\n";
  out += corrupt_runs_sentence(summary) + "\n";
  for (const std::string& warning : report_warnings(summary)) {
    out += "Warning: " + warning + "\n\n";
  }
  auto append_row = [&](const std::vector<std::string>& row) {
    for (std::size_t i = 0; i < row.size(); ++i) {
      // Text columns left-aligned, numbers right-aligned.
      out += i < 3 ? fmt::format("{:<{}}", row[i], widths[i]) : fmt::format("{:>{}}", row[i], widths[i]);
      out += i + 1 < row.size() ? "  " : "\n";
    }
  };
  append_row(std::vector<std::string>(kColumns.begin(), kColumns.end()));
  std::size_t total = 0;
  for (std::size_t w : widths) {
    total += w + 2;
  }
  out += std::string(total - 2, '-') + "\n";
  for (const auto& row : rows) {
    append_row(row);
  }
  const std::vector<std::string> failures = failure_lines(summary);
  if (!failures.empty()) {
    out += "\nFailed runs (numbers in the reasons shown as #):\n";
    for (const std::string& line : failures) {
      out += "  " + line + "\n";
    }
  }
  return out;
}

std::string report_csv(const ReportSummary& summary) {
  std::string out =
      "sea_state_index,regular,hs_m,tp_s,gamma,spreading_s,height_m,period_s,heading_deg,runs,failed_runs,"
      "criterion,unit,n,mean,std,p10,p90,min,max,ci95_low,ci95_high,limit,pass\n";
  for (const CaseSummary& c : summary.cases) {
    const engine::SeaStateSpec& sea = c.case_info.sea_state;
    const std::string spreading = std::isfinite(sea.spreading_s) ? fmt::format("{}", sea.spreading_s) : "long_crested";
    for (const QuantitySummary& q : c.criteria) {
      const Quantity& quantity = criterion(q.key);
      const SampleStatistics& s = q.stats;
      const DisplayUnit u = quantity.unit;
      std::vector<std::string> fields{
          std::to_string(c.case_info.sea_state_index), sea.regular ? "true" : "false",
          sea.regular ? "" : fmt::format("{}", sea.hs_m), sea.regular ? "" : fmt::format("{}", sea.tp_s),
          sea.regular ? "" : fmt::format("{}", sea.gamma), sea.regular ? "" : spreading,
          sea.regular ? fmt::format("{}", sea.height_m) : "", sea.regular ? fmt::format("{}", sea.period_s) : "",
          fmt::format("{}", c.case_info.heading_deg), std::to_string(c.runs), std::to_string(c.failed_runs),
          q.key, display_unit_text(u), std::to_string(s.n), csv_number(s.mean, u), csv_number(s.std, u),
          csv_number(s.p10, u), csv_number(s.p90, u), csv_number(s.min, u), csv_number(s.max, u),
          csv_number(s.ci95_low, u), csv_number(s.ci95_high, u), csv_number(*q.limit, u),
          c.not_run() ? "" : q.pass ? "true" : "false"};
      for (std::size_t i = 0; i < fields.size(); ++i) {
        out += csv_field(fields[i]) + (i + 1 < fields.size() ? "," : "\n");
      }
    }
  }
  return out;
}

std::string report_markdown(const ReportSummary& summary) {
  std::string out = fmt::format("# ctvsim report: {}\n\nCampaign fingerprint `{}`. Friction and lateral criteria "
                                "in % (lateral: of the bollard pull); a criterion passes when its mean over the "
                                "runs is at most its limit.\n",
                                summary.campaign_name, summary.fingerprint);
  if (!summary.corrupt_runs.empty()) {
    out += '\n';
    out += corrupt_runs_sentence(summary);
  }
  out += "\n## Inputs\n\n| input | value |\n|---|---|\n";
  for (const auto& [label, value] : input_rows(summary.inputs)) {
    out += fmt::format("| {} | {} |\n", markdown_cell(label), markdown_cell(value));
  }
  const std::vector<std::string> warnings = report_warnings(summary);
  if (!warnings.empty()) {
    out += "\n## Warnings\n\n";
    for (const std::string& warning : warnings) {
      out += "- " + warning + "\n";
    }
  }
  int current_sea_state = -1;
  for (const CaseSummary& c : summary.cases) {
    if (c.case_info.sea_state_index != current_sea_state) {
      current_sea_state = c.case_info.sea_state_index;
      out += fmt::format("\n## {}: {}\n\n", sea_state_name(current_sea_state),
                         sea_state_label(c.case_info.sea_state));
      for (std::size_t i = 1; i < kColumns.size(); ++i) {
        out += fmt::format("| {} ", kColumns[i]);
      }
      out += "|\n";
      for (std::size_t i = 1; i < kColumns.size(); ++i) {
        out += i < 3 ? "|---" : "|---:";
      }
      out += "|\n";
    }
    for (const QuantitySummary& q : c.criteria) {
      out += fmt::format("| {:g} ", c.case_info.heading_deg);
      for (const std::string& cell : statistic_cells(c, q)) {
        out += fmt::format("| {} ", cell == "NO" ? std::string("**no**") : cell);
      }
      out += "|\n";
    }
  }
  if (has_operability(summary)) {
    out += "\n## Operability\n\nPer heading and period group, the largest height at which every criterion passes "
           "(and every smaller height tested too), and the criterion that fails at the next height tested.\n\n" +
           operability_markdown(operability_table(summary));
  }
  const std::vector<std::string> failures = failure_lines(summary);
  if (!failures.empty()) {
    out += "\n## Failed runs\n\nNumbers in the reasons are shown as #.\n\n";
    for (const std::string& line : failures) {
      out += "- " + line + "\n";
    }
  }
  return out;
}

}  // namespace ctvsim::report
