// Tests of tools/report/report_text: percentages in table, CSV and Markdown.
#include "tools/report/report_text.hpp"

#include <doctest/doctest.h>

#include <sstream>
#include <string>
#include <vector>

#include "tests/tools/report/sample_input.hpp"

using namespace ctvsim::report;

namespace {

// The lines of TEXT.
std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    lines.push_back(line);
  }
  return lines;
}

}  // namespace

TEST_CASE("CSV: header, one row per case and criterion, friction in percent") {
  const auto lines = lines_of(report_csv(summarise_report(testing::sample_input())));
  REQUIRE(lines.size() == 1 + 6 * 4);
  CHECK(lines[0].rfind("sea_state_index,regular,hs_m,tp_s", 0) == 0);
  // Case 1 friction: mean 2.5 %, limit 5 %; its Carbon Trust form: mean 0.75 %, limit 5 %.
  CHECK(lines[5].find(",45,6,0,friction,%,6,2.5") != std::string::npos);
  CHECK(lines[5].find(",5,true") != std::string::npos);
  CHECK(lines[6].find(",45,6,0,friction_carbon_trust,%,6,0.75") != std::string::npos);
  CHECK(lines[6].find(",5,true") != std::string::npos);
  CHECK(lines[7].find("roll_rms_deg,deg,6,0.95") != std::string::npos);
}

TEST_CASE("table: percentages with the unit in the criterion column") {
  const std::string table = report_table(summarise_report(testing::sample_input()));
  CHECK(table.find("Campaign synthetic") != std::string::npos);
  CHECK(table.find("Friction Gamma_f [%]") != std::string::npos);
  CHECK(table.find("Friction, Carbon Trust form [%]") != std::string::npos);
  CHECK(table.find("Roll RMS Gamma_r [deg]") != std::string::npos);
  CHECK(table.find("2.50") != std::string::npos);
  // Title, note, blank, the low-n warning and a blank, header, rule, 24 rows; then blank, heading and
  // one line of failed runs.
  CHECK(lines_of(table).size() == 3 + 2 + 2 + 24 + 3);
  CHECK(table.find("Warning: 6 cases have fewer than 10 successful runs (smallest n = 5)") != std::string::npos);
  CHECK(table.find("  Sea state 1 (Hs 1.75 m, Tp 11.3 s), heading 90 deg: 1 of 6 runs failed: 1 x diverged\n") !=
        std::string::npos);
}

TEST_CASE("markdown: one table per sea state, failures in bold") {
  ReportInput input = testing::sample_input();
  input.limits.friction_limit = 0.03;
  const std::string md = report_markdown(summarise_report(input));
  CHECK(md.find("## Sea state 0: Hs 1 m, Tp 11.3 s") != std::string::npos);
  CHECK(md.find("## Sea state 1: Hs 1.75 m, Tp 11.3 s") != std::string::npos);
  CHECK(md.find("**no**") != std::string::npos);
  CHECK(md.find("| 45 | Friction Gamma_f [%] | 6 | 0 | 2.50 |") != std::string::npos);
  CHECK(md.find("| 45 | Friction, Carbon Trust form [%] | 6 | 0 | 0.75 |") != std::string::npos);
  CHECK(md.find("## Failed runs") != std::string::npos);
  // Two sea states of one period: the operability table, before the failed runs.
  const auto operability = md.find("## Operability");
  REQUIRE(operability != std::string::npos);
  CHECK(operability < md.find("## Failed runs"));
  CHECK(md.find("| sea states | heights tested [m] |", operability) != std::string::npos);
}
