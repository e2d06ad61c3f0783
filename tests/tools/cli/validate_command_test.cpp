// Tests of tools/cli/command_validate.cpp through the built ctvsim executable: exit codes, the
// resolved campaign on stdout, every error on stderr, and nothing written; and that `run` refuses
// what `validate` refuses, with the same error.
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include <doctest/doctest.h>
#include <nlohmann/json.hpp>

namespace {

namespace fs = std::filesystem;

// The ctvsim executable of this build.
fs::path ctvsim_binary() { return fs::path(CTVSIM_BINARY_DIR) / "bin" / "ctvsim"; }

// The campaign test fixtures (a valid campaign, vessel, landing and WAMIT files).
fs::path fixtures_dir() { return fs::path(CTVSIM_SOURCE_DIR) / "tests" / "tools" / "campaign" / "fixtures"; }

// A fresh empty directory under the system temporary directory.
fs::path make_temp_dir(const char* tag) {
  std::string pattern = (fs::temp_directory_path() / (std::string("ctvsim-") + tag + "-XXXXXX")).string();
  REQUIRE(mkdtemp(pattern.data()) != nullptr);
  return pattern;
}

// The whole content of FILE.
std::string read_text(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

// The names of the entries of DIR.
std::set<std::string> entries(const fs::path& dir) {
  std::set<std::string> names;
  for (const auto& entry : fs::directory_iterator(dir)) names.insert(entry.path().filename().string());
  return names;
}

// What one ctvsim invocation returned.
struct Outcome {
  int exit_code = -1;
  std::string out;
  std::string err;
};

// Runs `ctvsim ARGS` in WORK_DIR, capturing stdout and stderr in CAPTURE_DIR (not WORK_DIR, so the
// test can check that ctvsim itself created nothing there).
Outcome run_ctvsim(const std::string& args, const fs::path& work_dir, const fs::path& capture_dir) {
  REQUIRE_MESSAGE(fs::exists(ctvsim_binary()), "ctvsim is not built: " << ctvsim_binary());
  const fs::path out = capture_dir / "stdout.txt";
  const fs::path err = capture_dir / "stderr.txt";
  const std::string command = "cd '" + work_dir.string() + "' && '" + ctvsim_binary().string() + "' " + args + " > '" +
                              out.string() + "' 2> '" + err.string() + "'";
  const int status = std::system(command.c_str());
  REQUIRE(WIFEXITED(status));
  return {WEXITSTATUS(status), read_text(out), read_text(err)};
}

// Writes TEXT to FILE.
void write_text(const fs::path& file, const std::string& text) {
  std::ofstream out(file, std::ios::binary);
  out << text;
}

}  // namespace

TEST_CASE("validate prints the resolved campaign with its fingerprint and exits 0") {
  const fs::path capture = make_temp_dir("capture");
  const fs::path database = fixtures_dir() / "fixture.sqlite";
  REQUIRE_FALSE(fs::exists(database));
  const Outcome outcome = run_ctvsim("validate '" + (fixtures_dir() / "campaign.json").string() + "'",
                                     fs::temp_directory_path(), capture);
  INFO(outcome.err);
  CHECK(outcome.exit_code == 0);
  CHECK(outcome.err.empty());
  const nlohmann::json resolved = nlohmann::json::parse(outcome.out);
  CHECK(resolved["schema"] == "ctvsim.campaign/1");
  CHECK(resolved["vessel"]["mass_kg"] == 100000.0);
  CHECK(resolved["fingerprint"].get<std::string>().size() == 16);
  CHECK_FALSE(fs::exists(database));
  fs::remove_all(capture);
}

TEST_CASE("validate reports every error with file, path, value and allowed range, exits 2, writes nothing") {
  const fs::path work = make_temp_dir("work");
  const fs::path capture = make_temp_dir("capture");
  nlohmann::json bad = {
      {"schema", "ctvsim.campaign/1"},
      {"seed", 1},
      {"vessel", (fixtures_dir() / "vessel.json").string()},
      {"landing", (fixtures_dir() / "landing.json").string()},
      {"sea_states", {{{"hs_m", -1.0}, {"tp_s", 11.3}, {"gamma", 12}}}},
      {"headings_deg", {0, 400}},
      {"runs_per_case", 0},
      {"simulation", {{"duration_s", 600}, {"ramp_s", 600}}},
      {"output", {{"database", "results.sqlite"}, {"time_series", "all"}}},
      {"colour", "red"}};
  write_text(work / "bad.json", bad.dump(2));
  const Outcome outcome = run_ctvsim("validate bad.json", work, capture);
  INFO(outcome.err);
  CHECK(outcome.exit_code == 2);
  CHECK(outcome.out.empty());
  CHECK(outcome.err.find("bad.json: 6 errors") != std::string::npos);
  CHECK(outcome.err.find("bad.json: /sea_states/0/hs_m = -1.0: must be a number in (0, 30] (m)") != std::string::npos);
  CHECK(outcome.err.find("bad.json: /sea_states/0/gamma = 12: must be a number in [1, 10]") != std::string::npos);
  CHECK(outcome.err.find("bad.json: /headings_deg/1 = 400: must be a heading in [0, 360)") != std::string::npos);
  CHECK(outcome.err.find("bad.json: /runs_per_case = 0: must be an integer in [1, 1000000]") != std::string::npos);
  CHECK(outcome.err.find("bad.json: /simulation/ramp_s = 600: must be shorter than duration_s") != std::string::npos);
  CHECK(outcome.err.find("bad.json: /colour = \"red\": unknown key") != std::string::npos);
  CHECK(entries(work) == std::set<std::string>{"bad.json"});
  fs::remove_all(work);
  fs::remove_all(capture);
}

TEST_CASE("validate exits 2 on a file that is missing or not JSON, and on a missing argument") {
  const fs::path work = make_temp_dir("work");
  const fs::path capture = make_temp_dir("capture");
  const Outcome missing = run_ctvsim("validate absent.json", work, capture);
  CHECK(missing.exit_code == 2);
  CHECK(missing.err.find("absent.json") != std::string::npos);
  write_text(work / "broken.json", "{\"schema\": \"ctvsim.campaign/1\",");
  const Outcome broken = run_ctvsim("validate broken.json", work, capture);
  CHECK(broken.exit_code == 2);
  CHECK(broken.err.find("broken.json: (document) = (not valid JSON)") != std::string::npos);
  CHECK(run_ctvsim("validate", work, capture).exit_code == 2);
  CHECK(entries(work) == std::set<std::string>{"broken.json"});
  fs::remove_all(work);
  fs::remove_all(capture);
}

TEST_CASE("a vessel file's errors name the vessel file") {
  const fs::path work = make_temp_dir("work");
  const fs::path capture = make_temp_dir("capture");
  nlohmann::json vessel = nlohmann::json::parse(read_text(fixtures_dir() / "vessel.json"));
  vessel["hydro"]["database"] = (fixtures_dir() / "hydro" / "box").string();
  vessel["hydro"]["drift_database"] = (fixtures_dir() / "hydro" / "box").string();
  vessel["mass_t"] = "heavy";
  write_text(work / "v.json", vessel.dump());
  nlohmann::json campaign = nlohmann::json::parse(read_text(fixtures_dir() / "campaign.json"));
  campaign["vessel"] = "v.json";
  campaign["landing"] = (fixtures_dir() / "landing.json").string();
  write_text(work / "c.json", campaign.dump());
  const Outcome outcome = run_ctvsim("validate c.json", work, capture);
  INFO(outcome.err);
  CHECK(outcome.exit_code == 2);
  CHECK(outcome.err.find("  v.json: /mass_t = \"heavy\": must be a number in (0, 100000] (t)") != std::string::npos);
  CHECK(entries(work) == std::set<std::string>{"c.json", "v.json"});
  fs::remove_all(work);
  fs::remove_all(capture);
}

namespace {

// A campaign directory made for one hostile input: the campaign c.json and any vessel or landing
// file beside it, written from the fixtures with one value changed.
struct HostileCase {
  std::string name;                                              // what is wrong, for messages
  std::vector<std::pair<std::string, std::string>> files;        // file name in the work dir -> content
  std::string error;                                             // the line validate and run must both print
  std::string allowed_part;                                      // a part of its allowed-text
};

// The fixture campaign with its vessel and landing referenced by absolute path, POINTER set to VALUE.
std::string fixture_campaign_with(const std::string& pointer, const nlohmann::json& value) {
  nlohmann::json campaign = nlohmann::json::parse(read_text(fixtures_dir() / "campaign.json"));
  campaign["vessel"] = (fixtures_dir() / "vessel.json").string();
  campaign["landing"] = (fixtures_dir() / "landing.json").string();
  if (!pointer.empty()) campaign[nlohmann::json::json_pointer(pointer)] = value;
  return campaign.dump(2);
}

// The fixture file NAME (vessel.json or landing.json) with POINTER set to VALUE, its relative
// database paths made absolute.
nlohmann::json fixture_file_with(const std::string& name, const std::string& pointer, const nlohmann::json& value) {
  nlohmann::json file = nlohmann::json::parse(read_text(fixtures_dir() / name));
  if (file.contains("hydro")) {
    file["hydro"]["database"] = (fixtures_dir() / "hydro" / "box").string();
    file["hydro"]["drift_database"] = (fixtures_dir() / "hydro" / "box").string();
  }
  file[nlohmann::json::json_pointer(pointer)] = value;
  return file;
}

// The hostile inputs that validate once passed and run then refused, crashed on or blew up in.
std::vector<HostileCase> hostile_cases() {
  std::vector<HostileCase> cases;
  cases.push_back({"energy_cut 1e-16", {{"c.json", fixture_campaign_with("/waves/energy_cut", 1e-16)}},
                   "c.json: /waves/energy_cut = 1e-16: must be a number in [1e-10, 0.1]", ""});
  cases.push_back({"even directions", {{"c.json", fixture_campaign_with("/waves/directions", 20)}},
                   "c.json: /waves/directions = 20: must be odd", ""});
  cases.push_back({"directions above 361", {{"c.json", fixture_campaign_with("/waves/directions", 363)}},
                   "c.json: /waves/directions = 363: must be an integer in [1, 361]", ""});
  cases.push_back({"spreading_s above 1000", {{"c.json", fixture_campaign_with("/sea_states/0/spreading_s", 1001)}},
                   "c.json: /sea_states/0/spreading_s = 1001: must be a number in [1, 1000]", ""});
  cases.push_back({"dt_s 1e-8", {{"c.json", fixture_campaign_with("/simulation/dt_s", 1e-8)}},
                   "c.json: /simulation/dt_s = 1e-08: makes the case of /sea_states/0 need about",
                   "allowed: at most 2 GB a case"});
  nlohmann::json flat = fixture_file_with("landing.json", "/contact/model", "compliant");
  flat["contact"]["force_deflection"] = {{0.0, 0.0}, {0.05, 40.0}, {0.1, 40.0}};
  nlohmann::json campaign = nlohmann::json::parse(fixture_campaign_with("", nullptr));
  campaign["landing"] = "l.json";
  cases.push_back({"flat fender curve", {{"c.json", campaign.dump()}, {"l.json", flat.dump()}},
                   "l.json: /contact/force_deflection/2 = [0.1,40.0]: ", "forces must increase strictly"});
  const nlohmann::json tall = fixture_file_with("landing.json", "/tubes/top_z_m", 1e154);
  cases.push_back({"tube top at 1e154 m", {{"c.json", campaign.dump()}, {"l.json", tall.dump()}},
                   "l.json: /tubes/top_z_m = 1e+154: must be a number in [-100, 100] (m, world frame)", ""});
  // A .hst without its (3,3) line and a vessel without the K33 override: free heave, no restoring.
  std::string hst = read_text(fixtures_dir() / "hydro" / "box.hst");
  const std::size_t line = hst.find("     3     3");
  hst.erase(line, hst.find('\n', line) + 1 - line);
  nlohmann::json vessel = fixture_file_with("vessel.json", "/hydro/database", "box");
  vessel["restoring"].erase("K33_kN_m");
  nlohmann::json with_vessel = nlohmann::json::parse(fixture_campaign_with("", nullptr));
  with_vessel["vessel"] = "v.json";
  cases.push_back({".hst without its (3,3) line",
                   {{"c.json", with_vessel.dump()},
                    {"v.json", vessel.dump()},
                    {"box.1", read_text(fixtures_dir() / "hydro" / "box.1")},
                    {"box.3", read_text(fixtures_dir() / "hydro" / "box.3")},
                    {"box.hst", hst}},
                   "v.json: /hydro/database = \"box\": gives the free heave no restoring", "/restoring/K33_kN_m"});
  return cases;
}

}  // namespace

TEST_CASE("validate and run agree on inputs validate once passed: both exit 2 naming file and path, write nothing") {
  for (const HostileCase& hostile : hostile_cases()) {
    INFO(hostile.name);
    const fs::path work = make_temp_dir("work");
    const fs::path capture = make_temp_dir("capture");
    std::set<std::string> written;
    for (const auto& [name, content] : hostile.files) {
      write_text(work / name, content);
      written.insert(name);
    }
    for (const std::string command : {"validate c.json", "run c.json --db out.sqlite --quiet"}) {
      INFO(command);
      const Outcome outcome = run_ctvsim(command, work, capture);
      INFO(outcome.err);
      CHECK(outcome.exit_code == 2);
      CHECK(outcome.out.empty());
      CHECK(outcome.err.find(hostile.error) != std::string::npos);
      CHECK(outcome.err.find(hostile.allowed_part) != std::string::npos);
      CHECK(entries(work) == written);
    }
    fs::remove_all(work);
    fs::remove_all(capture);
  }
}

TEST_CASE("validate checks the wave band against the database: the minimal campaign of docs/campaign.md at Tp 7 s") {
  const fs::path work = make_temp_dir("band");
  const fs::path capture = make_temp_dir("band-out");
  const fs::path campaigns = fs::path(CTVSIM_SOURCE_DIR) / "campaigns";
  // The campaign's text, with WAVES (a `, "waves": {...}` member, or nothing) appended.
  const auto campaign_text = [&](const std::string& waves) {
    return R"({"schema": "ctvsim.campaign/1", "seed": 7, "vessel": ")" + (campaigns / "vessels" / "ctv25.json").string() +
           R"(", "landing": ")" + (campaigns / "landings" / "monopile6.json").string() +
           R"(", "sea_states": [{"hs_m": 1.5, "tp_s": 7.0}], "headings_deg": [0], "runs_per_case": 50,
           "simulation": {"duration_s": 120, "ramp_s": 20})" + waves + "}";
  };
  write_text(work / "c.json", campaign_text(""));
  const Outcome refused = run_ctvsim("validate c.json", work, capture);
  INFO(refused.err);
  CHECK(refused.exit_code == 2);
  CHECK(refused.err.find("c.json: /sea_states/0 = (Hs 1.5 m, Tp 7 s): must have its wave components") != std::string::npos);
  CHECK(refused.err.find("inside [0.2, 4.3] rad/s of the database") != std::string::npos);
  const std::string proposal = "waves.energy_cut >= ";
  const auto at = refused.err.find(proposal);
  REQUIRE(at != std::string::npos);
  const std::string cut = refused.err.substr(at + proposal.size(), refused.err.find(' ', at + proposal.size()) - at -
                                                                       proposal.size());
  CAPTURE(cut);
  const std::string left_out_words = "and leaves out ";
  const auto left_at = refused.err.find(left_out_words);
  REQUIRE(left_at != std::string::npos);
  const double left_out = std::stod(refused.err.substr(left_at + left_out_words.size()));
  CHECK(entries(work) == std::set<std::string>{"c.json"});
  CHECK(run_ctvsim("run c.json --quiet", work, capture).exit_code == 2);
  CHECK(entries(work) == std::set<std::string>{"c.json"});
  // The cut the message proposes validates and runs; so does the cap, which records what it leaves out.
  write_text(work / "c.json", campaign_text(R"(, "waves": {"energy_cut": )" + cut + "}"));
  CHECK(run_ctvsim("validate c.json", work, capture).exit_code == 0);
  CHECK(run_ctvsim("simulate c.json --heading 0 --seed 1", work, capture).exit_code == 0);
  write_text(work / "c.json", campaign_text(R"(, "waves": {"cap_at_database": true})"));
  CHECK(run_ctvsim("validate c.json", work, capture).exit_code == 0);
  const Outcome capped = run_ctvsim("simulate c.json --heading 0 --seed 1", work, capture);
  REQUIRE(capped.exit_code == 0);
  // energy_cut_frequency: the cap's share above 4.3 rad/s plus at most energy_cut / 2 below the band.
  const double recorded = nlohmann::json::parse(capped.out).at("criteria").at("energy_cut_frequency").get<double>();
  CHECK(recorded >= left_out * 0.999);
  CHECK(recorded <= left_out * 1.001 + 0.5e-4);
  fs::remove_all(work);
  fs::remove_all(capture);
}
