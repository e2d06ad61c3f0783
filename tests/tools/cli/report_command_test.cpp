// Tests of tools/cli/command_report.cpp through the built ctvsim executable: formats, plots, exit
// codes, and statistics equal to an independent computation from the raw rows; and the plots of
// `ctvsim hydro rao|irf --plot`, drawn by the same tools/report figures.
#include <sys/wait.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <numeric>
#include <string>
#include <vector>

#include <doctest/doctest.h>
#include <nlohmann/json.hpp>

#include "store/results_database.hpp"

namespace {

namespace fs = std::filesystem;
namespace engine = ctvsim::engine;
namespace store = ctvsim::store;

// The ctvsim executable of this build.
fs::path ctvsim_binary() { return fs::path(CTVSIM_BINARY_DIR) / "bin" / "ctvsim"; }

// A fresh empty directory under the system temporary directory.
fs::path make_temp_dir() {
  std::string pattern = (fs::temp_directory_path() / "ctvsim-report-XXXXXX").string();
  REQUIRE(mkdtemp(pattern.data()) != nullptr);
  return pattern;
}

// The whole content of FILE.
std::string read_text(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

// What one ctvsim invocation returned.
struct Outcome {
  int exit_code = -1;
  std::string out;
  std::string err;
};

// Runs `ctvsim ARGS` in DIR.
Outcome run_ctvsim(const std::string& args, const fs::path& dir) {
  REQUIRE_MESSAGE(fs::exists(ctvsim_binary()), "ctvsim is not built: " << ctvsim_binary());
  const std::string command = "cd '" + dir.string() + "' && '" + ctvsim_binary().string() + "' " + args +
                              " > stdout.txt 2> stderr.txt";
  const int status = std::system(command.c_str());
  Outcome o;
  o.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  o.out = read_text(dir / "stdout.txt");
  o.err = read_text(dir / "stderr.txt");
  return o;
}

// Friction of run SEED in case HEADING_INDEX of the test database.
double friction_of(int heading_index, int seed) { return 0.01 + 0.004 * seed + 0.02 * heading_index; }

// Writes a database of one sea state, headings 0 and 90 deg, 5 runs each, the Carbon Trust form
// 0.01 seed + 0.02 heading_index against a limit of 0.03 (seed 4 at 90 deg failed;
// seed 3 at 0 deg with a stored time series). Every run of the last ALL_FAILED_HEADINGS headings
// fails instead: seeds 0-2 blow up at t = 10 + seed s, seeds 3-4 diverge.
void write_database(const fs::path& db, int all_failed_headings = 0) {
  store::CampaignRecord campaign;
  campaign.name = "report-cli";
  campaign.fingerprint = "cafe";
  campaign.resolved_json = R"({"criteria": {"friction_limit": 0.04, "carbon_trust_limit": 0.03}})";
  campaign.runs_per_case = 5;
  campaign.series_policy = store::SeriesPolicy::all;
  for (int h = 0; h < 2; ++h) {
    store::CaseRecord c;
    c.case_id = h;
    c.heading_index = h;
    c.heading_deg = 90.0 * h;
    c.hs_m = 1.75;
    c.tp_s = 11.3;
    c.gamma = 3.3;
    c.spreading_s = std::numeric_limits<double>::infinity();
    campaign.cases.push_back(c);
  }
  std::vector<engine::RunResult> results;
  for (int h = 0; h < 2; ++h) {
    for (int seed = 0; seed < 5; ++seed) {
      engine::RunResult r;
      r.key = engine::JobKey{0, 0, h, 90.0 * h, static_cast<std::uint64_t>(seed)};
      r.criteria.friction = friction_of(h, seed);
      r.criteria.friction_carbon_trust = 0.01 * seed + 0.02 * h;
      r.criteria.roll_rms_deg = 0.5 + 0.1 * seed;
      r.criteria.lateral = 0.1;
      if (h == 1 && seed == 4) {
        r.status = engine::RunStatus::failed;
        r.failure_reason = "diverged";
      }
      if (h >= 2 - all_failed_headings) {
        r.status = engine::RunStatus::failed;
        r.failure_reason = seed < 3 ? "blow-up at t = " + std::to_string(10 + seed) + " s" : "diverged";
        r.failure_time_s = 10.0 + seed;
      }
      if (h == 0 && seed == 3) {
        engine::TimeSeries s;
        for (int i = 0; i < 200; ++i) {
          const double t = 0.1 * i;
          s.t_s.push_back(t);
          s.eta_f_m.push_back(0.5 * std::sin(t));
          s.z_contact_W_m.push_back(i < 100 ? 1.0 : 0.6);
          s.contact_state.push_back(i == 100 ? 2 : 1);
          s.normal_N.push_back(1.4e5);
          for (auto* channel : {&s.friction_N, &s.surge_m, &s.heave_m, &s.roll_deg, &s.pitch_deg, &s.F_y_hydro_N,
                                &s.thrust_N}) {
            channel->push_back(0.0);
          }
        }
        r.series = s;
      }
      results.push_back(r);
    }
  }
  store::ResultsDatabase database(db, campaign, store::OpenPolicy::replace, "test");
  database.write_batch(results);
}

// The resolved campaign of the shard database: the inputs the report must state.
constexpr const char* kShardResolvedJson = R"({"name": "shard", "runs_per_case": 4,
  "vessel": {"source_file": "vessels/ctv25.json", "name": "ctv25", "propulsion": {"bollard_pull_t": 17.5, "bollard_pull_N": 171675.0}},
  "landing": {"source_file": "landings/monopile6.json", "name": "monopile6", "contact": {"mu_static": 0.8, "mu_dynamic": 0.6}},
  "sea_states": [{"hs_m": 1.75, "tp_s": 11.3, "gamma": 3.3, "spreading_s": 10}],
  "simulation": {"duration_s": 600, "ramp_s": 30, "dt_s": 0.01}, "waves": {"energy_cut": 0.002},
  "operation": {"thrust_fraction": 0.7}, "criteria": {"friction_limit": 0.05}, "early_stop": null})";

