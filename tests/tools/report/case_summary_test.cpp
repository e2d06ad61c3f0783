// Tests of tools/report/case_summary: statistics per case equal an independent computation.
#include "tools/report/case_summary.hpp"

#include <doctest/doctest.h>

#include <cmath>
#include <stdexcept>

#include "tests/tools/report/sample_input.hpp"

using namespace ctvsim::report;

TEST_CASE("every case's criteria equal hand-worked statistics of its ok runs") {
  const ReportSummary summary = summarise_report(testing::sample_input());
  REQUIRE(summary.cases.size() == 6);
  CHECK(summary.campaign_name == "synthetic");
  // Case (sea state 0, heading 45): friction = 0.02 + 0.002 seed, seeds 0..5.
  const CaseSummary& c = summary.cases[1];
  CHECK(c.runs == 6);
  CHECK(c.failed_runs == 0);
  REQUIRE(c.criteria.size() == 4);
  const QuantitySummary& friction = c.criteria[0];
  CHECK(friction.key == "friction");
  CHECK(friction.stats.n == 6);
  CHECK(friction.stats.mean == doctest::Approx(0.025).epsilon(1e-13));
  // std of 0.002 x {0..5}: 0.002 sqrt(17.5 / 5) = 0.002 sqrt(3.5).
  CHECK(friction.stats.std == doctest::Approx(0.002 * std::sqrt(3.5)).epsilon(1e-12));
  // Type 7 deciles of 0.02 + 0.002 {0..5}: h = 0.5 and 4.5.
  CHECK(friction.stats.p10 == doctest::Approx(0.021).epsilon(1e-12));
  CHECK(friction.stats.p90 == doctest::Approx(0.029).epsilon(1e-12));
  CHECK(friction.stats.min == doctest::Approx(0.02));
  CHECK(friction.stats.max == doctest::Approx(0.03));
  // t(0.975, 5) = 2.5705818366 (table).
  const double half = 2.5705818366 * 0.002 * std::sqrt(3.5) / std::sqrt(6.0);
  CHECK(friction.stats.ci95_low == doctest::Approx(0.025 - half).epsilon(1e-9));
  CHECK(friction.stats.ci95_high == doctest::Approx(0.025 + half).epsilon(1e-9));
  CHECK(*friction.limit == 0.05);
  CHECK(friction.pass);
  // Carbon Trust form = 0.005 + 0.001 seed: mean 0.0075, against its own limit.
  CHECK(c.criteria[1].key == "friction_carbon_trust");
  CHECK(c.criteria[1].stats.mean == doctest::Approx(0.0075).epsilon(1e-13));
  CHECK(*c.criteria[1].limit == 0.05);
  CHECK(c.criteria[1].pass);
  CHECK(c.criteria[2].key == "roll_rms_deg");
  CHECK(c.criteria[2].stats.mean == doctest::Approx(0.5 + 0.25 + 0.2).epsilon(1e-13));
  CHECK(c.criteria[3].key == "lateral");
  CHECK(c.criteria[3].stats.mean == doctest::Approx(0.075).epsilon(1e-13));
  CHECK(c.passes_all());
}

TEST_CASE("failed runs are counted and left out of the statistics") {
  const ReportSummary summary = summarise_report(testing::sample_input());
  const CaseSummary& c = summary.cases[5];
  CHECK(c.runs == 6);
  CHECK(c.failed_runs == 1);
  CHECK(c.criteria[0].stats.n == 5);
  // friction = 0.02 + 0.02 + 0.002 seed, seeds 0..4: mean 0.044.
  CHECK(c.criteria[0].stats.mean == doctest::Approx(0.044).epsilon(1e-13));
  CHECK(c.criteria[0].pass);
  // Carbon Trust form = 0.015 + 0.001 seed, seeds 0..4: mean 0.017.
  CHECK(c.criteria[1].stats.n == 5);
  CHECK(c.criteria[1].stats.mean == doctest::Approx(0.017).epsilon(1e-13));
  // lateral = 0.09 + 0.01 seed, seeds 0..4: mean 0.11, passes the 15% limit.
  CHECK(c.criteria[3].stats.mean == doctest::Approx(0.11).epsilon(1e-13));
}

