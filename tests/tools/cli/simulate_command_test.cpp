// Tests of tools/cli/command_simulate.cpp through the built ctvsim executable: one run's criteria
// with its Coulomb diagnostics, the slip-events figure, a bad figure window refused before running,
// and an output that is one of the run's inputs refused, the input untouched.
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <utility>
#include <vector>

#include <doctest/doctest.h>
#include <nlohmann/json.hpp>

namespace {

namespace fs = std::filesystem;

// What one ctvsim invocation returned.
struct SimulateOutcome {
  int exit_code = -1;
  std::string out;
  std::string err;
};

// Runs `ctvsim simulate ARGS` from the source tree, capturing stdout and stderr under DIR.
SimulateOutcome simulate(const std::string& args, const fs::path& dir) {
  const fs::path binary = fs::path(CTVSIM_BINARY_DIR) / "bin" / "ctvsim";
  REQUIRE_MESSAGE(fs::exists(binary), "ctvsim is not built: " << binary);
  const fs::path out = dir / "stdout.txt", err = dir / "stderr.txt";
  const std::string command = "cd '" + std::string(CTVSIM_SOURCE_DIR) + "' && '" + binary.string() + "' simulate " +
                              args + " > '" + out.string() + "' 2> '" + err.string() + "'";
  const int status = std::system(command.c_str());
  REQUIRE(WIFEXITED(status));
  const auto read = [](const fs::path& file) {
    std::ifstream in(file, std::ios::binary);
    return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  };
  return {WEXITSTATUS(status), read(out), read(err)};
}

// A fresh empty directory under the system temporary directory.
fs::path make_temp_dir() {
  std::string pattern = (fs::temp_directory_path() / "ctvsim-simulate-XXXXXX").string();
  REQUIRE(mkdtemp(pattern.data()) != nullptr);
  return pattern;
}

}  // namespace

TEST_CASE("simulate: the paper CTV's run obeys Coulomb at every step, its slip events are drawn, its radiation is the database's") {
  const fs::path dir = make_temp_dir();
  const SimulateOutcome outcome =
      simulate("campaigns/paper-hs175.json --heading 0 --seed 1 --plot '" + (dir / "plot").string() +
                   "' --plot-from-s 280 --plot-to-s 340",
               dir);
  INFO(outcome.err);
  REQUIRE(outcome.exit_code == 0);
  const nlohmann::json result = nlohmann::json::parse(outcome.out);
  const nlohmann::json& c = result.at("criteria");
  CHECK(c.at("coulomb_slide_breach").get<double>() < 0.01);
  CHECK(c.at("coulomb_stick_breach").get<double>() < 0.01);
  CHECK(c.at("slips_over_threshold").get<int>() > 0);
  // The radiation model against its database: every free pair about G (surge, heave, roll, pitch:
  // 10 pairs), the largest within the 2% the paper database is held to, A_inf fitted.
  const nlohmann::json& radiation = result.at("radiation");
  CHECK(radiation.at("pairs").size() == 10u);
  CHECK(radiation.at("added_mass_mismatch").get<double>() <= 0.02);
  CHECK(radiation.at("damping_mismatch").get<double>() <= 0.02);
  CHECK(radiation.at("added_mass_inf").get<std::string>() == "fitted");
  CHECK(radiation.at("added_mass_inf_file_minus_fit").size() == 6u);
  CHECK(fs::file_size(dir / "plot" / "slip_events.png") > 10000);
  CHECK(fs::file_size(dir / "plot" / "slip_events.svg") > 10000);
  fs::remove_all(dir);
}

TEST_CASE("simulate: a figure window outside the analysed window exits 2, names the options, runs nothing") {
  const fs::path dir = make_temp_dir();
  for (const char* window : {"--plot-from-s 10 --plot-to-s 100", "--plot-from-s 300 --plot-to-s 200",
                             "--plot-from-s 300 --plot-to-s 700"}) {
    CAPTURE(window);
    const SimulateOutcome outcome = simulate("campaigns/paper-hs175.json --heading 0 --seed 1 --plot '" +
                                                 (dir / "plot").string() + "' " + window,
                                             dir);
    CHECK(outcome.exit_code == 2);
    CHECK(outcome.err.find("--plot-from-s") != std::string::npos);
    CHECK(outcome.err.find("nothing was run") != std::string::npos);
    CHECK(outcome.out.empty());
    CHECK_FALSE(fs::exists(dir / "plot"));
  }
  fs::remove_all(dir);
}

TEST_CASE("simulate: a seed that is not in 0..2^64-1 exits 2 naming --seed; one beyond 2^63 runs as given, not clamped") {
  const fs::path dir = make_temp_dir();
  for (const char* seed : {"18446744073709551616", "-1", "1e3", "0x10", "''"}) {
    CAPTURE(seed);
    const SimulateOutcome outcome =
        simulate(std::string("campaigns/paper-hs175.json --heading 0 --seed ") + seed, dir);
    CHECK(outcome.exit_code == 2);
    CHECK(outcome.err.find("--seed") != std::string::npos);
    CHECK(outcome.out.empty());
  }
  const SimulateOutcome big = simulate("campaigns/paper-hs175.json --heading 0 --seed 9223372036854775809", dir);
  INFO(big.err);
  REQUIRE(big.exit_code == 0);
  CHECK(nlohmann::json::parse(big.out).at("seed").get<std::uint64_t>() == 9223372036854775809ULL);
  fs::remove_all(dir);
}