// Writes the database one shard of a two-heading campaign leaves: 4 runs at heading 0, none at 90.
void write_shard_database(const fs::path& db) {
  store::CampaignRecord campaign;
  campaign.name = "shard";
  campaign.fingerprint = "5a4d";
  campaign.resolved_json = kShardResolvedJson;
  campaign.runs_per_case = 4;
  for (int h = 0; h < 2; ++h) {
    store::CaseRecord c;
    c.case_id = h;
    c.heading_index = h;
    c.heading_deg = 90.0 * h;
    c.hs_m = 1.75;
    c.tp_s = 11.3;
    c.gamma = 3.3;
    c.spreading_s = 10.0;
    campaign.cases.push_back(c);
  }
  std::vector<engine::RunResult> results;
  for (int seed = 0; seed < 4; ++seed) {
    engine::RunResult r;
    r.key = engine::JobKey{0, 0, 0, 0.0, static_cast<std::uint64_t>(seed)};
    r.criteria.friction = seed == 0 ? 0.1 : 0.0;
    r.criteria.roll_rms_deg = 0.5;
    results.push_back(r);
  }
  store::ResultsDatabase database(db, campaign, store::OpenPolicy::replace, "9.8.7-test");
  database.write_batch(results);
}

}  // namespace

TEST_CASE("ctvsim report: JSON statistics equal an independent computation from the raw rows") {
  const fs::path dir = make_temp_dir();
  write_database(dir / "results.sqlite");
  const Outcome o = run_ctvsim("report results.sqlite --format json", dir);
  REQUIRE(o.exit_code == 0);
  const auto j = nlohmann::json::parse(o.out);
  CHECK(j["campaign"]["name"] == "report-cli");
  REQUIRE(j["cases"].size() == 2);
  for (int h = 0; h < 2; ++h) {
    std::vector<double> values;
    for (int seed = 0; seed < (h == 1 ? 4 : 5); ++seed) {
      values.push_back(friction_of(h, seed));
    }
    const double n = static_cast<double>(values.size());
    const double mean = std::accumulate(values.begin(), values.end(), 0.0) / n;
    double squares = 0.0;
    for (double v : values) squares += (v - mean) * (v - mean);
    const auto& friction = j["cases"][h]["criteria"]["friction"];
    CHECK(friction["n"] == values.size());
    CHECK(friction["mean"].get<double>() == doctest::Approx(mean).epsilon(1e-12));
    CHECK(friction["std"].get<double>() == doctest::Approx(std::sqrt(squares / (n - 1.0))).epsilon(1e-12));
    CHECK(friction["min"].get<double>() == doctest::Approx(values.front()).epsilon(1e-12));
    CHECK(friction["max"].get<double>() == doctest::Approx(values.back()).epsilon(1e-12));
    CHECK(friction["limit"] == 0.04);
    CHECK(friction["pass"] == (mean <= 0.04));
  }
  // The Carbon Trust form, with the stored campaign's limit: means 0.02 (heading 0, seeds 0-4) and
  // 0.035 (heading 90, seeds 0-3).
  const auto& carbon_trust_0 = j["cases"][0]["criteria"]["friction_carbon_trust"];
  const auto& carbon_trust_90 = j["cases"][1]["criteria"]["friction_carbon_trust"];
  CHECK(carbon_trust_0["mean"].get<double>() == doctest::Approx(0.02).epsilon(1e-12));
  CHECK(carbon_trust_0["limit"] == 0.03);
  CHECK(carbon_trust_0["pass"] == true);
  CHECK(carbon_trust_90["mean"].get<double>() == doctest::Approx(0.035).epsilon(1e-12));
  CHECK(carbon_trust_90["pass"] == false);
  CHECK(j["cases"][1]["runs"] == 5);
  CHECK(j["cases"][1]["failed_runs"] == 1);
  CHECK(j["cases"][0]["sea_state"]["spreading_s"] == "long_crested");
  fs::remove_all(dir);
}