TEST_CASE("a mean above its limit fails; a case without ok runs fails") {
  ReportInput input = testing::sample_input();
  input.limits.roll_rms_limit_deg = 0.8;
  ReportSummary summary = summarise_report(input);
  CHECK(summary.cases[0].criteria[2].pass);        // roll mean 0.75
  CHECK_FALSE(summary.cases[1].criteria[2].pass);  // roll mean 0.95
  CHECK_FALSE(summary.cases[1].passes_all());
  for (ReportRun& run : input.runs) {
    if (run.case_id == 0) {
      run.status = ctvsim::engine::RunStatus::failed;
    }
  }
  summary = summarise_report(input);
  CHECK(summary.cases[0].criteria[0].stats.n == 0);
  CHECK_FALSE(summary.cases[0].criteria[0].pass);
}

TEST_CASE("the Carbon Trust form passes or fails on its own limit, and with it the case") {
  ReportInput input = testing::sample_input();
  input.limits.carbon_trust_limit = 0.01;
  const ReportSummary summary = summarise_report(input);
  CHECK(summary.cases[0].criteria[1].pass);        // sea state 0: mean 0.0075
  CHECK(summary.cases[0].passes_all());
  CHECK_FALSE(summary.cases[3].criteria[1].pass);  // sea state 1: mean 0.0175
  CHECK(summary.cases[3].criteria[0].pass);        // Gamma_f mean 0.025 still passes
  CHECK_FALSE(summary.cases[3].passes_all());
}

TEST_CASE("figures carry statistics without a limit; the Carbon Trust form is a criterion, not a figure") {
  const ReportSummary summary = summarise_report(testing::sample_input());
  for (const QuantitySummary& q : summary.cases[0].figures) {
    CHECK(q.key != "friction_carbon_trust");
  }
  const QuantitySummary& waves = summary.cases[0].figures[0];
  CHECK(waves.key == "waves");
  CHECK(waves.stats.mean == doctest::Approx(52.5));
  CHECK_FALSE(waves.limit.has_value());
}

TEST_CASE("a run of an unknown case is refused") {
  ReportInput input = testing::sample_input();
  input.runs.back().case_id = 42;
  CHECK_THROWS_WITH_AS(summarise_report(input), doctest::Contains("case 42"), std::invalid_argument);
}

TEST_CASE("failure kinds: numbers become #, so runs that fail the same way count together") {
  CHECK(failure_kind("blow-up: speed 12.5 m/s, angular speed 3e+02 rad/s at t = 41.25 s") ==
        "blow-up: speed # m/s, angular speed # rad/s at t = # s");
  CHECK(failure_kind("non-finite load at t = -0.5 s") == "non-finite load at t = # s");
  CHECK(failure_kind("K55 fit of order 4") == "K55 fit of order #");
  CHECK(failure_kind("NaN in the vessel's motion") == "NaN in the vessel's motion");
  CHECK(failure_kind("") == "(no reason recorded)");
}

TEST_CASE("a case whose runs all failed: n = 0, no statistics, every failure counted by kind") {
  ReportInput input = testing::sample_input();
  for (ReportRun& run : input.runs) {
    if (run.case_id == 4) {
      run.status = ctvsim::engine::RunStatus::failed;
      run.failure_reason = run.seed < 4 ? "blow-up at t = " + std::to_string(10 + run.seed) + " s" : "diverged";
      run.criteria.friction = std::nan("");
    }
  }
  const ReportSummary summary = summarise_report(input);
  const CaseSummary& c = summary.cases[4];
  CHECK(c.all_failed());
  CHECK(c.runs == 6);
  CHECK(c.failed_runs == 6);
  REQUIRE(c.failure_reasons.size() == 2);
  CHECK(c.failure_reasons.at("blow-up at t = # s") == 4);
  CHECK(c.failure_reasons.at("diverged") == 2);
  for (const QuantitySummary& q : c.criteria) {
    CHECK(q.stats.n == 0);
    CHECK(std::isnan(q.stats.mean));
    CHECK_FALSE(q.pass);
  }
  CHECK_FALSE(summary.cases[3].all_failed());
  CHECK(summary.cases[5].failure_reasons.at("diverged") == 1);
}
