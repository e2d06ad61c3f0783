// Tests of tools/report/series_choice: the worst run with a series, a chosen run, bad choices.
#include "tools/report/series_choice.hpp"

#include <doctest/doctest.h>

#include <stdexcept>

#include "tests/tools/report/sample_input.hpp"

using namespace ctvsim::report;

TEST_CASE("the worst run is the ok run with a series and the largest friction") {
  ReportInput input = testing::sample_input();
  CHECK_FALSE(worst_run_with_series(input).has_value());
  for (ReportRun& run : input.runs) {
    run.has_series = run.seed == 1 || run.seed == 5;
  }
  // Largest friction with a series: sea state 1, heading 90 (case 5), seed 5, but it failed; so seed 1 of
  // case 5 (0.02 + 0.02 + 0.002) ties with nothing and beats seed 5 of case 4 (0.02 + 0.01 + 0.01).
  const auto worst = worst_run_with_series(input);
  REQUIRE(worst.has_value());
  CHECK(worst->case_id == 5);
  CHECK(worst->seed == 1);
  CHECK(run_label(input, *worst) == "Sea state 1 (Hs 1.75 m, Tp 11.3 s), heading 90 deg, seed 1 (friction 4.2%)");
}

TEST_CASE("a chosen run must exist and have a series") {
  ReportInput input = testing::sample_input();
  input.runs[7].has_series = true;  // case 1 (heading 45), seed 1
  const ReportRun run = chosen_run(input, 0, 45.0, 1);
  CHECK(run.case_id == 1);
  CHECK_THROWS_WITH_AS(chosen_run(input, 0, 45.0, 2), doctest::Contains("no stored time series"),
                       std::invalid_argument);
  CHECK_THROWS_WITH_AS(chosen_run(input, 0, 30.0, 1), doctest::Contains("no case with sea state 0 and heading 30"),
                       std::invalid_argument);
  CHECK_THROWS_WITH_AS(chosen_run(input, 0, 45.0, 99), doctest::Contains("no run with seed 99"),
                       std::invalid_argument);
}
