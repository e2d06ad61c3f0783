// Tests of tools/report/report_json: the layout of docs/design/INTERFACE.md, "`ctvsim report --format
// json`", fractions, nulls.
#include "tools/report/report_json.hpp"

#include <doctest/doctest.h>

#include <nlohmann/json.hpp>

#include "tests/tools/report/sample_input.hpp"

using namespace ctvsim::report;

TEST_CASE("JSON has the INTERFACE.md keys in order, with fractions") {
  const nlohmann::ordered_json j = nlohmann::ordered_json::parse(report_json(summarise_report(testing::sample_input())));
  CHECK(j["campaign"]["name"] == "synthetic");
  CHECK(j["campaign"]["fingerprint"] == "f00d");
  REQUIRE(j["cases"].size() == 6);
  const auto& c = j["cases"][1];
  std::vector<std::string> keys;
  for (const auto& item : c.items()) {
    keys.push_back(item.key());
  }
  CHECK(keys == std::vector<std::string>{"sea_state", "heading_deg", "runs", "failed_runs", "ok_runs", "all_failed",
                                         "not_run", "failure_reasons", "criteria", "figures"});
  CHECK(c["ok_runs"] == 6);
  CHECK(c["all_failed"] == false);
  CHECK(c["failure_reasons"].empty());
  CHECK(j["cases"][5]["failure_reasons"] == nlohmann::ordered_json{{"diverged", 1}});
  CHECK(c["sea_state"]["hs_m"] == 1.0);
  CHECK(c["sea_state"]["tp_s"] == 11.3);
  CHECK(c["sea_state"]["spreading_s"] == "long_crested");
  CHECK(c["heading_deg"] == 45.0);
  CHECK(c["runs"] == 6);
  const auto& friction = c["criteria"]["friction"];
  std::vector<std::string> stat_keys;
  for (const auto& item : friction.items()) {
    stat_keys.push_back(item.key());
  }
  CHECK(stat_keys ==
        std::vector<std::string>{"n", "mean", "std", "p10", "p90", "min", "max", "ci95", "limit", "pass"});
  CHECK(friction["mean"].get<double>() == doctest::Approx(0.025).epsilon(1e-13));
  CHECK(friction["limit"] == 0.05);
  CHECK(friction["pass"] == true);
  CHECK(friction["ci95"].size() == 2);
  std::vector<std::string> criteria;
  for (const auto& item : c["criteria"].items()) {
    criteria.push_back(item.key());
  }
  CHECK(criteria == std::vector<std::string>{"friction", "friction_carbon_trust", "roll_rms_deg", "lateral"});
  const auto& carbon_trust = c["criteria"]["friction_carbon_trust"];
  CHECK(carbon_trust["mean"].get<double>() == doctest::Approx(0.0075).epsilon(1e-13));
  CHECK(carbon_trust["limit"] == 0.05);
  CHECK(carbon_trust["pass"] == true);
  CHECK_FALSE(c["figures"].contains("friction_carbon_trust"));
  CHECK_FALSE(c["figures"]["waves"].contains("limit"));
}

TEST_CASE("undefined statistics are null, regular sea states keep height and period") {
  ReportInput input = testing::sample_input();
  input.cases[0].sea_state.regular = true;
  input.cases[0].sea_state.height_m = 1.5;
  input.cases[0].sea_state.period_s = 8.0;
  std::erase_if(input.runs, [](const ReportRun& r) { return r.case_id == 0 && r.seed > 0; });
  const auto j = nlohmann::json::parse(report_json(summarise_report(input)));
  const auto& c = j["cases"][0];
  CHECK(c["sea_state"]["regular"] == true);
  CHECK(c["sea_state"]["height_m"] == 1.5);
  CHECK(c["criteria"]["friction"]["n"] == 1);
  CHECK(c["criteria"]["friction"]["std"].is_null());
  CHECK(c["criteria"]["friction"]["ci95"][0].is_null());
  CHECK(c["criteria"]["friction"]["mean"].get<double>() == doctest::Approx(0.01));
}
