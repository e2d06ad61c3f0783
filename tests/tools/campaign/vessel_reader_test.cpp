// Tests of tools/campaign/vessel_reader.cpp and hydro_database_check.cpp: the vessel's rules.
#include "tools/campaign/vessel_reader.hpp"

#include "tests/tools/campaign/campaign_fixture.hpp"

namespace ctvsim::campaign::test {

namespace {

// The fixture campaign with the fixture vessel inline at /vessel.
Json campaign_with_inline_vessel() {
  Json campaign = read_fixture("campaign.json");
  campaign["vessel"] = read_fixture("vessel.json");
  return campaign;
}

// Errors of the fixture campaign whose vessel FILE (fixtures/vessel.json) holds VESSEL, files in memory.
std::vector<ValidationError> errors_with_vessel_file(const Json& vessel) {
  MemoryFileSource files;
  files.add("f/vessel.json", vessel.dump());
  files.add("f/landing.json", read_fixture("landing.json").dump());
  add_box_database(files, "f/hydro/box");
  try {
    parse_campaign(read_fixture("campaign.json").dump(), "f/campaign.json", files);
  } catch (const ValidationErrors& e) {
    return e.errors();
  }
  return {};
}

}  // namespace

TEST_CASE("dof names map to WAMIT order") {
  CHECK(dof_from_name("surge") == engine::Dof::surge);
  CHECK(dof_from_name("yaw") == engine::Dof::yaw);
  CHECK_FALSE(dof_from_name("Roll").has_value());
}

TEST_CASE("rule: the vessel mass must be positive") {
  const Json campaign = campaign_with_inline_vessel();
  check_single_error(with(campaign, "/vessel/mass_t", 0), "campaign.json", "/vessel/mass_t", "in (0, 100000]");
  check_single_error(with(campaign, "/vessel/mass_t", -100), "campaign.json", "/vessel/mass_t", "in (0, 100000]");
  check_single_error(without(campaign, "/vessel/mass_t"), "campaign.json", "/vessel/mass_t", "required");
}

TEST_CASE("errors inside a vessel file name that file and a path from its root") {
  const std::vector<ValidationError> errors = errors_with_vessel_file(with(read_fixture("vessel.json"), "/mass_t", -1));
  INFO(all_text(errors));
  REQUIRE(errors.size() == 1);
  CHECK(errors[0].file == "f/vessel.json");
  CHECK(errors[0].json_path == "/mass_t");
  CHECK(errors[0].value == "-1");
  CHECK(errors_with_vessel_file(read_fixture("vessel.json")).empty());
}

TEST_CASE("rule: a vessel file needs its schema; unknown keys in it are errors") {
  const std::vector<ValidationError> missing = errors_with_vessel_file(without(read_fixture("vessel.json"), "/schema"));
  REQUIRE(missing.size() == 1);
  CHECK(missing[0].json_path == "/schema");
  const std::vector<ValidationError> wrong =
      errors_with_vessel_file(with(read_fixture("vessel.json"), "/schema", "ctvsim.landing/1"));
  REQUIRE(wrong.size() == 1);
  CHECK(wrong[0].allowed.find("ctvsim.vessel/1") != std::string::npos);
  const std::vector<ValidationError> unknown =
      errors_with_vessel_file(with(read_fixture("vessel.json"), "/hydro/prefix", "x"));
  REQUIRE(unknown.size() == 1);
  CHECK(unknown[0].json_path == "/hydro/prefix");
  CHECK(unknown[0].file == "f/vessel.json");
}

TEST_CASE("rule: exactly one of radii_of_gyration_m and inertia_t_m2") {
  const Json campaign = campaign_with_inline_vessel();
  check_single_error(without(campaign, "/vessel/radii_of_gyration_m"), "campaign.json", "/vessel/radii_of_gyration_m",
                     "exactly one");
  const Json tensor = Json::array({{992.25, 0, 0}, {0, 3906.25, 0}, {0, 0, 3906.25}});
  check_single_error(with(campaign, "/vessel/inertia_t_m2", tensor), "campaign.json", "/vessel/radii_of_gyration_m",
                     "exactly one");
  const Json with_tensor = with(without(campaign, "/vessel/radii_of_gyration_m"), "/vessel/inertia_t_m2", tensor);
  const scheduler::Campaign c = parse_fixture(with_tensor);
  CHECK(c.vessel.mass.inertia_G_kg_m2(0, 0) == doctest::Approx(992.25e3));
  CHECK(c.vessel.mass.inertia_G_kg_m2 == parse_fixture(campaign).vessel.mass.inertia_G_kg_m2);
  check_single_error(with(with_tensor, "/vessel/inertia_t_m2/0/1", 5), "campaign.json", "/vessel/inertia_t_m2",
                     "symmetric positive definite");
  check_single_error(with(with_tensor, "/vessel/inertia_t_m2/2/2", -1), "campaign.json", "/vessel/inertia_t_m2",
                     "symmetric positive definite");
  check_single_error(with(with_tensor, "/vessel/inertia_t_m2/1", Json::array({0, 1})), "campaign.json",
                     "/vessel/inertia_t_m2/1", "row of 3");
  check_single_error(with(campaign, "/vessel/radii_of_gyration_m/1", 0), "campaign.json",
                     "/vessel/radii_of_gyration_m/1", "in (0, 100]");
  check_single_error(with(campaign, "/vessel/centre_of_gravity_m", Json::array({0, 0})), "campaign.json",
                     "/vessel/centre_of_gravity_m", "3 numbers");
}

TEST_CASE("rule: free_dofs are distinct names surge..yaw") {
  const Json campaign = campaign_with_inline_vessel();
  check_single_error(with(campaign, "/vessel/free_dofs/1", "heaving"), "campaign.json", "/vessel/free_dofs/1",
                     "one of surge");
  check_single_error(with(campaign, "/vessel/free_dofs/1", "surge"), "campaign.json", "/vessel/free_dofs/1", "repeats");
  check_single_error(with(campaign, "/vessel/free_dofs", Json::array()), "campaign.json", "/vessel/free_dofs",
                     "non-empty");
  const scheduler::Campaign c = parse_fixture(with(campaign, "/vessel/free_dofs", {"yaw", "surge", "sway"}));
  CHECK(c.vessel.free_dofs == std::array<bool, 6>{true, true, false, false, false, true});
  CHECK(Json::parse(c.resolved_json)["vessel"]["free_dofs"] == Json::array({"surge", "sway", "yaw"}));
}

TEST_CASE("restoring overrides are optional each, and positive on the diagonal") {
  const Json campaign = campaign_with_inline_vessel();
  const scheduler::Campaign c = parse_fixture(without(campaign, "/vessel/restoring/K35_kN_rad"));
  CHECK_FALSE(c.vessel.restoring.K35_N_rad.has_value());
  CHECK(c.vessel.restoring.K33_N_m.has_value());
  check_single_error(with(campaign, "/vessel/restoring/K44_kN_m_rad", 0), "campaign.json",
                     "/vessel/restoring/K44_kN_m_rad", "in (0, 10000000000]");
  check_valid(with(campaign, "/vessel/restoring/K35_kN_rad", -700));
  check_single_error(with(campaign, "/vessel/restoring/K34_kN_rad", 1), "campaign.json", "/vessel/restoring/K34_kN_rad",
                     "unknown");
}

TEST_CASE("damping tables take DOF names and non-negative SI values") {
  const Json campaign = campaign_with_inline_vessel();
  const scheduler::Campaign c = parse_fixture(with(campaign, "/vessel/damping/linear", {{"heave", 2.5e4}}));
  CHECK(c.vessel.damping.linear[2] == 2.5e4);
  CHECK(c.vessel.damping.quadratic[3] == 1.5e6);
  check_single_error(with(campaign, "/vessel/damping/quadratic/roll", -1), "campaign.json",
                     "/vessel/damping/quadratic/roll", "in [0, 1000000000000]");
  check_single_error(with(campaign, "/vessel/damping/quadratic/rol", 1), "campaign.json",
                     "/vessel/damping/quadratic/rol", "unknown");
  check_single_error(with(campaign, "/vessel/damping/cubic", Json::object()), "campaign.json", "/vessel/damping/cubic",
                     "unknown");
}

TEST_CASE("propulsion and fender checks") {
  const Json campaign = campaign_with_inline_vessel();
  check_single_error(with(campaign, "/vessel/propulsion/bollard_pull_t", 0), "campaign.json",
                     "/vessel/propulsion/bollard_pull_t", "in (0, 1000]");
  check_single_error(with(campaign, "/vessel/propulsion/propellers_m", Json::array()), "campaign.json",
                     "/vessel/propulsion/propellers_m", "non-empty");
  check_single_error(with(campaign, "/vessel/propulsion/propellers_m/1", Json::array({1, 2})), "campaign.json",
                     "/vessel/propulsion/propellers_m/1", "[x, y, z]");
  check_single_error(with(campaign, "/vessel/fender/width_m", 0), "campaign.json", "/vessel/fender/width_m",
                     "in (0, 20]");
  check_single_error(without(campaign, "/vessel/fender/position_m"), "campaign.json", "/vessel/fender/position_m",
                     "required");
  check_single_error(with(campaign, "/vessel/hydro/body", 0), "campaign.json", "/vessel/hydro/body", "[1, 100]");
  check_single_error(with(campaign, "/vessel/hydro/infinite_frequency", "none"), "campaign.json",
                     "/vessel/hydro/infinite_frequency", "\"ogilvie\"");
  CHECK(parse_fixture(campaign).vessel.hydro.port_starboard_symmetric);
  CHECK_FALSE(parse_fixture(with(campaign, "/vessel/hydro/port_starboard_symmetric", false))
                  .vessel.hydro.port_starboard_symmetric);
  check_single_error(with(campaign, "/vessel/hydro/port_starboard_symmetric", "yes"), "campaign.json",
                     "/vessel/hydro/port_starboard_symmetric", "true or false");
}

TEST_CASE("rule: the hydrodynamic database files must exist") {
  const Json campaign = campaign_with_inline_vessel();
  const Json absent = with(campaign, "/vessel/hydro/database", "hydro/no_such_db");
  const std::vector<ValidationError> errors = errors_of(absent);
  INFO(all_text(errors));
  CHECK(count_at(errors, "campaign.json", "/vessel/hydro/database") == 2);  // .1 and .3; .hst not needed
  CHECK(errors.size() == 2);
  CHECK(all_text(errors).find("hydro/no_such_db.1") != std::string::npos);
  CHECK(all_text(errors).find("hydro/no_such_db.3") != std::string::npos);
  // Without a K33 override the heave restoring comes from PREFIX.hst, which must then exist.
  const Json needs_hst = with(without(campaign, "/vessel/restoring/K33_kN_m"), "/vessel/hydro/database", "hydro/no_such_db");
  CHECK(count_at(errors_of(needs_hst), "campaign.json", "/vessel/hydro/database") == 3);
  check_single_error(with(campaign, "/vessel/hydro/drift_database", "hydro/heave_only"), "campaign.json",
                     "/vessel/hydro/drift_database", "mean-drift");
  check_valid(without(campaign, "/vessel/hydro/drift_database"));
  CHECK(parse_fixture(without(campaign, "/vessel/hydro/drift_database")).vessel.hydro.drift_prefix.empty());
  check_single_error(without(campaign, "/vessel/hydro/database"), "campaign.json", "/vessel/hydro/database", "required");
}

TEST_CASE("rule: the database must hold every DOF the vessel frees") {
  // hydro/heave_only.1 has added mass and damping for heave only.
  const Json campaign = with(campaign_with_inline_vessel(), "/vessel/hydro/database", "hydro/heave_only");
  const std::vector<ValidationError> errors = errors_of(campaign);
  INFO(all_text(errors));
  CHECK(errors.size() == 3);  // surge, roll, pitch
  CHECK(count_at(errors, "campaign.json", "/vessel/hydro/database") == 3);
  CHECK(all_text(errors).find("free DOF surge") != std::string::npos);
  CHECK(all_text(errors).find("free DOF roll") != std::string::npos);
  CHECK(all_text(errors).find("free DOF pitch") != std::string::npos);
  CHECK(all_text(errors).find("free DOF heave") == std::string::npos);
  check_valid(with(campaign, "/vessel/free_dofs", {"heave"}));
}

TEST_CASE("rule: the database must parse as WAMIT output and hold the vessel's body") {
  const Json campaign = campaign_with_inline_vessel();
  check_single_error(with(campaign, "/vessel/hydro/body", 2), "campaign.json", "/vessel/hydro/body", "it has 1");
  MemoryFileSource files;
  files.add("f/landing.json", read_fixture("landing.json").dump());
  add_box_database(files, "f/hydro/box");
  files.add("f/hydro/box.1", fixture_text("hydro/box.1") + " 8.0 1 1 not-a-number 1.0\n");
  const Json vessel = read_fixture("vessel.json");
  files.add("f/vessel.json", vessel.dump());
  try {
    parse_campaign(read_fixture("campaign.json").dump(), "f/campaign.json", files);
    FAIL("expected a database error");
  } catch (const ValidationErrors& e) {
    INFO(e.what());
    REQUIRE(e.errors().size() == 1);
    CHECK(e.errors()[0].file == "f/vessel.json");
    CHECK(e.errors()[0].json_path == "/hydro/database");
    CHECK(e.errors()[0].allowed.find("readable WAMIT database") != std::string::npos);
  }
}

TEST_CASE("the WAMIT reference runs pass the database check") {
  const std::filesystem::path sphere = std::filesystem::path(CTVSIM_VALIDATION_DIR) / "wamit" / "Sphere" / "sphere";
  const std::filesystem::path rm3 = std::filesystem::path(CTVSIM_VALIDATION_DIR) / "wamit" / "RM3" / "rm3";
  REQUIRE_MESSAGE(std::filesystem::exists(sphere.string() + ".1"), "missing: the WAMIT sphere run (tests/data/wamit)");
  REQUIRE_MESSAGE(std::filesystem::exists(rm3.string() + ".1"), "missing: the WAMIT RM3 run (tests/data/wamit)");
  Json campaign = campaign_with_inline_vessel();
  campaign = without(campaign, "/vessel/hydro/drift_database");
  campaign = with(campaign, "/vessel/hydro/database", sphere.generic_string());
  campaign = with(campaign, "/vessel/free_dofs", {"surge", "sway", "heave", "roll", "pitch", "yaw"});
  campaign = with(campaign, "/waves/cap_at_database", true);  // RM3's frequencies end at 5.2 rad/s
  // The Sphere run is for 50 m of water (its .out), RM3 for deep water.
  check_single_error(campaign, "campaign.json", "/vessel/hydro/database", "water depth 50 m");
  check_valid(with(campaign, "/site/water_depth_m", 50));
  campaign = with(campaign, "/site/water_depth_m", "infinite");
  campaign = with(campaign, "/vessel/hydro/database", rm3.generic_string());
  check_valid(with(campaign, "/vessel/hydro/body", 2));
  check_single_error(with(campaign, "/vessel/hydro/body", 3), "campaign.json", "/vessel/hydro/body", "it has 2");
}

TEST_CASE("rule: every vessel input lies in its physical range") {
  const Json campaign = campaign_with_inline_vessel();
  struct Case {
    const char* pointer;                                         // the value set, below /vessel
    double value;
    const char* error_at;                                        // where the error is reported, below /vessel
    const char* allowed;                                         // part of the allowed-text
  };
  const Case cases[] = {
      {"/mass_t", 1e154, "/mass_t", "in (0, 100000]"},
      {"/centre_of_gravity_m/2", 1e154, "/centre_of_gravity_m/2", "in [-100, 100]"},
      {"/centre_of_gravity_m/0", -101, "/centre_of_gravity_m/0", "in [-100, 100]"},
      {"/radii_of_gyration_m/1", 1e154, "/radii_of_gyration_m/1", "in (0, 100]"},
      {"/restoring/K33_kN_m", 1e154, "/restoring/K33_kN_m", "in (0, 10000000]"},
      {"/restoring/K55_kN_m_rad", 1e154, "/restoring/K55_kN_m_rad", "in (0, 10000000000]"},
      {"/restoring/K35_kN_rad", -1e154, "/restoring/K35_kN_rad", "in [-10000000000, 10000000000]"},
      {"/damping/quadratic/roll", 1e154, "/damping/quadratic/roll", "in [0, 1000000000000]"},
      {"/propulsion/bollard_pull_t", 1e154, "/propulsion/bollard_pull_t", "in (0, 1000]"},
      {"/propulsion/propellers_m/0/2", 1e154, "/propulsion/propellers_m/0", "each in [-100, 100]"},
      {"/fender/position_m/0", 1e154, "/fender/position_m/0", "in [-100, 100]"},
      {"/fender/width_m", 1e154, "/fender/width_m", "in (0, 20]"},
      {"/fender/radius_m", 1e154, "/fender/radius_m", "in (0, 5]"},
  };
  for (const Case& c : cases) {
    INFO(c.pointer << " = " << c.value);
    check_single_error(with(campaign, std::string("/vessel") + c.pointer, c.value), "campaign.json",
                       std::string("/vessel") + c.error_at, c.allowed);
  }
  // An inertia tensor whose radii of gyration exceed the range (sqrt(1e160 / 100 t)).
  const Json huge = Json::array({{1e160, 0, 0}, {0, 3906.25, 0}, {0, 0, 3906.25}});
  check_single_error(with(without(campaign, "/vessel/radii_of_gyration_m"), "/vessel/inertia_t_m2", huge),
                     "campaign.json", "/vessel/inertia_t_m2", "radii of gyration");
}

TEST_CASE("rule: a free heave, roll or pitch needs restoring, from the .hst or an override") {
  // The fixture vessel overrides every term; without the overrides the restoring comes from box.hst.
  Json vessel = read_fixture("vessel.json");
  vessel.erase("restoring");
  CHECK(errors_with_vessel_file(vessel).empty());
  const std::string hst = fixture_text("hydro/box.hst");
  // The .hst text with the line starting ROW_COL replaced by LINE ("" = the line removed).
  const auto hst_with = [&](const std::string& row_col, const std::string& line) {
    const std::size_t at = hst.find(row_col);
    REQUIRE(at != std::string::npos);
    const std::size_t end = hst.find('\n', at) + 1;
    return hst.substr(0, at) + (line.empty() ? std::string() : line + "\n") + hst.substr(end);
  };
  struct Case {
    std::string hst;                                             // the .hst text
    const char* dof;                                             // the DOF left without restoring
    const char* key;                                             // the override that would fix it
  };
  const Case cases[] = {
      {hst_with("     3     3", ""), "heave", "/restoring/K33_kN_m"},  // no (3,3) line
      {hst_with("     4     4", "     4     4  0.000000E+00"), "roll", "/restoring/K44_kN_m_rad"},
      {hst_with("     5     5", "     5     5 -2.000000E+00"), "pitch", "/restoring/K55_kN_m_rad"},
  };
  for (const Case& c : cases) {
    INFO(c.dof);
    MemoryFileSource files;
    files.add("f/vessel.json", vessel.dump());
    files.add("f/landing.json", read_fixture("landing.json").dump());
    add_box_database(files, "f/hydro/box");
    files.add("f/hydro/box.hst", c.hst);
    std::vector<ValidationError> errors;
    try {
      parse_campaign(read_fixture("campaign.json").dump(), "f/campaign.json", files);
    } catch (const ValidationErrors& e) {
      errors = e.errors();
    }
    INFO(all_text(errors));
    REQUIRE(errors.size() == 1);
    CHECK(errors[0].file == "f/vessel.json");
    CHECK(errors[0].json_path == "/hydro/database");
    CHECK(errors[0].allowed.find(std::string("free ") + c.dof + " no restoring") != std::string::npos);
    CHECK(errors[0].allowed.find(c.key) != std::string::npos);
    // The override fixes it.
    Json fixed = vessel;
    fixed[Json::json_pointer(c.key)] = 1000.0;
    files.add("f/vessel.json", fixed.dump());
    CHECK_NOTHROW(parse_campaign(read_fixture("campaign.json").dump(), "f/campaign.json", files));
  }
}

}  // namespace ctvsim::campaign::test