TEST_CASE("ctvsim report: table, CSV and Markdown in percent; --plots writes the page and plots") {
  const fs::path dir = make_temp_dir();
  write_database(dir / "results.sqlite");
  const Outcome csv = run_ctvsim("report results.sqlite --format csv", dir);
  REQUIRE(csv.exit_code == 0);
  // Heading 0: friction mean 1.8 % over 5 runs (CSV in display units).
  const std::string row_start = ",0,5,0,friction,%,5,";
  const std::size_t at = csv.out.find(row_start);
  REQUIRE(at != std::string::npos);
  CHECK(std::stod(csv.out.substr(at + row_start.size())) == doctest::Approx(1.8).epsilon(1e-12));
  const Outcome table = run_ctvsim("report results.sqlite", dir);
  CHECK(table.exit_code == 0);
  CHECK(table.out.find("Friction Gamma_f [%]") != std::string::npos);
  CHECK(run_ctvsim("report results.sqlite --format markdown", dir).out.find("## Sea state 0") != std::string::npos);

  const Outcome plots = run_ctvsim("report results.sqlite --plots site", dir);
  REQUIRE(plots.exit_code == 0);
  for (const char* file : {"index.html", "p_plot_sea_state_0.png", "p_plot_sea_state_0.svg",
                           "convergence_sea_state_0.png", "time_series.png", "time_series.svg"}) {
    CHECK_MESSAGE(fs::exists(dir / "site" / file), file);
  }
  CHECK_FALSE(fs::exists(dir / "site" / "operability.png"));
  const Outcome chosen = run_ctvsim("report results.sqlite --plots chosen --series-heading 0 --series-seed 3", dir);
  CHECK(chosen.exit_code == 0);
  CHECK(read_text(dir / "chosen" / "index.html").find("seed 3") != std::string::npos);
  fs::remove_all(dir);
}