TEST_CASE("simulate: --out or --plot naming one of the run's inputs exits 2 and leaves the input as it was") {
  const fs::path sphere = fs::path(CTVSIM_VALIDATION_DIR) / "wamit" / "Sphere";
  REQUIRE_MESSAGE(fs::exists(sphere / "sphere.1"), "missing: the WAMIT reference runs (tests/data/wamit)");
  // Private copies of every input: a failing guard overwrites these, never the repository's files.
  const fs::path dir = make_temp_dir();
  fs::create_directory(dir / "hydro");
  for (const auto& entry : fs::directory_iterator(sphere)) {
    fs::copy_file(entry.path(), dir / "hydro" / entry.path().filename());
    fs::permissions(dir / "hydro" / entry.path().filename(), fs::perms::owner_read | fs::perms::owner_write);
  }
  fs::copy_file(fs::path(CTVSIM_SOURCE_DIR) / "campaigns" / "landings" / "monopile6.json", dir / "landing.json");
  std::ofstream(dir / "vessel.json") << nlohmann::json{
      {"schema", "ctvsim.vessel/1"},
      {"name", "sphere-ctv"},
      {"hydro", {{"database", "hydro/sphere"}, {"body", 1}, {"infinite_frequency", "file"}}},
      {"mass_t", 261.364 * 1.025},
      {"centre_of_gravity_m", {0.0, 0.0, -1.0}},
      {"radii_of_gyration_m", {3.0, 3.0, 3.0}},
      {"free_dofs", {"surge", "heave", "roll", "pitch"}},
      {"damping", {{"quadratic", {{"roll", 1.5e6}}}}},
      {"propulsion", {{"bollard_pull_t", 5.0}, {"propellers_m", {{-4.0, 1.0, -1.0}, {-4.0, -1.0, -1.0}}}}},
      {"fender", {{"position_m", {5.3, 0.0, 0.5}}, {"width_m", 1.6}, {"radius_m", 0.3}}}}.dump(2);
  std::ofstream(dir / "c.json") << nlohmann::json{
      {"schema", "ctvsim.campaign/1"},
      {"name", "sphere"},
      {"seed", 7},
      {"site", {{"water_depth_m", 50.0}, {"water_density_kg_m3", 1025.0}, {"gravity_m_s2", 9.81}}},
      {"vessel", "vessel.json"},
      {"landing", "landing.json"},
      {"sea_states", {{{"hs_m", 1.0}, {"tp_s", 9.0}, {"gamma", 3.3}}}},
      {"headings_deg", {180}},
      {"runs_per_case", 1},
      {"simulation", {{"duration_s", 20}, {"ramp_s", 10}, {"dt_s", 0.01}}},
      {"waves", {{"directions", 1}}},
      {"output", {{"database", "c.sqlite"}}}}.dump(2);
  fs::create_symlink(dir / "c.json", dir / "link.json");
  fs::create_directory(dir / "plot");
  fs::create_symlink(dir / "vessel.json", dir / "plot" / "slip_events.svg");
  const auto bytes = [](const fs::path& file) {
    std::ifstream in(file, std::ios::binary);
    return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  };
  const std::string campaign = "'" + (dir / "c.json").string() + "' --heading 180 --seed 1 ";
  // Hostile: the campaign, vessel, landing and two hydrodynamic files as --out; the campaign through
  // another spelling and through a link; a --plot folder whose figure file is a link to the vessel file.
  const std::vector<std::pair<std::string, fs::path>> cases = {
      {"--out '" + (dir / "c.json").string() + "'", dir / "c.json"},
      {"--out '" + (dir / "vessel.json").string() + "'", dir / "vessel.json"},
      {"--out '" + (dir / "landing.json").string() + "'", dir / "landing.json"},
      {"--out '" + (dir / "hydro" / "sphere.1").string() + "'", dir / "hydro" / "sphere.1"},
      {"--out '" + (dir / "hydro" / "sphere.hst").string() + "'", dir / "hydro" / "sphere.hst"},
      {"--out '" + (dir / "hydro" / ".." / "c.json").string() + "'", dir / "c.json"},
      {"--out '" + (dir / "link.json").string() + "'", dir / "c.json"},
      {"--plot '" + (dir / "plot").string() + "'", dir / "vessel.json"}};
  for (const auto& [option, input] : cases) {
    CAPTURE(option);
    const std::string before = bytes(input);
    const SimulateOutcome outcome = simulate(campaign + option, dir);
    CHECK(outcome.exit_code == 2);
    CHECK(outcome.err.find("an output never replaces an input") != std::string::npos);
    CHECK(outcome.err.find(input.filename().string()) != std::string::npos);
    CHECK(outcome.out.empty());
    CHECK(bytes(input) == before);
  }
  fs::remove_all(dir);
}
