// Tests of tools/campaign/sea_state_reader.cpp: sea states and headings, and their validation rules.
#include "tools/campaign/sea_state_reader.hpp"

#include <cmath>

#include "tests/tools/campaign/campaign_fixture.hpp"

namespace ctvsim::campaign::test {

TEST_CASE("rule: hs_m in (0, 30] m and tp_s in (0, 60] s") {
  const Json campaign = read_fixture("campaign.json");
  check_single_error(with(campaign, "/sea_states/0/hs_m", 0), "campaign.json", "/sea_states/0/hs_m", "(0, 30]");
  check_single_error(with(campaign, "/sea_states/0/hs_m", -1.75), "campaign.json", "/sea_states/0/hs_m", "(0, 30]");
  check_single_error(with(campaign, "/sea_states/0/tp_s", 0), "campaign.json", "/sea_states/0/tp_s", "(0, 60]");
  // Found by the fuzzer: an Hs beyond the spectrum's own range once escaped as an exception.
  check_single_error(with(campaign, "/sea_states/0/hs_m", 1175), "campaign.json", "/sea_states/0/hs_m", "(0, 30]");
  check_single_error(with(campaign, "/sea_states/0/tp_s", 1e4), "campaign.json", "/sea_states/0/tp_s", "(0, 60]");
  check_valid(with(campaign, "/sea_states/0/hs_m", 30));
  check_single_error(with(campaign, "/sea_states/0/hs_m", "1.75"), "campaign.json", "/sea_states/0/hs_m", "number");
  check_single_error(without(campaign, "/sea_states/0/tp_s"), "campaign.json", "/sea_states/0/tp_s", "required");
}

TEST_CASE("rule: regular wave height_m and period_s must be positive") {
  const Json campaign = read_fixture("campaign.json");
  check_single_error(with(campaign, "/sea_states/1/height_m", 0), "campaign.json", "/sea_states/1/height_m", "> 0");
  check_single_error(with(campaign, "/sea_states/1/period_s", -8), "campaign.json", "/sea_states/1/period_s", "> 0");
}

TEST_CASE("rule: gamma must be in [1, 10]") {
  const Json campaign = read_fixture("campaign.json");
  check_single_error(with(campaign, "/sea_states/0/gamma", 0.99), "campaign.json", "/sea_states/0/gamma", "[1, 10]");
  check_single_error(with(campaign, "/sea_states/0/gamma", 10.01), "campaign.json", "/sea_states/0/gamma", "[1, 10]");
  check_valid(with(campaign, "/sea_states/0/gamma", 1));
  check_valid(with(campaign, "/sea_states/0/gamma", 10));
}

TEST_CASE("rule: spreading_s must be in [1, 1000] (the spreading's own bound) or \"long_crested\"") {
  const Json campaign = read_fixture("campaign.json");
  check_single_error(with(campaign, "/sea_states/0/spreading_s", 0.5), "campaign.json", "/sea_states/0/spreading_s",
                     "\"long_crested\"");
  check_single_error(with(campaign, "/sea_states/0/spreading_s", "long-crested"), "campaign.json",
                     "/sea_states/0/spreading_s", "[1, 1000]");
  check_single_error(with(campaign, "/sea_states/0/spreading_s", 1001), "campaign.json", "/sea_states/0/spreading_s",
                     "[1, 1000]");
  check_valid(with(campaign, "/sea_states/0/spreading_s", 1000));
  check_valid(with(campaign, "/sea_states/0/spreading_s", 1));
  const scheduler::Campaign c = parse_fixture(with(campaign, "/sea_states/0/spreading_s", "long_crested"));
  CHECK(std::isinf(c.sea_states[0].spreading_s));
}

TEST_CASE("rule: a sea state is either irregular or regular, and the list is not empty") {
  const Json campaign = read_fixture("campaign.json");
  check_single_error(with(campaign, "/sea_states/0/period_s", 8), "campaign.json", "/sea_states/0", "mixes");
  check_single_error(with(campaign, "/sea_states", Json::array()), "campaign.json", "/sea_states", "non-empty");
  check_single_error(with(campaign, "/sea_states/1", 3), "campaign.json", "/sea_states/1", "object");
  check_single_error(without(campaign, "/sea_states"), "campaign.json", "/sea_states", "required");
}

TEST_CASE("rule: headings must be in [0, 360) and distinct") {
  const Json campaign = read_fixture("campaign.json");
  check_single_error(with(campaign, "/headings_deg/2", 360), "campaign.json", "/headings_deg/2", "[0, 360)");
  check_single_error(with(campaign, "/headings_deg/0", -1), "campaign.json", "/headings_deg/0", "[0, 360)");
  check_single_error(with(campaign, "/headings_deg/2", "180"), "campaign.json", "/headings_deg/2", "[0, 360)");
  check_single_error(with(campaign, "/headings_deg/2", 90), "campaign.json", "/headings_deg/2", "distinct");
  check_single_error(with(campaign, "/headings_deg", Json::array()), "campaign.json", "/headings_deg", "non-empty");
  check_valid(with(campaign, "/headings_deg/2", 359.99));
}

TEST_CASE("headings from/to/step expand inclusively and are checked") {
  const Json campaign = with(read_fixture("campaign.json"), "/headings_deg", {{"from", 0}, {"to", 180}, {"step", 45}});
  const scheduler::Campaign c = parse_fixture(campaign);
  CHECK(c.headings_deg == std::vector<double>{0, 45, 90, 135, 180});
  CHECK(Json::parse(c.resolved_json)["headings_deg"] == Json::array({0.0, 45.0, 90.0, 135.0, 180.0}));
  CHECK(parse_fixture(with(campaign, "/headings_deg/to", 170)).headings_deg == std::vector<double>{0, 45, 90, 135});
  CHECK(parse_fixture(with(campaign, "/headings_deg/step", 15)).headings_deg.size() == 13);
  check_single_error(with(campaign, "/headings_deg/to", 360), "campaign.json", "/headings_deg/to", "[0, 360)");
  check_single_error(with(campaign, "/headings_deg/from", -10), "campaign.json", "/headings_deg/from", "[0, 360)");
  check_single_error(with(campaign, "/headings_deg/step", 0), "campaign.json", "/headings_deg/step", "> 0");
  check_single_error(with(with(campaign, "/headings_deg/to", 10), "/headings_deg/from", 20), "campaign.json",
                     "/headings_deg/to", ">= from");
  check_single_error(with(campaign, "/headings_deg/step", 1e-6), "campaign.json", "/headings_deg/step",
                     std::to_string(kMaxHeadings));
  check_single_error(with(campaign, "/headings_deg/by", 1), "campaign.json", "/headings_deg/by", "unknown");
}

}  // namespace ctvsim::campaign::test