TEST_CASE("ctvsim report: bad input exits 2 with a message and no output") {
  const fs::path dir = make_temp_dir();
  write_database(dir / "results.sqlite");
  std::ofstream(dir / "junk.sqlite") << "not a database";
  const Outcome missing = run_ctvsim("report missing.sqlite", dir);
  CHECK(missing.exit_code == 2);
  CHECK(missing.err.find("missing.sqlite") != std::string::npos);
  const Outcome junk = run_ctvsim("report junk.sqlite", dir);
  CHECK(junk.exit_code == 2);
  CHECK(junk.out.empty());
  CHECK(junk.err.find("junk.sqlite") != std::string::npos);
  const Outcome format = run_ctvsim("report results.sqlite --format xml", dir);
  CHECK(format.exit_code == 2);
  std::ofstream(dir / "blocker") << "a file where the plots folder should go";
  const Outcome unwritable = run_ctvsim("report results.sqlite --plots blocker/site", dir);
  CHECK(unwritable.exit_code == 2);
  CHECK(unwritable.out.empty());
  CHECK(unwritable.err.find("blocker/site") != std::string::npos);
  const Outcome no_series = run_ctvsim("report results.sqlite --plots s --series-heading 90 --series-seed 1", dir);
  CHECK(no_series.exit_code == 2);
  CHECK(no_series.err.find("no stored time series") != std::string::npos);
  fs::remove_all(dir);
}

TEST_CASE("ctvsim report: a heading whose runs all failed is reported as all-failed, with the reasons counted") {
  const fs::path dir = make_temp_dir();
  write_database(dir / "results.sqlite", 1);
  const Outcome json = run_ctvsim("report results.sqlite --format json", dir);
  REQUIRE(json.exit_code == 0);
  const auto j = nlohmann::json::parse(json.out);
  const auto& failed = j["cases"][1];
  CHECK(failed["heading_deg"] == 90.0);
  CHECK(failed["runs"] == 5);
  CHECK(failed["failed_runs"] == 5);
  CHECK(failed["ok_runs"] == 0);
  CHECK(failed["all_failed"] == true);
  CHECK(failed["failure_reasons"] == nlohmann::json{{"blow-up at t = # s", 3}, {"diverged", 2}});
  CHECK(failed["criteria"]["friction"]["n"] == 0);
  CHECK(failed["criteria"]["friction"]["mean"].is_null());
  CHECK(failed["criteria"]["friction"]["pass"] == false);
  CHECK(j["cases"][0]["criteria"]["friction"]["n"] == 5);

  const Outcome table = run_ctvsim("report results.sqlite", dir);
  CHECK(table.exit_code == 0);
  CHECK(table.out.find("heading 90 deg: 5 of 5 runs failed (all: no statistics): 3 x blow-up at t = # s; 2 x diverged") !=
        std::string::npos);
  CHECK(run_ctvsim("report results.sqlite --format csv", dir).exit_code == 0);
  CHECK(run_ctvsim("report results.sqlite --format markdown", dir).out.find("## Failed runs") != std::string::npos);

  const Outcome plots = run_ctvsim("report results.sqlite --plots site", dir);
  CHECK_MESSAGE(plots.exit_code == 0, plots.err);
  for (const char* file : {"index.html", "p_plot_sea_state_0.png", "convergence_sea_state_0.png", "time_series.png"}) {
    CHECK_MESSAGE(fs::exists(dir / "site" / file), file);
  }
  CHECK(read_text(dir / "site" / "index.html").find("5 of 5 runs failed (all: no statistics)") != std::string::npos);

  // Every run of the sea state failed: the convergence plot has no data at all (it once failed with
  // cairo's "invalid matrix").
  write_database(dir / "all-failed.sqlite", 2);
  const Outcome all = run_ctvsim("report all-failed.sqlite --plots all-site", dir);
  CHECK_MESSAGE(all.exit_code == 0, all.err);
  CHECK(fs::exists(dir / "all-site" / "convergence_sea_state_0.png"));
  CHECK(all.out.find("heading 0 deg: 5 of 5 runs failed (all: no statistics)") != std::string::npos);
  fs::remove_all(dir);
}

