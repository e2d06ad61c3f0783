// Tests of tools/report/report_warnings and of how every format shows a case that was not run: an
// unfinished database, a low-n case, intervals within the criteria's ranges.
#include "tools/report/report_warnings.hpp"

#include <doctest/doctest.h>

#include <algorithm>
#include <string>

#include <nlohmann/json.hpp>

#include "tests/tools/report/sample_input.hpp"
#include "tools/report/html_page.hpp"
#include "tools/report/operability.hpp"
#include "tools/report/report_json.hpp"
#include "tools/report/report_text.hpp"

using namespace ctvsim::report;

namespace {

// The sample campaign as one shard would leave it: case 5 (sea state 1, heading 90) has no run.
ReportInput unfinished_input() {
  ReportInput input = testing::sample_input();
  input.inputs.runs_per_case = 6;
  std::erase_if(input.runs, [](const ReportRun& r) { return r.case_id == 5; });
  return input;
}

// True when TEXT contains PART.
bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

}  // namespace

TEST_CASE("a complete database with enough runs has no warning") {
  ReportInput input = testing::sample_input();
  input.inputs.runs_per_case = 12;
  for (ReportRun& run : input.runs) {  // 12 ok runs per case
    run.status = ctvsim::engine::RunStatus::ok;
    run.criteria.friction = 0.01;
  }
  const std::vector<ReportRun> first = input.runs;
  for (ReportRun run : first) {
    run.seed += 6;
    input.runs.push_back(run);
  }
  std::sort(input.runs.begin(), input.runs.end(),
            [](const ReportRun& a, const ReportRun& b) { return std::pair(a.case_id, a.seed) < std::pair(b.case_id, b.seed); });
  const ReportSummary summary = summarise_report(input);
  CHECK(missing_runs(summary) == 0);
  CHECK(report_warnings(summary).empty());
}

TEST_CASE("an unfinished database: the missing runs are counted, the case shows as not run in every format") {
  const ReportSummary summary = summarise_report(unfinished_input());
  REQUIRE(summary.cases.size() == 6);
  CHECK(summary.cases[5].not_run());
  CHECK_FALSE(summary.cases[4].not_run());
  CHECK(missing_runs(summary) == 6);
  const std::vector<std::string> warnings = report_warnings(summary);
  REQUIRE(warnings.size() == 2);
  CHECK(contains(warnings[0], "6 of 36 runs (6 per case x 6 cases) are not in the database"));
  CHECK(contains(warnings[0], "1 case with no run shows as \"not run\" and is left out of operability"));

  const std::string table = report_table(summary);
  CHECK(contains(table, "Warning: 6 of 36 runs"));
  // Every criterion row of the case not run ends in "not run", and no row of it says NO.
  std::size_t not_run_rows = 0;
  for (std::size_t at = table.find("not run\n"); at != std::string::npos; at = table.find("not run\n", at + 1)) {
    ++not_run_rows;
  }
  CHECK(not_run_rows == 4);
  const std::string markdown = report_markdown(summary);
  CHECK(contains(markdown, "## Warnings"));
  CHECK(contains(markdown, "| 90 | Friction Gamma_f [%] | 0 | 0 | - | - | - | - | - | - | - | 5.00 | not run |"));
  const std::string csv = report_csv(summary);
  CHECK(contains(csv, ",90,0,0,friction,%,0,,,,,,,,,5,\n"));

  const nlohmann::json j = nlohmann::json::parse(report_json(summary));
  CHECK(j["missing_runs"] == 6);
  CHECK(j["warnings"].size() == 2);
  CHECK(j["cases"][5]["not_run"] == true);
  CHECK(j["cases"][5]["criteria"]["friction"]["pass"].is_null());
  CHECK(j["cases"][4]["not_run"] == false);
  CHECK(j["cases"][4]["criteria"]["friction"]["pass"].is_boolean());

  const std::string html = index_html(summary, std::nullopt, {});
  CHECK(contains(html, "<div class=\"warning\" id=\"warnings\">"));
  CHECK(contains(html, "<td class=\"notrun\">not run</td>"));
}

TEST_CASE("a case not run stays out of operability instead of failing there") {
  // Both sea states share Tp 11.3 s: one group with heights 1 and 1.75 m. Every criterion's limit is
  // raised so each case that ran passes; heading 90 at 1.75 m was not run.
  ReportInput input = unfinished_input();
  input.limits.friction_limit = input.limits.carbon_trust_limit = input.limits.lateral_limit = 1.0;
  input.limits.roll_rms_limit_deg = 10.0;
  const ReportSummary summary = summarise_report(input);
  REQUIRE(has_operability(summary));
  const OperabilityTable table = operability_table(summary);
  REQUIRE(table.rows.size() == 1);
  REQUIRE(table.headings_deg == std::vector<double>{0.0, 45.0, 90.0});
  const OperabilityRow& row = table.rows[0];
  CHECK(row.limit_m[0] == 1.75);
  CHECK(row.limit_m[1] == 1.75);
  REQUIRE(row.limit_m[2].has_value());  // not "none": the height not run is not a failure
  CHECK(*row.limit_m[2] == 1.0);
  CHECK(row.limited_by[2].empty());
}

TEST_CASE("a case with fewer than kLowRunCount successful runs is flagged, with the threshold and smallest n") {
  ReportInput input = testing::sample_input();  // 6 runs per case; case 5 has 5 successful
  input.inputs.runs_per_case = 6;
  const std::vector<std::string> warnings = report_warnings(summarise_report(input));
  REQUIRE(warnings.size() == 1);
  CHECK(contains(warnings[0], "6 cases have fewer than 10 successful runs (smallest n = 5)"));
  CHECK(contains(warnings[0], "(Student t factor above 2.26)"));  // t(0.975, 9) = 2.262
  CHECK(kLowRunCount == 10);
}

TEST_CASE("each criterion's confidence interval lies in its range at n = 5") {
  // Five runs, four without a slide: the unclipped interval of friction goes below 0.
  ReportInput input = testing::sample_input();
  for (ReportRun& run : input.runs) {
    run.status = ctvsim::engine::RunStatus::ok;
    run.criteria.friction = run.seed == 0 ? 0.2 : 0.0;
    run.criteria.friction_carbon_trust = run.seed == 0 ? 0.2 : 0.0;
    run.criteria.roll_rms_deg = run.seed == 0 ? 2.0 : 0.01;
  }
  std::erase_if(input.runs, [](const ReportRun& r) { return r.seed == 5; });
  for (const CaseSummary& c : summarise_report(input).cases) {
    for (const QuantitySummary& q : c.criteria) {
      CAPTURE(q.key);
      REQUIRE(q.stats.n == 5);
      CHECK(q.stats.ci95_low >= 0.0);
      CHECK(q.stats.ci95_low <= q.stats.mean);
      if (q.key == "friction_carbon_trust") {
        CHECK(q.stats.ci95_high <= 1.0);
      }
    }
    CHECK(c.criteria[0].stats.ci95_low == 0.0);  // friction: clipped at 0
    CHECK(c.criteria[2].stats.ci95_low == 0.0);  // roll RMS: clipped at 0
  }
}
