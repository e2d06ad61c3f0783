// Tests of tools/campaign/landing_reader.cpp: tubes, pile and contact law, and their rules.
#include "tools/campaign/landing_reader.hpp"

#include "tests/tools/campaign/campaign_fixture.hpp"

namespace ctvsim::campaign::test {

namespace {

// The fixture campaign with the fixture landing inline at /landing.
Json campaign_with_inline_landing() {
  Json campaign = read_fixture("campaign.json");
  campaign["landing"] = read_fixture("landing.json");
  return campaign;
}

// A compliant contact law: a stiffening fender curve (deflection m, force kN).
Json compliant(Json campaign) {
  campaign["landing"]["contact"]["model"] = "compliant";
  campaign["landing"]["contact"]["force_deflection"] = Json::array({{0.0, 0.0}, {0.05, 40.0}, {0.1, 120.0}});
  campaign["landing"]["contact"]["damping_kN_s_m"] = 15.0;
  return campaign;
}

}  // namespace

TEST_CASE("the landing resolves to SI") {
  const scheduler::Campaign c = parse_fixture(compliant(campaign_with_inline_landing()));
  CHECK(c.landing.tube_diameter_m == 0.4);
  CHECK(c.landing.tube_spacing_m == 0.9);
  CHECK(c.landing.pile_diameter_m == 6.0);
  CHECK(c.landing.contact.model == engine::ContactModel::compliant);
  REQUIRE(c.landing.contact.force_deflection_m_N.size() == 3);
  CHECK(c.landing.contact.force_deflection_m_N[2].first == 0.1);
  CHECK(c.landing.contact.force_deflection_m_N[2].second == 120e3);
  CHECK(c.landing.contact.damping_N_s_m == 15e3);
  CHECK(c.landing.name == "fixture-landing");
}

TEST_CASE("rule: mu_dynamic must not exceed mu_static, and neither may be negative") {
  const Json campaign = campaign_with_inline_landing();
  check_single_error(with(campaign, "/landing/contact/mu_dynamic", 0.81), "campaign.json",
                     "/landing/contact/mu_dynamic", "mu_static");
  check_single_error(with(campaign, "/landing/contact/mu_dynamic", -0.1), "campaign.json",
                     "/landing/contact/mu_dynamic", "in [0, 10]");
  check_single_error(with(with(campaign, "/landing/contact/mu_static", -0.1), "/landing/contact/mu_dynamic", 0.0),
                     "campaign.json", "/landing/contact/mu_static", "in [0, 10]");
  check_valid(with(campaign, "/landing/contact/mu_dynamic", 0.8));
}

TEST_CASE("rule: a compliant contact needs an increasing force-deflection curve") {
  const Json campaign = compliant(campaign_with_inline_landing());
  check_valid(campaign);
  check_single_error(without(campaign, "/landing/contact/force_deflection"), "campaign.json",
                     "/landing/contact/force_deflection", "compliant");
  check_single_error(with(campaign, "/landing/contact/force_deflection/2/0", 0.05), "campaign.json",
                     "/landing/contact/force_deflection/2", "deflections must increase strictly");
  check_single_error(with(campaign, "/landing/contact/force_deflection/2/1", 10), "campaign.json",
                     "/landing/contact/force_deflection/2", "forces must increase strictly");
  // A flat curve: the compliant fender (physics/contact) refuses it, so the reader does too.
  check_single_error(with(campaign, "/landing/contact/force_deflection/2/1", 40), "campaign.json",
                     "/landing/contact/force_deflection/2", "forces must increase strictly");
  check_single_error(with(campaign, "/landing/contact/force_deflection/0/1", 5), "campaign.json",
                     "/landing/contact/force_deflection/0", "no force at zero deflection");
  check_valid(with(campaign, "/landing/contact/force_deflection", Json::array({{0.05, 40.0}, {0.1, 120.0}})));
  check_single_error(with(campaign, "/landing/contact/force_deflection", Json::array({{0.05, 0.0}, {0.1, 120.0}})),
                     "campaign.json", "/landing/contact/force_deflection/0", "forces must increase strictly");
  check_single_error(with(campaign, "/landing/contact/force_deflection/1", Json::array({0.05})), "campaign.json",
                     "/landing/contact/force_deflection/1", "[deflection_m");
  check_single_error(with(campaign, "/landing/contact/model", "elastic"), "campaign.json", "/landing/contact/model",
                     "\"compliant\"");
  check_single_error(with(campaign, "/landing/contact/damping_kN_s_m", -1), "campaign.json",
                     "/landing/contact/damping_kN_s_m", "in [0, 1000000]");
}

TEST_CASE("rule: tube geometry") {
  const Json campaign = campaign_with_inline_landing();
  check_single_error(with(campaign, "/landing/tubes/diameter_m", 0), "campaign.json", "/landing/tubes/diameter_m",
                     "in (0, 5]");
  check_single_error(with(campaign, "/landing/tubes/spacing_m", 0.4), "campaign.json", "/landing/tubes/spacing_m",
                     "overlap");
  check_single_error(with(campaign, "/landing/tubes/top_z_m", -3), "campaign.json", "/landing/tubes/top_z_m",
                     "above bottom_z_m");
  check_single_error(without(campaign, "/landing/tubes"), "campaign.json", "/landing/tubes", "required");
  check_single_error(with(campaign, "/landing/pile_diameter_m", -6), "campaign.json", "/landing/pile_diameter_m",
                     "in (0, 50]");
  check_single_error(with(campaign, "/landing/contact/friction", 0.7), "campaign.json", "/landing/contact/friction",
                     "unknown");
}

TEST_CASE("rule: the fender must not fit between the tubes") {
  // Fixture fender: width 0.6 m + 2 x 0.25 m radius = 1.1 m; gap = spacing - 0.4 m.
  const Json campaign = campaign_with_inline_landing();
  check_valid(with(campaign, "/landing/tubes/spacing_m", 1.49));
  check_single_error(with(campaign, "/landing/tubes/spacing_m", 1.5), "campaign.json", "/landing/tubes/spacing_m",
                     "pass between the tubes");
  // Reported against the landing file when the landing is a file.
  const Json wide = with(read_fixture("landing.json"), "/tubes/spacing_m", 2.0);
  MemoryFileSource files;
  files.add("f/vessel.json", read_fixture("vessel.json").dump());
  files.add("f/landing.json", wide.dump());
  add_box_database(files, "f/hydro/box");
  try {
    parse_campaign(read_fixture("campaign.json").dump(), "f/campaign.json", files);
    FAIL("expected the fender-gap error");
  } catch (const ValidationErrors& e) {
    REQUIRE(e.errors().size() == 1);
    CHECK(e.errors()[0].file == "f/landing.json");
    CHECK(e.errors()[0].json_path == "/tubes/spacing_m");
  }
}

TEST_CASE("a null landing means no contact: the vessel floats free") {
  const scheduler::Campaign c = parse_fixture(with(read_fixture("campaign.json"), "/landing", nullptr));
  CHECK_FALSE(c.landing.contact_enabled);
  CHECK(Json::parse(c.resolved_json)["landing"].is_null());
  CHECK(parse_fixture(read_fixture("campaign.json")).landing.contact_enabled);
  check_single_error(with(read_fixture("campaign.json"), "/landing", false), "campaign.json", "/landing", "or null");
}

TEST_CASE("rule: every landing input lies in its physical range") {
  const Json campaign = compliant(campaign_with_inline_landing());
  check_valid(campaign);
  struct Case {
    const char* pointer;                                         // the value set, below /landing
    double value;
    const char* error_at;                                        // where the error is reported, below /landing
    const char* allowed;                                         // part of the allowed-text
  };
  const Case cases[] = {
      {"/tubes/top_z_m", 1e154, "/tubes/top_z_m", "in [-100, 100]"},
      {"/tubes/bottom_z_m", -1e154, "/tubes/bottom_z_m", "in [-100, 100]"},
      {"/tubes/x_m", 1e154, "/tubes/x_m", "in [-100, 100]"},
      {"/tubes/diameter_m", 1e3, "/tubes/diameter_m", "in (0, 5]"},
      {"/tubes/spacing_m", 1e154, "/tubes/spacing_m", "in (0, 20]"},
      {"/pile_diameter_m", 1e6, "/pile_diameter_m", "in (0, 50]"},
      {"/contact/mu_static", 1e154, "/contact/mu_static", "in [0, 10]"},
      {"/contact/stick_speed_m_s", 1e154, "/contact/stick_speed_m_s", "in (0, 10]"},
      {"/contact/damping_kN_s_m", 1e154, "/contact/damping_kN_s_m", "in [0, 1000000]"},
      {"/contact/force_deflection/2/0", 1e154, "/contact/force_deflection/2", "deflection_m in [0, 5]"},
      {"/contact/force_deflection/2/1", 1e154, "/contact/force_deflection/2", "force_kN in [0, 100000]"},
  };
  for (const Case& c : cases) {
    INFO(c.pointer << " = " << c.value);
    check_single_error(with(campaign, std::string("/landing") + c.pointer, c.value), "campaign.json",
                       std::string("/landing") + c.error_at, c.allowed);
  }
  check_valid(with(with(campaign, "/landing/tubes/top_z_m", 100), "/landing/tubes/bottom_z_m", -100));
}

TEST_CASE("a landing file's out-of-range geometry is reported against that file") {
  MemoryFileSource files;
  files.add("f/vessel.json", read_fixture("vessel.json").dump());
  files.add("f/landing.json", with(read_fixture("landing.json"), "/tubes/top_z_m", 1e154).dump());
  add_box_database(files, "f/hydro/box");
  try {
    parse_campaign(read_fixture("campaign.json").dump(), "f/campaign.json", files);
    FAIL("expected the tube height error");
  } catch (const ValidationErrors& e) {
    INFO(e.what());
    REQUIRE(e.errors().size() == 1);
    CHECK(e.errors()[0].file == "f/landing.json");
    CHECK(e.errors()[0].json_path == "/tubes/top_z_m");
    CHECK(e.errors()[0].value == "1e+154");
    CHECK(e.errors()[0].allowed.find("in [-100, 100] (m, world frame)") != std::string::npos);
  }
}

}  // namespace ctvsim::campaign::test