TEST_CASE("ctvsim hydro rao --plot and irf --plot draw with the report's figures (PNG and SVG)") {
  const fs::path sphere = fs::path(CTVSIM_VALIDATION_DIR) / "wamit" / "Sphere" / "sphere";
  REQUIRE_MESSAGE(fs::exists(sphere.string() + ".1"), "missing: the WAMIT reference runs (tests/data/wamit)");
  const fs::path dir = make_temp_dir();
  const Outcome rao = run_ctvsim("hydro rao '" + sphere.string() +
                                     "' --mass-kg 267898 --cog-m 0,0,-1 --gyration-m 3,3,3 --free-dofs 1,3,5"
                                     " --format csv --plot rao.png",
                                 dir);
  REQUIRE_MESSAGE(rao.exit_code == 0, rao.err);
  const Outcome irf = run_ctvsim("hydro irf '" + sphere.string() + "' --format csv --plot irf", dir);
  REQUIRE_MESSAGE(irf.exit_code == 0, irf.err);
  for (const char* stem : {"rao", "irf"}) {
    CAPTURE(stem);
    const std::string png = read_text(dir / (std::string(stem) + ".png"));
    CHECK(png.rfind("\x89PNG\r\n\x1a\n", 0) == 0);
    const std::string svg = read_text(dir / (std::string(stem) + ".svg"));
    CHECK(svg.find("<svg") != std::string::npos);
  }
  CHECK(!fs::exists(dir / "rao.png.png"));
  // One row of amplitude and phase panels per free DOF: three DOFs draw a taller figure than one.
  const Outcome heave = run_ctvsim("hydro rao '" + sphere.string() +
                                       "' --mass-kg 267898 --cog-m 0,0,-1 --gyration-m 3,3,3 --free-dofs 3"
                                       " --format csv --plot heave",
                                   dir);
  REQUIRE(heave.exit_code == 0);
  // The image height: bytes 20-23 of a PNG (IHDR), big-endian.
  const auto png_height = [](const std::string& png) {
    REQUIRE(png.size() > 24);
    std::uint32_t h = 0;
    for (int i = 20; i < 24; ++i) h = (h << 8U) | static_cast<unsigned char>(png[static_cast<std::size_t>(i)]);
    return h;
  };
  CHECK(png_height(read_text(dir / "rao.png")) > 2 * png_height(read_text(dir / "heave.png")));
  fs::remove_all(dir);
}

