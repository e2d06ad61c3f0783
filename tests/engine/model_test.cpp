// Tests of engine/model.cpp's refusals: a sea whose components leave the database names what left
// it and advises the fix for that cause (the frequencies or the headings).
#include "engine/model.hpp"

#include <doctest/doctest.h>

#include "tests/engine/landing_case.hpp"
#include "tests/engine/rotated_sphere.hpp"

using namespace ctvsim::engine;

TEST_CASE("model: components outside the database's headings or frequencies are refused with the matching advice") {
  REQUIRE_MESSAGE(testing::sphere_available(), "missing: the WAMIT reference runs (tests/data/wamit)");
  // The WAMIT sphere has one heading (BETA = 0): a long-crested sea from 60 deg, whose components
  // lie inside the database's periods (0.78 to 17.5 s), leaves it by heading only.
  CaseInputs oblique = testing::irregular_landing_case(testing::sphere_prefix(), 1.0, 11.3, 60.0);
  oblique.waves.energy_cut = 0.01;
  CHECK_THROWS_WITH_AS(build_model(oblique), doctest::Contains("compute the database at the missing headings"),
                       std::invalid_argument);
  // On the 13-heading copy, a 2.5 s peak period puts components above the highest frequency (8.1 rad/s).
  CaseInputs long_waves = testing::irregular_landing_case(testing::rotated_sphere_prefix(), 0.3, 2.5, 0.0);
  CHECK_THROWS_WITH_AS(build_model(long_waves), doctest::Contains("raise waves.energy_cut"), std::invalid_argument);
}
