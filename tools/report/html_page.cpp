// The report's index.html.
#include "tools/report/html_page.hpp"

#include <cmath>
#include <fstream>
#include <stdexcept>

#include <fmt/format.h>

#include "tools/report/criteria_catalogue.hpp"
#include "tools/report/labels.hpp"
#include "tools/report/report_text.hpp"
#include "tools/report/report_warnings.hpp"

namespace ctvsim::report {

namespace {

constexpr const char* kStyle = R"(body{font-family:"DejaVu Sans",Arial,sans-serif;margin:24px;color:#222;max-width:1400px}
h1{font-size:1.5em}h2{font-size:1.2em;margin-top:2em;border-bottom:1px solid #ccc}
table{border-collapse:collapse;margin:0.5em 0 1.5em;font-size:0.9em}
th,td{border:1px solid #ccc;padding:3px 8px;text-align:right}th{background:#f2f2f2}
td.text,th.text{text-align:left}td.pass{background:#dff0d8}td.fail{background:#f2dede;font-weight:bold}td.notrun{background:#eee;color:#666}
.warning{background:#fcf8e3;border:1px solid #e5d9a0;padding:6px 12px;max-width:1000px}
figure{margin:1em 0 2em}figure img{max-width:100%;border:1px solid #ddd}figcaption{font-size:0.9em;color:#555;max-width:1000px}
code{background:#f4f4f4;padding:1px 4px})";

constexpr const char* kScript = R"(<script>
window.addEventListener('load', function () {
  var images = Array.prototype.slice.call(document.images);
  var shown = images.filter(function (img) { return img.complete && img.naturalWidth > 0; }).length;
  document.body.setAttribute('data-plots-shown', shown + '/' + images.length);
});
</script>
)";

// The catalogue entry of criterion KEY.
const Quantity& criterion(const std::string& key) {
  for (const Quantity& q : criteria_quantities()) {
    if (key == q.key) {
      return q;
    }
  }
  throw std::invalid_argument("report: unknown criterion " + key);
}

// When case C starts another sea state than CURRENT: closes CURRENT's table (if any), opens C's under
// its heading with HEADER_ROW, and makes it CURRENT.
void start_sea_state_table(std::string& out, int& current, const CaseSummary& c, const std::string& header_row) {
  if (c.case_info.sea_state_index == current) {
    return;
  }
  if (current >= 0) {
    out += "</table>\n";
  }
  current = c.case_info.sea_state_index;
  out += fmt::format("<h3>{}: {}</h3>\n<table>\n{}", html_escape(sea_state_name(current)),
                     html_escape(sea_state_label(c.case_info.sea_state)), header_row);
}

// One sea state's statistics table, rows per (heading, criterion).
std::string statistics_tables(const ReportSummary& summary) {
  std::string out;
  int current = -1;
  for (const CaseSummary& c : summary.cases) {
    start_sea_state_table(out, current, c,
                          "<tr><th>heading [deg]</th><th>criterion</th><th>n</th><th>failed</th><th>mean</th>"
                          "<th>std</th><th>p10</th><th>p90</th><th>min</th><th>max</th><th>95% CI of mean</th>"
                          "<th>limit</th><th>pass</th></tr>\n");
    for (const QuantitySummary& q : c.criteria) {
      const Quantity& quantity = criterion(q.key);
      const DisplayUnit u = quantity.unit;
      const SampleStatistics& s = q.stats;
      const std::string ci = std::isfinite(s.ci95_low)
                                 ? fmt::format("{} to {}", display_number(s.ci95_low, u), display_number(s.ci95_high, u))
                                 : "-";
      out += fmt::format(
          "<tr><td>{:g}</td><td class=\"text\">{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td>"
          "<td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td class=\"{}\">{}</td></tr>\n",
          c.case_info.heading_deg, html_escape(quantity_label(quantity)), s.n, c.failed_runs,
          display_number(s.mean, u), display_number(s.std, u), display_number(s.p10, u), display_number(s.p90, u),
          display_number(s.min, u), display_number(s.max, u), ci, display_number(*q.limit, u),
          c.not_run() ? "notrun" : q.pass ? "pass" : "fail", c.not_run() ? "not run" : q.pass ? "yes" : "no");
    }
  }
  if (current >= 0) {
    out += "</table>\n";
  }
  return out;
}

// One table per sea state of the per-run figures' means (headings as rows, figures as columns).
std::string figure_tables(const ReportSummary& summary) {
  std::string out = "<h2>Per-run figures (means over the successful runs)</h2>\n";
  std::string header_row = "<tr><th>heading [deg]</th>";
  for (const Quantity& q : figure_quantities()) {
    header_row += "<th>" + html_escape(quantity_label(q)) + "</th>";
  }
  header_row += "</tr>\n";
  int current = -1;
  for (const CaseSummary& c : summary.cases) {
    start_sea_state_table(out, current, c, header_row);
    out += fmt::format("<tr><td>{:g}</td>", c.case_info.heading_deg);
    const auto figures = figure_quantities();
    for (std::size_t k = 0; k < figures.size() && k < c.figures.size(); ++k) {
      out += "<td>" + display_number(c.figures[k].stats.mean, figures[k].unit) + "</td>";
    }
    out += "</tr>\n";
  }
  if (current >= 0) {
    out += "</table>\n";
  }
  return out;
}

// The operability table: period groups as rows, headings as columns.
std::string operability_html(const OperabilityTable& table) {
  std::string out = "<h2>Operability</h2>\n<p>Largest wave height [m] at which every criterion passes (and every "
                    "smaller height tested too), and the criterion that fails at the next height; &ldquo;none&rdquo;: the smallest height tested fails.</p>\n<table>\n"
                    "<tr><th>sea states</th><th>heights tested [m]</th>";
  for (double h : table.headings_deg) {
    out += fmt::format("<th>{:g} deg</th>", h);
  }
  out += "</tr>\n";
  for (const OperabilityRow& row : table.rows) {
    std::string heights;
    for (double h : row.heights_m) {
      heights += (heights.empty() ? "" : ", ") + fmt::format("{:g}", h);
    }
    out += fmt::format("<tr><td class=\"text\">{}</td><td class=\"text\">{}</td>", html_escape(row.label), heights);
    for (std::size_t i = 0; i < row.limit_m.size(); ++i) {
      const std::string by = row.limited_by[i].empty() ? "" : "<br><small>" + html_escape(row.limited_by[i]) + "</small>";
      out += row.limit_m[i] ? fmt::format("<td class=\"pass\">{:g}{}</td>", *row.limit_m[i], by)
                            : fmt::format("<td class=\"fail\">none{}</td>", by);
    }
    out += "</tr>\n";
  }
  return out + "</table>\n";
}

}  // namespace

std::string html_escape(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (char ch : text) {
    switch (ch) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&#39;"; break;
      default: out += ch;
    }
  }
  return out;
}

std::string index_html(const ReportSummary& summary, const std::optional<OperabilityTable>& operability,
                       const std::vector<PlotFile>& plots) {
  const std::string name = html_escape(summary.campaign_name);
  std::string out = fmt::format(
      "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>ctvsim report: {}</title>\n"
      "<style>\n{}\n</style>\n</head>\n<body>\n<h1>ctvsim report: {}</h1>\n<p>Campaign fingerprint <code>{}</code>. "
      "Friction and lateral criteria in % (lateral: RMS sway hydrodynamic load over the bollard pull); a criterion "
      "passes when its mean over the runs is at most its limit, as in the reference paper.</p>\n",
      name, kStyle, name, html_escape(summary.fingerprint));
  out += "<h2 id=\"inputs\">Inputs</h2>\n<table>\n";
  for (const auto& [label, value] : input_rows(summary.inputs)) {
    out += fmt::format("<tr><th class=\"text\">{}</th><td class=\"text\">{}</td></tr>\n", html_escape(label),
                       html_escape(value));
  }
  out += "</table>\n";
  const std::vector<std::string> warnings = report_warnings(summary);
  if (!warnings.empty()) {
    out += "<div class=\"warning\" id=\"warnings\">\n<h2>Warnings</h2>\n<ul>\n";
    for (const std::string& warning : warnings) {
      out += "<li>" + html_escape(warning) + "</li>\n";
    }
    out += "</ul>\n</div>\n";
  }
  out += "<h2>Statistics per sea state, heading and criterion</h2>\n" + statistics_tables(summary);
  const std::vector<std::string> failures = failure_lines(summary);
  if (!failures.empty()) {
    out += "<h3>Failed runs</h3>\n<p>Numbers in the reasons are shown as #.</p>\n<ul>\n";
    for (const std::string& line : failures) {
      out += "<li>" + html_escape(line) + "</li>\n";
    }
    out += "</ul>\n";
  }
  if (operability) {
    out += operability_html(*operability);
  }
  out += figure_tables(summary);
  out += "<h2>Plots</h2>\n";
  for (const PlotFile& plot : plots) {
    const std::string stem = html_escape(plot.stem);
    out += fmt::format("<figure id=\"{}\">\n<h3>{}</h3>\n<a href=\"{}.svg\"><img src=\"{}.png\" alt=\"{}\"></a>\n"
                       "<figcaption>{} (<a href=\"{}.svg\">SVG</a>)</figcaption>\n</figure>\n",
                       stem, html_escape(plot.title), stem, stem, html_escape(plot.title), html_escape(plot.caption), stem);
  }
  return out + kScript + "</body>\n</html>\n";
}

void write_index_html(const ReportSummary& summary, const std::optional<OperabilityTable>& operability,
                      const std::vector<PlotFile>& plots, const std::filesystem::path& dir) {
  const std::filesystem::path path = dir / "index.html";
  std::ofstream file(path, std::ios::binary);
  file << index_html(summary, operability, plots);
  file.close();
  if (!file) {
    throw std::runtime_error("cannot write " + path.string());
  }
}

}  // namespace ctvsim::report