TEST_CASE("ctvsim report: a criterion cell that is not a number is a corrupt run: named, left out, counted, exit 1") {
  const fs::path dir = make_temp_dir();
  write_database(dir / "results.sqlite");
  {
    // Hostile: text in a REAL criterion, a BLOB in another, text in an INTEGER count, infinity and
    // NULL in ok runs. Allowed: NULL in a column a migration added (not measured by older runs).
    store::Connection conn(dir / "results.sqlite", store::Connection::Mode::read_write);
    conn.exec("UPDATE runs SET friction = 'abc' WHERE case_id = 0 AND seed = 2; "
              "UPDATE runs SET roll_rms_deg = x'00ff' WHERE case_id = 1 AND seed = 0; "
              "UPDATE runs SET slip_events = 'many' WHERE case_id = 1 AND seed = 1; "
              "UPDATE runs SET friction = 9e999 WHERE case_id = 0 AND seed = 0; "
              "UPDATE runs SET lateral = NULL WHERE case_id = 0 AND seed = 1; "
              "UPDATE runs SET coulomb_slide_breach = NULL;");
  }
  const Outcome json = run_ctvsim("report results.sqlite --format json", dir);
  INFO(json.err);
  CHECK(json.exit_code == 1);
  const auto j = nlohmann::json::parse(json.out);
  REQUIRE(j["corrupt_runs"].size() == 5);
  CHECK(j["corrupt_runs"][0]["reason"] == "friction is inf in an ok run, not a finite number");
  CHECK(j["corrupt_runs"][1]["reason"] == "lateral is NULL in an ok run");
  CHECK(j["corrupt_runs"][2]["case_id"] == 0);
  CHECK(j["corrupt_runs"][2]["seed"] == 2);
  CHECK(j["corrupt_runs"][2]["reason"] == "friction is 'abc', not a number");
  CHECK(j["cases"][0]["runs"] == 2);
  CHECK(j["cases"][1]["runs"] == 3);
  CHECK(json.err.find("skipped the corrupt run of case 0, seed 2: friction is 'abc', not a number") !=
        std::string::npos);
  CHECK(json.err.find("skipped the corrupt run of case 1, seed 1: slip_events is 'many', not a number") !=
        std::string::npos);
  CHECK(j["corrupt_runs"][3]["reason"] == "roll_rms_deg is a BLOB of 2 bytes, not a number");
  CHECK(json.err.find("5 corrupt run(s) left out of the statistics") != std::string::npos);
  for (const char* format : {"table", "markdown", "csv"}) {
    CAPTURE(format);
    const Outcome o = run_ctvsim(std::string("report results.sqlite --format ") + format, dir);
    CHECK(o.exit_code == 1);
    CHECK(o.err.find("5 corrupt run(s)") != std::string::npos);
    if (std::string(format) != "csv") {
      CHECK(o.out.find("5 corrupt run(s) left out of the statistics: case 0 seed 0 (friction is inf in an ok run, not "
                       "a finite number); case 0 seed 1") != std::string::npos);
    }
  }
  const Outcome plots = run_ctvsim("report results.sqlite --plots plots", dir);
  CHECK(plots.exit_code == 1);
  CHECK(fs::exists(dir / "plots" / "index.html"));
  fs::remove_all(dir);
}

TEST_CASE("ctvsim report: a database in a read-only directory is reported, no file created; refusals leave none") {
  const fs::path dir = make_temp_dir();
  fs::create_directory(dir / "ro");
  write_database(dir / "ro" / "results.sqlite");
  std::ofstream(dir / "ro" / "notes.sqlite") << "notes\n";
  {
    store::Connection other(dir / "ro" / "photos.sqlite", store::Connection::Mode::create);
    other.exec("PRAGMA journal_mode = WAL; CREATE TABLE photos (id INTEGER PRIMARY KEY, jpeg BLOB)");
  }
  const auto listing = [&dir] {
    std::vector<std::string> names;
    for (const auto& entry : fs::directory_iterator(dir / "ro")) names.push_back(entry.path().filename().string());
    std::sort(names.begin(), names.end());
    return names;
  };
  const std::vector<std::string> files = {"notes.sqlite", "photos.sqlite", "results.sqlite"};
  REQUIRE(listing() == files);
  fs::permissions(dir / "ro", fs::perms::owner_read | fs::perms::owner_exec | fs::perms::group_read |
                                  fs::perms::group_exec | fs::perms::others_read | fs::perms::others_exec);
  // What this proves: the report reads the database without creating any file beside it (no -wal,
  // no -shm, even as root, whom mode 0555 does not stop), which is what a read-only directory needs.
  const Outcome o = run_ctvsim("report ro/results.sqlite --format json", dir);
  INFO(o.err);
  CHECK(o.exit_code == 0);
  CHECK(nlohmann::json::parse(o.out)["cases"].size() == 2);
  CHECK(listing() == files);
  // Hostile: a text file, another application's SQLite file (WAL mode), the database as --plots.
  for (const char* args : {"report ro/notes.sqlite", "report ro/photos.sqlite",
                           "report ro/results.sqlite --plots ro/results.sqlite"}) {
    CAPTURE(args);
    const Outcome refused = run_ctvsim(args, dir);
    CHECK(refused.exit_code == 2);
    CHECK(listing() == files);
  }
  CHECK(run_ctvsim("report ro/results.sqlite --plots ro/results.sqlite", dir).err.find(
            "an output never replaces an input") != std::string::npos);
  fs::permissions(dir / "ro", fs::perms::owner_all);
  fs::remove_all(dir);
}

