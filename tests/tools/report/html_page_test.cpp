// Tests of tools/report/html_page: tables, escaped names, one image per plot, the load check script.
#include "tools/report/html_page.hpp"

#include <doctest/doctest.h>

#include "tests/tools/report/sample_input.hpp"

using namespace ctvsim::report;

namespace {

// Occurrences of NEEDLE in TEXT.
std::size_t count_of(const std::string& text, const std::string& needle) {
  std::size_t n = 0;
  for (std::size_t at = text.find(needle); at != std::string::npos; at = text.find(needle, at + 1)) {
    ++n;
  }
  return n;
}

}  // namespace

TEST_CASE("html_escape escapes markup characters") {
  CHECK(html_escape("a<b & \"c\" 'd'>") == "a&lt;b &amp; &quot;c&quot; &#39;d&#39;&gt;");
}

TEST_CASE("the page shows every plot, a table per sea state and escapes the campaign name") {
  ReportInput input = testing::sample_input();
  input.campaign_name = "<script>alert(1)</script>";
  const ReportSummary summary = summarise_report(input);
  const std::vector<PlotFile> plots{{"p_plot_sea_state_0", "P-plots", "how to read"}, {"time_series", "Series", "c"}};
  const std::string html = index_html(summary, operability_table(summary), plots);
  CHECK(html.rfind("<!DOCTYPE html>", 0) == 0);
  CHECK(html.find("<script>alert(1)</script>") == std::string::npos);
  CHECK(html.find("&lt;script&gt;alert(1)&lt;/script&gt;") != std::string::npos);
  CHECK(count_of(html, "<img ") == 2);
  CHECK(html.find("<img src=\"p_plot_sea_state_0.png\"") != std::string::npos);
  CHECK(html.find("href=\"time_series.svg\"") != std::string::npos);
  CHECK(count_of(html, "<h3>Sea state") == 2 + 2);  // statistics and figures tables
  // 6 cases x 4 criteria rows, each with a pass cell.
  CHECK(count_of(html, "<td class=\"pass\">yes</td>") == 24);
  CHECK(count_of(html, "Friction, Carbon Trust form [%]</td>") == 6);
  CHECK(html.find("<th>Friction, Carbon Trust form</th>") == std::string::npos);  // not among the figures
  CHECK(html.find("<h2>Operability</h2>") != std::string::npos);
  // The figures' means: waves = 50 + seed gives 52.5 over seeds 0..5, 52 in the case whose seed 5 failed.
  CHECK(html.find("<th>Zero up-crossing waves</th>") != std::string::npos);
  CHECK(count_of(html, "<td>52.5</td>") == 5);
  CHECK(count_of(html, "<td>52</td>") == 1);
  CHECK(html.find("data-plots-shown") != std::string::npos);
}

TEST_CASE("without operability the page has no operability section") {
  const ReportSummary summary = summarise_report(testing::sample_input());
  CHECK(index_html(summary, std::nullopt, {}).find("Operability") == std::string::npos);
}
