// Tests of physics/waves/heading.cpp. Reference: docs/design/PHYSICS.md section 1 (heading =
// coming-from relative to the bow, WAMIT BETA = direction of travel, BETA = 180 deg - heading).
#include "physics/waves/heading.hpp"

#include <doctest/doctest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

using namespace ctvsim::waves;

TEST_CASE("heading: head, beam and following seas map to WAMIT BETA = 180 deg - heading exactly") {
  CHECK(propagation_angle_rad(0.0) == std::numbers::pi);         // head seas travel toward -x
  CHECK(propagation_angle_rad(90.0) == std::numbers::pi / 2.0);  // from starboard (-y), toward +y (port)
  CHECK(propagation_angle_rad(180.0) == 0.0);                    // following seas travel toward +x
  CHECK(propagation_angle_rad(270.0) == -std::numbers::pi / 2.0);  // from port, toward -y
  CHECK(propagation_angle_rad(45.0) == doctest::Approx(135.0 * std::numbers::pi / 180.0).epsilon(1e-15));
  CHECK(propagation_angle_rad(-180.0) == 0.0);
  CHECK(propagation_angle_rad(360.0) == std::numbers::pi);
}

TEST_CASE("heading: the inverse recovers the heading in [0, 360) for every degree") {
  for (int h = 0; h < 360; ++h) {
    const double back = heading_deg_from_propagation(propagation_angle_rad(h));
    CHECK(back == doctest::Approx(static_cast<double>(h)).epsilon(1e-13));
    const double beta = propagation_angle_rad(h);
    CHECK(beta > -std::numbers::pi);
    CHECK(beta <= std::numbers::pi);
  }
  CHECK(heading_deg_from_propagation(0.0) == 180.0);
  CHECK(heading_deg_from_propagation(std::numbers::pi) == 0.0);
}

TEST_CASE("heading: head seas reach the bow before the stern (direction of travel pinned physically)") {
  // A crest of eta = cos(w t - k (x cos b + y sin b)) arrives at x when w t = k x cos b; head seas
  // (heading 0) must reach the bow (x = +10 m) earlier than the origin.
  const double beta = propagation_angle_rad(0.0);
  const double k = 0.1;
  const double omega = 1.0;
  const double crest_time_bow_s = k * 10.0 * std::cos(beta) / omega;
  CHECK(crest_time_bow_s < 0.0);
  // Beam seas from starboard (heading 90): they reach starboard (y = -5 m) before port.
  const double beta_beam = propagation_angle_rad(90.0);
  CHECK(k * (-5.0) * std::sin(beta_beam) / omega < k * 5.0 * std::sin(beta_beam) / omega);
}

TEST_CASE("heading: non-finite input throws") {
  CHECK_THROWS_AS(propagation_angle_rad(std::numeric_limits<double>::quiet_NaN()), std::invalid_argument);
  CHECK_THROWS_AS(heading_deg_from_propagation(std::numeric_limits<double>::infinity()), std::invalid_argument);
}
