// Tests of engine/criteria/slip_events on hand-built stick/slip sequences.
#include "engine/criteria/slip_events.hpp"

#include <doctest/doctest.h>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

using namespace ctvsim::engine::criteria;

namespace {

constexpr double kDt_s = 0.01;      // the default time step
constexpr double kMinStick_s = 0.1; // the default slip_min_stick_s

// A recorded window built stretch by stretch, one sample per step of kDt_s.
struct Window {
  std::vector<double> t, z;
  std::vector<int> state;

  // STEPS samples held at the current height.
  Window& stick(int steps) { return append(steps, 0.0, 1); }
  // STEPS samples sliding by DZ_M in total, in equal steps.
  Window& slide(int steps, double dz_m) { return append(steps, dz_m, 2); }
  // STEPS samples off the landing, moving by DZ_M in total.
  Window& separate(int steps, double dz_m) { return append(steps, dz_m, 0); }

  // The window's slip events with stops shorter than MIN_STICK_S inside an event.
  std::vector<SlipEvent> events(double min_stick_s = kMinStick_s) const {
    return find_slip_events(t, z, state, min_stick_s);
  }

 private:
  // STEPS samples of STATE over which z changes by DZ_M.
  Window& append(int steps, double dz_m, int state_code) {
    const double z0 = z.empty() ? 0.0 : z.back();
    for (int k = 1; k <= steps; ++k) {
      t.push_back(static_cast<double>(t.size()) * kDt_s);
      z.push_back(z0 + dz_m * k / steps);
      state.push_back(state_code);
    }
    return *this;
  }
};

}  // namespace

TEST_CASE("a slide interrupted by a 0.05 s stop is one event; by a 0.2 s stick, two") {
  // Held 0.1 s, down 0.2 m in 0.2 s, stopped, down 0.2 m more, held until the end.
  const std::vector<SlipEvent> one = Window{}.stick(10).slide(20, -0.2).stick(5).slide(20, -0.2).stick(20).events();
  REQUIRE(one.size() == 1);
  CHECK(one[0].first_index == 10);
  CHECK(one[0].last_index == 54);
  CHECK(one[0].z_start_W_m == 0.0);
  CHECK(one[0].z_end_W_m == doctest::Approx(-0.4));
  CHECK(one[0].size_m == doctest::Approx(0.4));
  CHECK(one[0].path_length_m == doctest::Approx(0.4));
  CHECK_FALSE(one[0].open_at_start);
  CHECK_FALSE(one[0].open_at_end);

  const std::vector<SlipEvent> two = Window{}.stick(10).slide(20, -0.2).stick(20).slide(20, -0.2).stick(20).events();
  REQUIRE(two.size() == 2);
  CHECK(two[0].first_index == 10);
  CHECK(two[0].last_index == 29);
  CHECK(two[0].size_m == doctest::Approx(0.2));
  CHECK(two[1].first_index == 50);
  CHECK(two[1].last_index == 69);
  CHECK(two[1].z_start_W_m == doctest::Approx(-0.2));
  CHECK(two[1].size_m == doctest::Approx(0.2));
}

TEST_CASE("a stop of exactly the minimum stick time ends the event; one step less does not") {
  CHECK(Window{}.stick(10).slide(20, 0.2).stick(10).slide(20, 0.2).stick(20).events().size() == 2);
  CHECK(Window{}.stick(10).slide(20, 0.2).stick(9).slide(20, 0.2).stick(20).events().size() == 1);
}

TEST_CASE("a minimum stick time of 0: any stuck sample ends the event") {
  const Window w = Window{}.stick(10).slide(20, 0.2).stick(1).slide(20, 0.2).stick(20);
  CHECK(w.events(0.0).size() == 2);
  CHECK(w.events(kMinStick_s).size() == 1);
}

