// Tests of physics/waves/sea_state.cpp: input validation names the field and its allowed range.
#include "physics/waves/sea_state.hpp"

#include <doctest/doctest.h>

#include <limits>
#include <stdexcept>

using namespace ctvsim::waves;

TEST_CASE("sea state: valid irregular and regular states pass; long-crested is s = infinity or regular") {
  SeaState irregular;
  irregular.hs_m = 1.75;
  irregular.tp_s = 11.3;
  CHECK_NOTHROW(validate(irregular));
  CHECK(is_long_crested(irregular));
  irregular.spreading_s = 10.0;
  CHECK_NOTHROW(validate(irregular));
  CHECK_FALSE(is_long_crested(irregular));
  SeaState regular;
  regular.kind = SeaStateKind::regular;
  regular.height_m = 1.0;
  regular.period_s = 8.0;
  regular.spreading_s = 2.0;
  CHECK_NOTHROW(validate(regular));
  CHECK(is_long_crested(regular));
  CHECK_NOTHROW(validate(WaveSettings{}));
}

TEST_CASE("sea state: each invalid field throws with its name") {
  SeaState s;
  s.hs_m = 1.0;
  s.tp_s = 8.0;
  SeaState bad = s;
  bad.hs_m = -1.0;
  CHECK_THROWS_WITH_AS(validate(bad), doctest::Contains("hs_m"), std::invalid_argument);
  bad = s;
  bad.tp_s = std::numeric_limits<double>::quiet_NaN();
  CHECK_THROWS_WITH_AS(validate(bad), doctest::Contains("tp_s"), std::invalid_argument);
  bad = s;
  bad.gamma = 0.9;
  CHECK_THROWS_WITH_AS(validate(bad), doctest::Contains("gamma"), std::invalid_argument);
  bad = s;
  bad.spreading_s = 0.0;
  CHECK_THROWS_WITH_AS(validate(bad), doctest::Contains("spreading_s"), std::invalid_argument);
  bad = s;
  bad.heading_deg = std::numeric_limits<double>::infinity();
  CHECK_THROWS_WITH_AS(validate(bad), doctest::Contains("heading_deg"), std::invalid_argument);
  bad = s;
  bad.kind = SeaStateKind::regular;
  CHECK_THROWS_WITH_AS(validate(bad), doctest::Contains("height_m"), std::invalid_argument);
  WaveSettings settings;
  settings.n_directions = 20;
  CHECK_THROWS_WITH_AS(validate(settings), doctest::Contains("n_directions"), std::invalid_argument);
  settings.n_directions = kMaxDirections + 2;
  CHECK_THROWS_WITH_AS(validate(settings), doctest::Contains("[1, 361]"), std::invalid_argument);
  CHECK(is_valid_direction_count(kMaxDirections));
  CHECK(is_valid_direction_count(1));
  CHECK_FALSE(is_valid_direction_count(0));
  CHECK_FALSE(is_valid_direction_count(22));
  settings = WaveSettings{};
  settings.energy_cut = 0.0;
  CHECK_THROWS_WITH_AS(validate(settings), doctest::Contains("energy_cut"), std::invalid_argument);
}
