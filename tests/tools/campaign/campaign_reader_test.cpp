// Tests of tools/campaign/campaign_reader.cpp: resolution, SI conversion, defaults, fingerprint,
// and the campaign-level validation rules (each test fails if its rule is removed).
#include "tools/campaign/campaign_reader.hpp"

#include <cmath>

#include "tests/tools/campaign/campaign_fixture.hpp"

namespace ctvsim::campaign::test {

TEST_CASE("the fixture campaign is valid and resolves its files relative to the campaign") {
  const scheduler::Campaign c = parse_fixture(read_fixture("campaign.json"));
  CHECK(c.name == "fixture");
  CHECK(c.seed == 42);
  CHECK(c.vessel.name == "fixture-ctv");
  CHECK(c.vessel.source_file == (fixtures_dir() / "vessel.json").lexically_normal());
  CHECK(c.vessel.hydro.prefix == (fixtures_dir() / "hydro/box").lexically_normal());
  CHECK(c.landing.source_file == (fixtures_dir() / "landing.json").lexically_normal());
  CHECK(c.output.database == (fixtures_dir() / "fixture.sqlite").lexically_normal());
  CHECK(c.output.time_series == scheduler::TimeSeriesKeep::worst);
  REQUIRE(c.sea_states.size() == 2);
  CHECK_FALSE(c.sea_states[0].regular);
  CHECK(c.sea_states[0].spreading_s == 10.0);
  CHECK(c.sea_states[1].regular);
  CHECK(c.sea_states[1].height_m == 1.0);
  CHECK(c.headings_deg == std::vector<double>{0.0, 90.0, 180.0});
  CHECK(c.runs_per_case == 20);
  CHECK_FALSE(c.early_stop.has_value());
}

TEST_CASE("units in key names are converted to SI") {
  const scheduler::Campaign c = parse_fixture(read_fixture("campaign.json"));
  CHECK(c.vessel.mass.mass_kg == 100000.0);
  CHECK(c.vessel.propulsion.bollard_pull_N == doctest::Approx(17.5 * 1000.0 * 9.81).epsilon(1e-15));
  CHECK(*c.vessel.restoring.K33_N_m == 940e3);
  CHECK(*c.vessel.restoring.K44_N_m_rad == 10500e3);
  CHECK(*c.vessel.restoring.K55_N_m_rad == 32500e3);
  CHECK(*c.vessel.restoring.K35_N_rad == 700e3);
  CHECK(c.vessel.damping.quadratic[3] == 1.5e6);
  CHECK(c.vessel.damping.linear[3] == 0.0);
  CHECK(c.vessel.mass.inertia_G_kg_m2(0, 0) == doctest::Approx(100000.0 * 3.15 * 3.15).epsilon(1e-14));
  CHECK(c.vessel.mass.inertia_G_kg_m2(1, 1) == doctest::Approx(100000.0 * 6.25 * 6.25).epsilon(1e-14));
  CHECK(c.vessel.mass.inertia_G_kg_m2(0, 1) == 0.0);
  CHECK(c.vessel.free_dofs == std::array<bool, 6>{true, false, true, true, true, false});
  REQUIRE(c.vessel.propulsion.propeller_positions_B_m.size() == 2);
  CHECK(c.vessel.propulsion.propeller_positions_B_m[1].y() == -3.0);
  CHECK(c.vessel.fender.position_B_m.x() == 12.5);
}

TEST_CASE("bollard pull converts with the site's gravity") {
  const scheduler::Campaign c = parse_fixture(with(read_fixture("campaign.json"), "/site/gravity_m_s2", 9.80665));
  CHECK(c.vessel.propulsion.bollard_pull_N == doctest::Approx(17.5 * 1000.0 * 9.80665).epsilon(1e-15));
}

TEST_CASE("a minimal campaign gets every default") {
  Json minimal = {{"schema", "ctvsim.campaign/1"}, {"seed", 7},          {"vessel", "vessel.json"},
                  {"landing", "landing.json"},     {"runs_per_case", 3}, {"headings_deg", {0}},
                  {"sea_states", {{{"hs_m", 1.0}, {"tp_s", 8.0}}}}};
  const scheduler::Campaign c = parse_fixture(minimal);
  const scheduler::Campaign defaults;
  CHECK(c.name == "campaign");
  CHECK(c.site.water_depth_m == defaults.site.water_depth_m);
  CHECK(c.sea_states[0].gamma == 3.3);
  CHECK(std::isinf(c.sea_states[0].spreading_s));
  CHECK(c.simulation.duration_s == defaults.simulation.duration_s);
  CHECK(c.simulation.dt_s == defaults.simulation.dt_s);
  CHECK(c.waves.energy_cut == defaults.waves.energy_cut);
  CHECK(c.operation.thrust_fraction == defaults.operation.thrust_fraction);
  CHECK(c.criteria.roll_rms_limit_deg == defaults.criteria.roll_rms_limit_deg);
  CHECK(c.criteria.slip_min_stick_s == 0.1);
  CHECK(c.criteria.carbon_trust_limit == 0.05);
  CHECK(c.output.database == (fixtures_dir() / "campaign.sqlite").lexically_normal());
  const Json resolved = Json::parse(c.resolved_json);
  CHECK(resolved["sea_states"][0]["spreading_s"] == "long_crested");
  CHECK(resolved["simulation"]["ramp_s"] == 30.0);
  CHECK(resolved["waves"]["directions"] == 21);
  CHECK(resolved["criteria"]["slip_min_stick_s"] == 0.1);
  CHECK(resolved["criteria"]["carbon_trust_limit"] == 0.05);
  CHECK(resolved["output"]["database"] == "campaign.sqlite");
  CHECK(resolved["early_stop"].is_null());
}

TEST_CASE("infinite water depth is the word \"infinite\"") {
  const Json campaign = with(read_fixture("campaign.json"), "/site/water_depth_m", "infinite");
  const scheduler::Campaign c = parse_fixture(campaign);
  CHECK(std::isinf(c.site.water_depth_m));
  CHECK(Json::parse(c.resolved_json)["site"]["water_depth_m"] == "infinite");
  check_single_error(with(campaign, "/site/water_depth_m", "deep"), "campaign.json", "/site/water_depth_m",
                     "\"infinite\"");
  check_single_error(with(campaign, "/site/water_depth_m", 0), "campaign.json", "/site/water_depth_m", "> 0");
}

TEST_CASE("the resolved JSON keeps the written unit keys beside the SI values, in a fixed order") {
  const scheduler::Campaign c = parse_fixture(read_fixture("campaign.json"));
  const nlohmann::ordered_json resolved = nlohmann::ordered_json::parse(c.resolved_json);
  CHECK(resolved["vessel"]["mass_t"] == 100);
  CHECK(resolved["vessel"]["mass_kg"] == 100000.0);
  CHECK(resolved["vessel"]["propulsion"]["bollard_pull_t"] == 17.5);
  CHECK(resolved["vessel"]["restoring"]["K44_N_m_rad"] == 10500e3);
  CHECK(resolved["vessel"]["source_file"] == "vessel.json");
  CHECK(resolved["vessel"]["hydro"]["database"] == "hydro/box");
  std::vector<std::string> keys;
  for (const auto& [key, value] : resolved.items()) keys.push_back(key);
  CHECK(keys == std::vector<std::string>{"schema", "name", "seed", "site", "vessel", "landing", "sea_states",
                                         "headings_deg", "runs_per_case", "simulation", "waves", "operation",
                                         "criteria", "output", "early_stop"});
}

TEST_CASE("an inline vessel and landing resolve like the files they copy") {
  const scheduler::Campaign from_files = parse_fixture(read_fixture("campaign.json"));
  const scheduler::Campaign inlined = parse_fixture(inline_campaign());
  CHECK(inlined.vessel.mass.mass_kg == from_files.vessel.mass.mass_kg);
  CHECK(inlined.vessel.hydro.prefix == from_files.vessel.hydro.prefix);
  CHECK(inlined.vessel.source_file.empty());
  CHECK(inlined.landing.contact.mu_static == from_files.landing.contact.mu_static);
}

TEST_CASE("the fingerprint is stable, follows content, and ignores where results are written") {
  const Json campaign = read_fixture("campaign.json");
  const scheduler::Campaign a = parse_fixture(campaign);
  CHECK(a.fingerprint.size() == 16);
  CHECK(a.fingerprint.find_first_not_of("0123456789abcdef") == std::string::npos);
  const DiskFileSource disk;
  const scheduler::Campaign reformatted = parse_campaign(campaign.dump(4), fixtures_dir() / "campaign.json", disk);
  CHECK(reformatted.fingerprint == a.fingerprint);
  CHECK(reformatted.resolved_json == a.resolved_json);
  CHECK(parse_fixture(with(campaign, "/seed", 43)).fingerprint != a.fingerprint);
  CHECK(parse_fixture(with(campaign, "/sea_states/0/hs_m", 1.76)).fingerprint != a.fingerprint);
  CHECK(parse_fixture(with(campaign, "/output/database", "other.sqlite")).fingerprint == a.fingerprint);
  // Writing a default explicitly or leaving it out is the same campaign.
  CHECK(parse_fixture(without(campaign, "/simulation/memory_s")).fingerprint == a.fingerprint);
}

TEST_CASE("every error of every file is reported at once") {
  Json campaign = with(read_fixture("campaign.json"), "/sea_states/1/period_s", -1);
  campaign = with(campaign, "/runs_per_case", 0);
  campaign = with(campaign, "/operation/thrust_fraction", 2.0);
  campaign["vessel"] = read_fixture("vessel.json");
  campaign = with(campaign, "/vessel/mass_t", 0);
  campaign = with(campaign, "/vessel/fender/colour", "orange");
  const std::vector<ValidationError> errors = errors_of(campaign);
  INFO(all_text(errors));
  CHECK(errors.size() == 5);
  CHECK(count_at(errors, "campaign.json", "/sea_states/1/period_s") == 1);
  CHECK(count_at(errors, "campaign.json", "/runs_per_case") == 1);
  CHECK(count_at(errors, "campaign.json", "/operation/thrust_fraction") == 1);
  CHECK(count_at(errors, "campaign.json", "/vessel/mass_t") == 1);
  CHECK(count_at(errors, "campaign.json", "/vessel/fender/colour") == 1);
}

TEST_CASE("an error names the file, the JSON path, the value and what is allowed") {
  const std::vector<ValidationError> errors = errors_of(with(read_fixture("campaign.json"), "/sea_states/0/gamma", 12));
  REQUIRE(errors.size() == 1);
  CHECK(errors[0].file == (fixtures_dir() / "campaign.json").generic_string());
  CHECK(errors[0].json_path == "/sea_states/0/gamma");
  CHECK(errors[0].value == "12");
  CHECK(errors[0].allowed == "must be a number in [1, 10] (JONSWAP peak enhancement)");
  CHECK(format_error(errors[0]) ==
        errors[0].file + ": /sea_states/0/gamma = 12: must be a number in [1, 10] (JONSWAP peak enhancement)");
}

TEST_CASE("rule: the schema must be ctvsim.campaign/1") {
  check_single_error(with(read_fixture("campaign.json"), "/schema", "ctvsim.campaign/2"), "campaign.json", "/schema",
                     "ctvsim.campaign/1");
  check_single_error(without(read_fixture("campaign.json"), "/schema"), "campaign.json", "/schema", "required");
}

TEST_CASE("rule: unknown keys are errors, at every level") {
  const Json campaign = read_fixture("campaign.json");
  check_single_error(with(campaign, "/sea_state", Json::array()), "campaign.json", "/sea_state", "unknown key");
  check_single_error(with(campaign, "/simulation/dt", 0.01), "campaign.json", "/simulation/dt", "unknown key");
  check_single_error(with(campaign, "/site/depth_m", 14), "campaign.json", "/site/depth_m", "unknown key");
  check_single_error(with(campaign, "/output/format", "csv"), "campaign.json", "/output/format", "unknown key");
  check_single_error(with(campaign, "/criteria/limit", 1), "campaign.json", "/criteria/limit", "unknown key");
  check_single_error(with(campaign, "/waves/seed", 1), "campaign.json", "/waves/seed", "unknown key");
  check_single_error(with(campaign, "/operation/thrust", 1), "campaign.json", "/operation/thrust", "unknown key");
  check_single_error(with(campaign, "/sea_states/0/hs", 1), "campaign.json", "/sea_states/0/hs", "unknown key");
  Json odd_key = campaign;
  odd_key["a~b/c"] = 1;
  check_single_error(odd_key, "campaign.json", "/a~0b~1c", "unknown key");
  const std::vector<ValidationError> errors = errors_of(with(campaign, "/simulation/dt", 0.01));
  REQUIRE(errors.size() == 1);
  CHECK(errors[0].allowed.find("dt_s") != std::string::npos);
}

TEST_CASE("rule: values of the wrong type are errors") {
  const Json campaign = read_fixture("campaign.json");
  check_single_error(with(campaign, "/seed", "42"), "campaign.json", "/seed", "integer");
  check_single_error(with(campaign, "/seed", -1), "campaign.json", "/seed", "integer");
  check_single_error(with(campaign, "/seed", 1.5), "campaign.json", "/seed", "integer");
  check_single_error(with(campaign, "/runs_per_case", "20"), "campaign.json", "/runs_per_case", "integer");
  check_single_error(with(campaign, "/simulation/duration_s", "600"), "campaign.json", "/simulation/duration_s",
                     "number");
  check_single_error(with(campaign, "/waves/random_amplitudes", 1), "campaign.json", "/waves/random_amplitudes",
                     "true or false");
  check_single_error(with(campaign, "/simulation/radiation", "fft"), "campaign.json", "/simulation/radiation",
                     "\"state_space\", \"convolution\"");
  check_single_error(with(campaign, "/output/time_series", true), "campaign.json", "/output/time_series",
                     "\"none\", \"worst\", \"all\"");
  check_single_error(with(campaign, "/simulation", 5), "campaign.json", "/simulation", "object");
  check_single_error(with(campaign, "/vessel", 5), "campaign.json", "/vessel", "file path");
  check_single_error(with(campaign, "/name", 5), "campaign.json", "/name", "string");
  CHECK(parse_fixture(with(campaign, "/seed", 18446744073709551615ULL)).seed == 18446744073709551615ULL);
}

TEST_CASE("rule: duration_s and dt_s must be positive") {
  const Json campaign = read_fixture("campaign.json");
  check_single_error(with(campaign, "/simulation/duration_s", 0), "campaign.json", "/simulation/duration_s", "> 0");
  check_single_error(with(campaign, "/simulation/duration_s", -600), "campaign.json", "/simulation/duration_s", "> 0");
  check_single_error(with(campaign, "/simulation/dt_s", 0), "campaign.json", "/simulation/dt_s", "(0, 0.1]");
  check_single_error(with(campaign, "/simulation/dt_s", -0.01), "campaign.json", "/simulation/dt_s", "(0, 0.1]");
}

TEST_CASE("rule: ramp_s must be shorter than duration_s") {
  const Json campaign = read_fixture("campaign.json");
  check_single_error(with(campaign, "/simulation/ramp_s", 600), "campaign.json", "/simulation/ramp_s", "shorter");
  check_single_error(with(campaign, "/simulation/ramp_s", 700), "campaign.json", "/simulation/ramp_s", "shorter");
  check_valid(with(campaign, "/simulation/ramp_s", 599));
}

TEST_CASE("rule: dt_s must not exceed 0.1 s") {
  // A long regular wave only, so the band rule allows up to 2 s and only the 0.1 s bound applies.
  Json campaign = with(read_fixture("campaign.json"), "/sea_states", Json::array({{{"height_m", 1.0}, {"period_s", 20.0}}}));
  campaign = with(campaign, "/output/time_series_dt_s", 0.5);
  check_valid(with(campaign, "/simulation/dt_s", 0.1));
  check_single_error(with(campaign, "/simulation/dt_s", 0.11), "campaign.json", "/simulation/dt_s", "(0, 0.1]");
}

TEST_CASE("rule: dt_s must not exceed a tenth of the shortest period in the band") {
  Json campaign = with(read_fixture("campaign.json"), "/output/time_series_dt_s", 0.1);
  // Regular wave of 0.8 s: dt_s <= 0.08 s.
  Json regular = with(campaign, "/sea_states/1/period_s", 0.8);
  check_valid(with(regular, "/simulation/dt_s", 0.08));
  check_single_error(with(regular, "/simulation/dt_s", 0.081), "campaign.json", "/simulation/dt_s",
                     "/sea_states/1");
  // Irregular: Pierson-Moskowitz (gamma 1) with energy_cut 1e-4 has omega_hi / omega_p =
  // (1.25 / -ln(1 - 5e-5))^(1/4) = 12.5743 (closed form), so T_min = Tp / 12.5743.
  Json pm = with(campaign, "/sea_states", Json::array({{{"hs_m", 1.0}, {"tp_s", 8.0}, {"gamma", 1.0}}}));
  const double t_min = 8.0 / std::pow(1.25 / -std::log1p(-5e-5), 0.25);
  check_valid(with(pm, "/simulation/dt_s", 0.999 * t_min / 10.0));
  check_single_error(with(pm, "/simulation/dt_s", 1.001 * t_min / 10.0), "campaign.json", "/simulation/dt_s",
                     "/sea_states/0");
  // A larger energy cut narrows the band and admits a longer step.
  check_valid(with(with(pm, "/simulation/dt_s", 1.001 * t_min / 10.0), "/waves/energy_cut", 1e-3));
}

TEST_CASE("rule: runs_per_case must be in 1..1,000,000") {
  const Json campaign = read_fixture("campaign.json");
  check_single_error(with(campaign, "/runs_per_case", 0), "campaign.json", "/runs_per_case", "[1, 1000000]");
  check_single_error(with(campaign, "/runs_per_case", 1000001), "campaign.json", "/runs_per_case", "[1, 1000000]");
  check_single_error(without(campaign, "/runs_per_case"), "campaign.json", "/runs_per_case", "required");
  check_valid(with(campaign, "/runs_per_case", 1));
  check_valid(with(campaign, "/runs_per_case", 1000000));
  check_valid(with(campaign, "/runs_per_case", 1e6));
}

TEST_CASE("rule: thrust_fraction must be in (0, 1.5] on a landing, [0, 1.5] free-floating") {
  const Json campaign = read_fixture("campaign.json");
  check_single_error(with(campaign, "/operation/thrust_fraction", 0), "campaign.json", "/operation/thrust_fraction",
                     "must be > 0 with a landing");
  check_single_error(with(campaign, "/operation/thrust_fraction", -0.1), "campaign.json", "/operation/thrust_fraction",
                     "[0, 1.5]");
  check_single_error(with(campaign, "/operation/thrust_fraction", 1.51), "campaign.json", "/operation/thrust_fraction",
                     "[0, 1.5]");
  check_valid(with(campaign, "/operation/thrust_fraction", 1.5));
  // Free-floating: no thrust at all is a valid campaign (decay, RAO and free-floating studies).
  const Json floating = with(campaign, "/landing", nullptr);
  check_valid(with(floating, "/operation/thrust_fraction", 0));
  check_single_error(with(floating, "/operation/thrust_fraction", 1.51), "campaign.json", "/operation/thrust_fraction",
                     "[0, 1.5]");
}

TEST_CASE("rule: other section ranges") {
  const Json campaign = read_fixture("campaign.json");
  check_single_error(with(campaign, "/waves/energy_cut", 0), "campaign.json", "/waves/energy_cut", "[1e-10, 0.1]");
  check_single_error(with(campaign, "/waves/directions", 0), "campaign.json", "/waves/directions", "[1, 361]");
  check_single_error(with(campaign, "/criteria/friction_limit", 1.5), "campaign.json", "/criteria/friction_limit",
                     "(0, 1]");
  check_single_error(with(campaign, "/criteria/carbon_trust_limit", 0), "campaign.json",
                     "/criteria/carbon_trust_limit", "(0, 1]");
  check_single_error(with(campaign, "/criteria/carbon_trust_limit", 1.01), "campaign.json",
                     "/criteria/carbon_trust_limit", "(0, 1]");
  check_valid(with(campaign, "/criteria/carbon_trust_limit", 1));
  CHECK(parse_fixture(with(campaign, "/criteria/carbon_trust_limit", 0.1)).criteria.carbon_trust_limit == 0.1);
  check_single_error(with(campaign, "/criteria/slip_threshold_m", 0), "campaign.json", "/criteria/slip_threshold_m",
                     "> 0");
  check_single_error(with(campaign, "/criteria/slip_min_stick_s", -0.01), "campaign.json",
                     "/criteria/slip_min_stick_s", "[0, 10]");
  check_single_error(with(campaign, "/criteria/slip_min_stick_s", 10.5), "campaign.json",
                     "/criteria/slip_min_stick_s", "[0, 10]");
  check_single_error(with(campaign, "/criteria/slip_min_stick_s", "long"), "campaign.json",
                     "/criteria/slip_min_stick_s", "[0, 10]");
  check_valid(with(campaign, "/criteria/slip_min_stick_s", 0));
  CHECK(parse_fixture(with(campaign, "/criteria/slip_min_stick_s", 0.25)).criteria.slip_min_stick_s == 0.25);
  check_single_error(with(campaign, "/simulation/memory_s", 0), "campaign.json", "/simulation/memory_s", "> 0");
  check_single_error(with(campaign, "/site/water_density_kg_m3", -1), "campaign.json", "/site/water_density_kg_m3",
                     "> 0");
  check_single_error(with(campaign, "/output/time_series_dt_s", 0.001), "campaign.json", "/output/time_series_dt_s",
                     "dt_s");
}

TEST_CASE("early stop: defaults, ranges, and min_runs within runs_per_case") {
  const Json campaign = with(read_fixture("campaign.json"), "/early_stop", Json::object({{"min_runs", 10}}));
  const scheduler::Campaign c = parse_fixture(campaign);
  REQUIRE(c.early_stop.has_value());
  CHECK(c.early_stop->min_runs == 10);
  CHECK(c.early_stop->friction_half_width == scheduler::EarlyStopSpec{}.friction_half_width);
  check_single_error(with(campaign, "/early_stop/min_runs", 21), "campaign.json", "/early_stop/min_runs",
                     "runs_per_case");
  check_single_error(with(campaign, "/early_stop/lateral_half_width", 0), "campaign.json",
                     "/early_stop/lateral_half_width", "> 0");
  check_single_error(with(campaign, "/early_stop/max_runs", 5), "campaign.json", "/early_stop/max_runs", "unknown");
}

TEST_CASE("rule: a referenced vessel or landing file must exist and be readable") {
  const Json campaign = read_fixture("campaign.json");
  check_single_error(with(campaign, "/vessel", "no_such_vessel.json"), "campaign.json", "/vessel",
                     "missing or unreadable");
  check_single_error(with(campaign, "/landing", "no_such_landing.json"), "campaign.json", "/landing",
                     "missing or unreadable");
  // A directory is not a readable file.
  check_single_error(with(campaign, "/vessel", "hydro"), "campaign.json", "/vessel", "missing or unreadable");
  const std::vector<ValidationError> errors = errors_of(with(campaign, "/vessel", "no_such_vessel.json"));
  REQUIRE(errors.size() == 1);
  CHECK(errors[0].value == "\"no_such_vessel.json\"");
  CHECK(errors[0].allowed.find("fixtures/no_such_vessel.json") != std::string::npos);
}

TEST_CASE("a referenced file that is not JSON is reported with its own name") {
  const Json campaign = with(read_fixture("campaign.json"), "/vessel", "hydro/box.1");
  const std::vector<ValidationError> errors = errors_of(campaign);
  REQUIRE(errors.size() == 1);
  CHECK(errors[0].file.find("hydro/box.1") != std::string::npos);
  CHECK(errors[0].value == "(not valid JSON)");
}

TEST_CASE("load_campaign reads from disk and reports a missing campaign file") {
  const scheduler::Campaign c = load_campaign(fixtures_dir() / "campaign.json");
  CHECK(c.name == "fixture");
  CHECK_THROWS_AS(load_campaign(fixtures_dir() / "absent.json"), ValidationErrors);
}

TEST_CASE("parse_campaign works from memory: a fuzzable string plus a virtual directory") {
  MemoryFileSource files;
  files.add("virtual/vessel.json", read_fixture("vessel.json").dump());
  files.add("virtual/landing.json", read_fixture("landing.json").dump());
  add_box_database(files, "virtual/hydro/box");
  const std::string text = read_fixture("campaign.json").dump();
  const scheduler::Campaign c = parse_campaign(text, "virtual/campaign.json", files);
  CHECK(c.vessel.hydro.prefix == std::filesystem::path("virtual/hydro/box"));
  CHECK(c.output.database == std::filesystem::path("virtual/fixture.sqlite"));
  const MemoryFileSource empty;
  CHECK_THROWS_AS(parse_campaign(text, "virtual/campaign.json", empty), ValidationErrors);
}

TEST_CASE("rule: energy_cut within the band's range, so the band of every sea state can be computed") {
  const Json campaign = read_fixture("campaign.json");
  // 1e-16 leaves 1 - 5e-17 of m0 below the band's upper edge: 1 in double precision.
  for (const double cut : {1e-16, 1e-11, 0.11}) {
    INFO("energy_cut = " << cut);
    check_single_error(with(campaign, "/waves/energy_cut", cut), "campaign.json", "/waves/energy_cut",
                       "[1e-10, 0.1]");
  }
  // The widest band (to 199 rad/s) reaches far beyond the fixture database: capped there, it is valid.
  check_valid(with(with(with(campaign, "/waves/energy_cut", 1e-10), "/simulation/dt_s", 0.001),
                   "/waves/cap_at_database", true));
}

TEST_CASE("rule: directions odd and at most 361, as the wave discretisation requires") {
  const Json campaign = read_fixture("campaign.json");
  check_single_error(with(campaign, "/waves/directions", 20), "campaign.json", "/waves/directions", "must be odd");
  check_single_error(with(campaign, "/waves/directions", 363), "campaign.json", "/waves/directions", "[1, 361]");
  check_single_error(with(campaign, "/waves/directions", 1000), "campaign.json", "/waves/directions", "[1, 361]");
  check_valid(with(campaign, "/waves/directions", 361));
  CHECK(parse_fixture(with(campaign, "/waves/directions", 1)).waves.directions == 1);
}

TEST_CASE("rule: memory_s must give the retardation functions at least three samples") {
  const Json campaign = read_fixture("campaign.json");
  check_single_error(with(campaign, "/simulation/memory_s", 0.015), "campaign.json", "/simulation/memory_s",
                     ">= 2 dt_s");
  check_valid(with(campaign, "/simulation/memory_s", 0.02));
}

TEST_CASE("rule: every sea state's wave components lie inside the database's frequencies (0.25 .. 12.6 rad/s)") {
  const Json campaign = read_fixture("campaign.json");
  // energy_cut 1e-6 takes the band of Hs 1.75 m, Tp 11.3 s above 12.57 rad/s: the error proposes
  // the energy cut that fits and what the cap would leave out.
  const Json wide = with(campaign, "/waves/energy_cut", 1e-6);
  const std::vector<ValidationError> errors = errors_of(wide);
  INFO("errors:\n" << all_text(errors));
  REQUIRE(errors.size() == 1);
  CHECK(errors[0].json_path == "/sea_states/0");
  CHECK(errors[0].value == "(Hs 1.75 m, Tp 11.3 s)");
  const std::string& allowed = errors[0].allowed;
  CHECK(allowed.find("inside [0.2513, 12.57] rad/s of the database") != std::string::npos);
  CHECK(allowed.find("cap_at_database: true ends it at 12.57 rad/s and leaves out") != std::string::npos);
  const std::string proposal = "waves.energy_cut >= ";
  const auto at = allowed.find(proposal);
  REQUIRE(at != std::string::npos);
  const double proposed = std::stod(allowed.substr(at + proposal.size()));
  CAPTURE(proposed);
  CHECK(proposed > 1e-6);
  CHECK(proposed < 1e-4);
  // Either way out is valid: the proposed cut, or the cap.
  check_valid(with(campaign, "/waves/energy_cut", proposed));
  check_valid(with(wide, "/waves/cap_at_database", true));
  // The lower edge: a 30 s swell starts below the database's 25 s; the cap does not help there.
  const Json swell = with(campaign, "/sea_states/0/tp_s", 30.0);
  check_single_error(swell, "campaign.json", "/sea_states/0", "rad/s) inside [0.2513, 12.57] rad/s");
  check_single_error(with(swell, "/waves/cap_at_database", true), "campaign.json", "/sea_states/0", "inside");
  // A regular wave is its one frequency.
  check_single_error(with(campaign, "/sea_states/1/period_s", 30.0), "campaign.json", "/sea_states/1/period_s",
                     "must have its frequency (0.2094 rad/s) inside [0.2513, 12.57] rad/s");
}

TEST_CASE("waves.cap_at_database false is the campaign as written: same resolved JSON, same fingerprint") {
  const Json campaign = read_fixture("campaign.json");
  const scheduler::Campaign plain = parse_fixture(campaign);
  const scheduler::Campaign off = parse_fixture(with(campaign, "/waves/cap_at_database", false));
  const scheduler::Campaign on = parse_fixture(with(campaign, "/waves/cap_at_database", true));
  CHECK(off.resolved_json == plain.resolved_json);
  CHECK(off.fingerprint == plain.fingerprint);
  CHECK_FALSE(Json::parse(plain.resolved_json)["waves"].contains("cap_at_database"));
  CHECK(Json::parse(on.resolved_json)["waves"]["cap_at_database"] == true);
  CHECK(on.fingerprint != plain.fingerprint);
  CHECK(on.waves.cap_at_database);
  CHECK_FALSE(off.waves.cap_at_database);
  for (const Json& bad : {Json("yes"), Json(1), Json(nullptr)}) {
    check_single_error(with(campaign, "/waves/cap_at_database", bad), "campaign.json", "/waves/cap_at_database",
                       "must be true or false");
  }
}

}  // namespace ctvsim::campaign::test