TEST_CASE("the size is the largest excursion from the start, not the net displacement") {
  SUBCASE("down 0.4 m and back up 0.3 m without stopping") {
    const std::vector<SlipEvent> events = Window{}.stick(10).slide(40, -0.4).slide(30, 0.3).stick(20).events();
    REQUIRE(events.size() == 1);
    CHECK(events[0].size_m == doctest::Approx(0.4));
    CHECK(events[0].z_end_W_m == doctest::Approx(-0.1));
    CHECK(events[0].path_length_m == doctest::Approx(0.7));
  }
  SUBCASE("the same slide reversing through zero velocity, held for two steps at the bottom") {
    const std::vector<SlipEvent> events = Window{}.stick(10).slide(40, -0.4).stick(2).slide(30, 0.3).stick(20).events();
    REQUIRE(events.size() == 1);
    CHECK(events[0].size_m == doctest::Approx(0.4));
    CHECK(events[0].path_length_m == doctest::Approx(0.7));
  }
}

TEST_CASE("separation belongs to the event: sliding, off the landing, sliding, stuck again") {
  const std::vector<SlipEvent> events = Window{}.stick(5).slide(3, 0.1).separate(4, 0.2).slide(3, 0.05).stick(20).events();
  REQUIRE(events.size() == 1);
  CHECK(events[0].first_index == 5);
  CHECK(events[0].last_index == 14);
  CHECK(events[0].size_m == doctest::Approx(0.35));
}

TEST_CASE("a window that starts mid-slip measures from its first sample") {
  const std::vector<SlipEvent> events = Window{}.slide(3, 0.6).stick(20).events();
  REQUIRE(events.size() == 1);
  CHECK(events[0].open_at_start);
  CHECK_FALSE(events[0].open_at_end);
  CHECK(events[0].z_start_W_m == doctest::Approx(0.2));
  CHECK(events[0].size_m == doctest::Approx(0.4));
}

TEST_CASE("a window that ends mid-slip measures to its last sample") {
  const std::vector<SlipEvent> events = Window{}.stick(20).slide(3, 0.45).events();
  REQUIRE(events.size() == 1);
  CHECK(events[0].open_at_end);
  CHECK(events[0].last_index == 22);
  CHECK(events[0].size_m == doctest::Approx(0.45));
}

TEST_CASE("a stop shorter than the minimum at the window's end still ends the event there") {
  const std::vector<SlipEvent> events = Window{}.stick(20).slide(10, 0.3).stick(3).events();
  REQUIRE(events.size() == 1);
  CHECK_FALSE(events[0].open_at_end);
  CHECK(events[0].last_index == 29);
  CHECK(events[0].z_end_W_m == doctest::Approx(0.3));
}

TEST_CASE("always slipping: one event open at both ends; always stuck: none") {
  const std::vector<SlipEvent> events = Window{}.slide(5, 1.0).events();
  REQUIRE(events.size() == 1);
  CHECK(events[0].open_at_start);
  CHECK(events[0].open_at_end);
  CHECK(events[0].first_index == 0);
  CHECK(events[0].last_index == 4);
  CHECK(events[0].size_m == doctest::Approx(0.8));
  CHECK(Window{}.stick(5).events().empty());
}

TEST_CASE("bad input is refused") {
  const std::vector<double> t{0.0, 0.01};
  const std::vector<double> z{0.0, 0.0};
  CHECK_THROWS_WITH_AS(find_slip_events(t, z, std::vector<int>{1, 3}, kMinStick_s),
                       doctest::Contains("contact_state[1] = 3"), std::invalid_argument);
  CHECK_THROWS_AS(find_slip_events(t, z, std::vector<int>{1}, kMinStick_s), std::invalid_argument);
  CHECK_THROWS_AS(find_slip_events(t, std::vector<double>{0.0}, std::vector<int>{1, 1}, kMinStick_s),
                  std::invalid_argument);
  CHECK_THROWS_WITH_AS(find_slip_events(t, z, std::vector<int>{1, 2}, -0.1), doctest::Contains("slip_min_stick_s"),
                       std::invalid_argument);
  CHECK_THROWS_WITH_AS(find_slip_events(t, z, std::vector<int>{1, 2}, std::numeric_limits<double>::quiet_NaN()),
                       doctest::Contains("slip_min_stick_s"), std::invalid_argument);
}
