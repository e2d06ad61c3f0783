// Tests of tools/report/operability: the largest passing height per heading and period, by hand.
#include "tools/report/operability.hpp"

#include <doctest/doctest.h>

#include "tests/tools/report/sample_input.hpp"
#include "tests/tools/report/test_files.hpp"

using namespace ctvsim::report;

namespace {

// A case summary of sea state (hs, tp) at HEADING that passes or fails every criterion.
CaseSummary case_of(int sea_state, double hs, double tp, double heading, bool passes) {
  CaseSummary c;
  c.case_info.sea_state_index = sea_state;
  c.case_info.heading_deg = heading;
  c.case_info.sea_state.hs_m = hs;
  c.case_info.sea_state.tp_s = tp;
  QuantitySummary q;
  q.key = "friction";
  q.stats.n = 10;
  c.runs = 10;
  q.limit = 0.05;
  q.pass = passes;
  c.criteria = {q};
  return c;
}

}  // namespace

TEST_CASE("limit per heading: the largest height with every smaller height passing") {
  ReportSummary summary;
  // Tp 8 s: heading 0 passes at 1.0 and 1.5, fails at 2.0; heading 90 fails at 1.0 already.
  // Tp 11.3 s: heading 0 passes 1.0, fails 1.5, passes 2.0 (not operable above the first failure).
  const struct { int ss; double hs, tp, heading; bool pass; } cases[] = {
      {0, 1.0, 8.0, 0.0, true},   {0, 1.0, 8.0, 90.0, false}, {1, 1.5, 8.0, 0.0, true},
      {1, 1.5, 8.0, 90.0, true},  {2, 2.0, 8.0, 0.0, false},  {2, 2.0, 8.0, 90.0, true},
      {3, 1.0, 11.3, 0.0, true},  {3, 1.0, 11.3, 90.0, true}, {4, 1.5, 11.3, 0.0, false},
      {4, 1.5, 11.3, 90.0, true}, {5, 2.0, 11.3, 0.0, true},  {5, 2.0, 11.3, 90.0, true}};
  for (const auto& c : cases) {
    summary.cases.push_back(case_of(c.ss, c.hs, c.tp, c.heading, c.pass));
  }
  CHECK(has_operability(summary));
  const OperabilityTable table = operability_table(summary);
  CHECK(table.headings_deg == std::vector<double>{0.0, 90.0});
  REQUIRE(table.rows.size() == 2);
  CHECK(table.rows[0].label == "Tp 8 s, gamma 3.3");
  CHECK(table.rows[0].heights_m == std::vector<double>{1.0, 1.5, 2.0});
  CHECK(*table.rows[0].limit_m[0] == 1.5);
  CHECK_FALSE(table.rows[0].limit_m[1].has_value());
  CHECK(table.rows[1].label == "Tp 11.3 s, gamma 3.3");
  CHECK(*table.rows[1].limit_m[0] == 1.0);
  CHECK(*table.rows[1].limit_m[1] == 2.0);
  // The criterion failing at the first failing height is named; none where every height passes.
  CHECK(table.rows[0].limited_by == std::vector<std::string>{"friction", "friction"});
  CHECK(table.rows[1].limited_by == std::vector<std::string>{"friction", ""});
  CHECK(operability_markdown(table) ==
        "| sea states | heights tested [m] | 0 deg | 90 deg |\n|---|---|---|---|\n"
        "| Tp 8 s, gamma 3.3 | 1, 1.5, 2 | 1.5 m, friction | < 1 m, friction |\n"
        "| Tp 11.3 s, gamma 3.3 | 1, 1.5, 2 | 1 m, friction | 2 m |\n");

  const testing::ScratchDir dir;
  const PlotFile file = write_operability_plot(table, dir.path());
  CHECK(file.stem == "operability");
  const testing::PngImage png(dir.path() / "operability.png");
  CHECK(png.find(series_colour(0), 0.08).count > 50);
  CHECK(png.find(series_colour(1), 0.08).count > 50);
}

TEST_CASE("the limiting criteria are the ones failing at the first failing height, in report order") {
  ReportSummary summary;
  summary.cases.push_back(case_of(0, 1.0, 8.0, 0.0, true));
  CaseSummary fails = case_of(1, 1.5, 8.0, 0.0, true);
  QuantitySummary roll;
  roll.key = "roll_rms_deg";
  roll.pass = false;
  QuantitySummary lateral;
  lateral.key = "lateral";
  lateral.pass = false;
  fails.criteria.push_back(roll);
  fails.criteria.push_back(lateral);
  summary.cases.push_back(fails);
  summary.cases.push_back(case_of(2, 2.0, 8.0, 0.0, false));
  const OperabilityTable table = operability_table(summary);
  REQUIRE(table.rows.size() == 1);
  CHECK(*table.rows[0].limit_m[0] == 1.0);
  CHECK(table.rows[0].limited_by[0] == "roll + lateral");
}

TEST_CASE("the Carbon Trust form limits operability like the other criteria") {
  // Sample campaign: Hs 1 m and 1.75 m; with a 1% Carbon Trust limit the 1.75 m cases fail on it alone
  // (means 1.75%, 1.75%, 1.7%), every other criterion passing.
  ReportInput input = testing::sample_input();
  input.limits.carbon_trust_limit = 0.01;
  const OperabilityTable table = operability_table(summarise_report(input));
  REQUIRE(table.rows.size() == 1);
  CHECK(table.rows[0].limited_by == std::vector<std::string>{"carbon-trust", "carbon-trust", "carbon-trust"});
  for (const std::optional<double>& limit : table.rows[0].limit_m) {
    CHECK(limit == std::optional<double>(1.0));
  }
  CHECK(operability_markdown(table).find("| 1 m, carbon-trust | 1 m, carbon-trust | 1 m, carbon-trust |") !=
        std::string::npos);
}

TEST_CASE("one sea state has no operability table") {
  ReportSummary summary;
  summary.cases.push_back(case_of(0, 1.0, 8.0, 0.0, true));
  summary.cases.push_back(case_of(0, 1.0, 8.0, 90.0, true));
  CHECK_FALSE(has_operability(summary));
}