TEST_CASE("ctvsim report: a shard's database states its inputs, lists the case not run and warns of the missing runs") {
  const fs::path dir = make_temp_dir();
  write_shard_database(dir / "shard.sqlite");
  const Outcome json = run_ctvsim("report shard.sqlite --format json", dir);
  REQUIRE(json.exit_code == 0);
  const nlohmann::json j = nlohmann::json::parse(json.out);
  const nlohmann::json& in = j["inputs"];
  CHECK(in["vessel"]["name"] == "ctv25");
  CHECK(in["vessel"]["file"] == "vessels/ctv25.json");
  CHECK(in["landing"]["name"] == "monopile6");
  CHECK(in["landing"]["mu_static"] == 0.8);
  CHECK(in["landing"]["mu_dynamic"] == 0.6);
  CHECK(in["thrust_fraction"] == 0.7);
  CHECK(in["bollard_pull_N"] == 171675.0);
  CHECK(in["duration_s"] == 600.0);
  CHECK(in["dt_s"] == 0.01);
  CHECK(in["energy_cut"] == 0.002);
  CHECK(in["spreading_s"] == nlohmann::json::array({10.0}));
  CHECK(in["runs_per_case"] == 4);
  CHECK(in["ctvsim_version"] == "9.8.7-test");
  CHECK(in["created_utc"].get<std::string>().size() == 20);  // 2026-12-20T07:00:00Z
  CHECK(in["campaign_fingerprint"] == "5a4d");
  CHECK(in["results_fingerprint"].get<std::string>().size() == 16);
  CHECK(j["missing_runs"] == 4);
  CHECK(j["cases"][1]["not_run"] == true);
  CHECK(j["cases"][1]["criteria"]["friction"]["pass"].is_null());
  // Friction 0.1, 0, 0, 0: the Student interval would reach below 0.
  const nlohmann::json& ci = j["cases"][0]["criteria"]["friction"]["ci95"];
  CHECK(ci[0] == 0.0);
  CHECK(ci[1].get<double>() > 0.025);

  const Outcome md = run_ctvsim("report shard.sqlite --format markdown", dir);
  REQUIRE(md.exit_code == 0);
  CHECK(md.out.find("## Inputs") != std::string::npos);
  CHECK(md.out.find("| Thrust | 0.7 of the bollard pull, 171.675 kN |") != std::string::npos);
  CHECK(md.out.find("| Friction coefficient mu (static / dynamic) | 0.8 / 0.6 |") != std::string::npos);
  CHECK(md.out.find("| Landing | monopile6 (landings/monopile6.json) |") != std::string::npos);
  CHECK(md.out.find("4 of 8 runs (4 per case x 2 cases) are not in the database") != std::string::npos);
  CHECK(md.out.find("| 90 | Friction Gamma_f [%] | 0 | 0 |") != std::string::npos);
  CHECK(md.out.find("not run |") != std::string::npos);

  const Outcome plots = run_ctvsim("report shard.sqlite --plots site", dir);
  REQUIRE(plots.exit_code == 0);
  const std::string html = read_text(dir / "site" / "index.html");
  CHECK(html.find("<h2 id=\"inputs\">Inputs</h2>") != std::string::npos);
  CHECK(html.find("<td class=\"text\">0.7 of the bollard pull, 171.675 kN</td>") != std::string::npos);
  CHECK(html.find("<td class=\"notrun\">not run</td>") != std::string::npos);
  fs::remove_all(dir);
}
