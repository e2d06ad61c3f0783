// End-to-end campaign runs through the ctvsim executable with the real engine, on a small campaign
// on the validation data's WAMIT sphere (and on a shortened demo once its databases exist): 1 and 2
// threads give identical rows; kill -9 then resume equals an uninterrupted run; three shards
// (--shard, Slurm and Kubernetes variables) merged with `ctvsim merge` equal one node; bad inputs,
// a case whose Model cannot be built among them, exit 2 and change nothing; --new and merge replace
// only a ctvsim database, never a FIFO, a device node or a link; a second run on a database in use
// exits 2 naming the first; the early stop keeps each case's first prefix that meets its targets.
#include <algorithm>
#include <cmath>
#include <csignal>
#include <fstream>
#include <iterator>
#include <map>
#include <string>
#include <vector>

#include <doctest/doctest.h>
#include <nlohmann/json.hpp>
#include <sys/stat.h>
#include <sys/sysmacros.h>
#include <sys/wait.h>
#include <unistd.h>

#include "scheduler/campaign.hpp"
#include "scheduler/student_t.hpp"
#include "store/reader.hpp"
#include "tests/support/child_process.hpp"
#include "tests/support/store_fixture.hpp"

namespace ctvsim::scheduler {

using namespace ctvsim::testing;
using namespace store::testing;

namespace {

const std::filesystem::path kDemo = std::filesystem::path(CTVSIM_SOURCE_DIR) / "campaigns" / "demo.json";

const std::filesystem::path kSphere = std::filesystem::path(CTVSIM_VALIDATION_DIR) / "wamit" / "Sphere" / "sphere";

// Writes into DIR a small campaign NAME on the WAMIT sphere of the validation data (a floating
// hemisphere pushed onto the demo's landing: fast, and its database exists in CI), with SEA_STATES
// sea states (Hs 1.0, 1.25, ... m) at heading 180 deg (the database's only direction), RUNS runs
// per case of 40 s, keeping each case's worst time series; returns the campaign path.
std::filesystem::path sphere_campaign(const std::filesystem::path& dir, int sea_states, int runs,
                                      const std::string& name = "sphere") {
  const nlohmann::json vessel = {
      {"schema", "ctvsim.vessel/1"},
      {"name", "sphere-ctv"},
      {"hydro", {{"database", kSphere.string()}, {"body", 1}, {"infinite_frequency", "file"}}},
      {"mass_t", 261.364 * 1.025},
      {"centre_of_gravity_m", {0.0, 0.0, -1.0}},
      {"radii_of_gyration_m", {3.0, 3.0, 3.0}},
      {"free_dofs", {"surge", "heave", "roll", "pitch"}},
      {"damping", {{"quadratic", {{"roll", 1.5e6}}}}},
      {"propulsion", {{"bollard_pull_t", 5.0}, {"propellers_m", {{-4.0, 1.0, -1.0}, {-4.0, -1.0, -1.0}}}}},
      {"fender", {{"position_m", {5.3, 0.0, 0.5}}, {"width_m", 1.6}, {"radius_m", 0.3}}}};
  std::ofstream(dir / (name + "-vessel.json")) << vessel.dump(2);
  nlohmann::json seas = nlohmann::json::array();
  for (int s = 0; s < sea_states; ++s) {
    seas.push_back({{"hs_m", 1.0 + 0.25 * s}, {"tp_s", 9.0}, {"gamma", 3.3}});
  }
  const nlohmann::json campaign = {
      {"schema", "ctvsim.campaign/1"},
      {"name", name},
      {"seed", 7},
      {"site", {{"water_depth_m", 50.0}, {"water_density_kg_m3", 1025.0}, {"gravity_m_s2", 9.81}}},
      {"vessel", name + "-vessel.json"},
      {"landing", (std::filesystem::path(CTVSIM_SOURCE_DIR) / "campaigns" / "landings" / "monopile6.json").string()},
      {"sea_states", seas},
      {"headings_deg", {180}},
      {"runs_per_case", runs},
      {"simulation", {{"duration_s", 40}, {"ramp_s", 10}, {"dt_s", 0.01}}},
      {"waves", {{"directions", 1}}},
      {"output", {{"database", name + ".sqlite"}, {"time_series", "worst"}, {"time_series_dt_s", 0.5}}}};
  const auto path = dir / (name + ".json");
  std::ofstream(path) << campaign.dump(2);
  return path;
}

// Writes a short version of the demo campaign (2 headings, RUNS runs, 60 s) into DIR; the files it
// references stay where the demo keeps them (absolute paths).
std::filesystem::path short_demo(const std::filesystem::path& dir, int runs) {
  nlohmann::json campaign = nlohmann::json::parse(std::ifstream(kDemo));
  const auto absolute = [](const nlohmann::json& value) {
    return value.is_string() ? nlohmann::json((kDemo.parent_path() / value.get<std::string>()).lexically_normal().string())
                             : value;
  };
  campaign["name"] = "demo-short";
  campaign["vessel"] = absolute(campaign["vessel"]);
  campaign["landing"] = absolute(campaign["landing"]);
  campaign["headings_deg"] = {0, 90};
  campaign["runs_per_case"] = runs;
  campaign["simulation"]["duration_s"] = 60;
  campaign["simulation"]["ramp_s"] = 10;
  campaign["output"] = {{"database", "demo-short.sqlite"}, {"time_series", "worst"}, {"time_series_dt_s", 0.5}};
  campaign.erase("early_stop");
  const auto path = dir / "demo-short.json";
  std::ofstream(path) << campaign.dump(2);
  return path;
}

// Starts ctvsim with ARGS and the extra environment EXTRA_ENV (Slurm and Kubernetes variables removed),
// its stdout discarded (the databases are checked; messages stay on stderr).
pid_t spawn_ctvsim(const std::vector<std::string>& args, const std::vector<std::string>& extra_env = {}) {
  return spawn_process(CTVSIM_CLI, args, extra_env, "/dev/null");
}

// Runs ctvsim with ARGS to completion and returns its exit code.
int ctvsim(const std::vector<std::string>& args, const std::vector<std::string>& extra_env = {}) {
  return wait_exit(spawn_ctvsim(args, extra_env));
}

// Rewrites the campaign file CAMPAIGN with EDIT applied to its JSON.
template <class Edit>
void edit_campaign(const std::filesystem::path& campaign, Edit edit) {
  nlohmann::json j = nlohmann::json::parse(std::ifstream(campaign));
  edit(j);
  std::ofstream(campaign) << j.dump(2);
}

// The whole content of FILE.
std::string read_text(const std::filesystem::path& file) {
  std::ifstream in(file);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

// Returns whether the run finished: 0 (all ok) or 1 (some runs failed, recorded).
bool finished(int code) { return code == 0 || code == 1; }

// Returns whether the demo campaign and everything it references (hydrodynamic databases) is there.
bool demo_ready() {
  static const bool ready = std::filesystem::exists(kDemo) && ctvsim({"validate", kDemo.string()}) == 0;
  return ready;
}

// Returns whether the WAMIT sphere of the validation data is there.
bool sphere_ready() { return std::filesystem::exists(kSphere.string() + ".1"); }

}  // namespace

TEST_CASE("ctvsim run: 1 and 2 threads give bit-identical rows; kill -9 then rerun equals them") {
  REQUIRE_MESSAGE(sphere_ready(), "missing: the WAMIT reference runs (tests/data/wamit)");
  const auto dir = fresh_directory("cli-run");
  const auto campaign = sphere_campaign(dir, 2, 10);
  const auto one = dir / "one.sqlite";
  const auto two = dir / "two.sqlite";
  REQUIRE(finished(ctvsim({"run", campaign.string(), "--db", one.string(), "--threads", "1", "--quiet"})));
  REQUIRE(finished(ctvsim({"run", campaign.string(), "--db", two.string(), "--threads", "2", "--quiet"})));
  CHECK(store::read_runs(one).size() == 20);
  CHECK(dump_campaign_rows(one) == dump_campaign_rows(two));
  // A rerun finds everything stored and runs nothing.
  const auto before = dump_campaign_rows(one);
  CHECK(finished(ctvsim({"run", campaign.string(), "--db", one.string(), "--quiet"})));
  CHECK(dump_campaign_rows(one) == before);

  const auto killed = dir / "killed.sqlite";
  const pid_t pid = spawn_ctvsim({"run", campaign.string(), "--db", killed.string(), "--threads", "2", "--quiet"});
  wait_for_committed_runs(killed, 3, 120);
  kill(pid, SIGKILL);
  CHECK(wait_exit(pid) == 128 + SIGKILL);
  const auto partial = committed_runs(killed);
  CAPTURE(partial);
  CHECK(partial >= 3);
  CHECK(partial < 20);
  CHECK(finished(ctvsim({"run", campaign.string(), "--db", killed.string(), "--quiet"})));
  CHECK(dump_campaign_rows(killed) == dump_campaign_rows(one));
}

// Returns the peak resident memory (VmHWM) of the live process PID, in MB.
double peak_memory_mb(pid_t pid) {
  std::ifstream status("/proc/" + std::to_string(pid) + "/status");
  std::string line;
  while (std::getline(status, line)) {
    if (line.rfind("VmHWM:", 0) == 0) {
      return std::stod(line.substr(6)) / 1024.0;  // kB
    }
  }
  return -1.0;
}

TEST_CASE("ctvsim run of 3.6e9 jobs: the first row comes after one case's Model, memory does not grow with the jobs") {
  REQUIRE_MESSAGE(sphere_ready(), "missing: the WAMIT reference runs (tests/data/wamit)");
  // 3,600 sea states x 1 heading x 1,000,000 runs. Building every case's Model up front, or one bit
  // per job in the resume check (450 MB), would show here; one Model of the sphere is about 20 MB.
  const auto dir = fresh_directory("cli-huge");
  const auto campaign = sphere_campaign(dir, 1, 1'000'000, "huge");
  edit_campaign(campaign, [](nlohmann::json& j) {
    nlohmann::json seas = nlohmann::json::array();
    for (int s = 0; s < 3600; ++s) {
      seas.push_back({{"hs_m", 1.0 + 2.5e-4 * s}, {"tp_s", 9.0}, {"gamma", 3.3}});
    }
    j["sea_states"] = seas;
  });
  REQUIRE(ctvsim({"validate", campaign.string()}) == 0);
  const auto db = dir / "huge.sqlite";
  for (int session = 0; session < 2; ++session) {
    CAPTURE(session);
    const pid_t pid = spawn_ctvsim({"run", campaign.string(), "--db", db.string(), "--threads", "1", "--quiet"});
    wait_for_committed_runs(db, 2 * (session + 1), 120);
    const double peak_mb = peak_memory_mb(pid);
    kill(pid, SIGTERM);
    CHECK(wait_exit(pid) == 130);
    CAPTURE(peak_mb);
    CHECK(peak_mb > 0.0);
    CHECK(peak_mb < 150.0);
  }
}

TEST_CASE("ctvsim run in three shards (--shard, Slurm, Kubernetes) + ctvsim merge equals one node") {
  REQUIRE_MESSAGE(sphere_ready(), "missing: the WAMIT reference runs (tests/data/wamit)");
  const auto dir = fresh_directory("cli-shards");
  const auto campaign = sphere_campaign(dir, 2, 3);
  const auto single = dir / "single.sqlite";
  REQUIRE(finished(ctvsim({"run", campaign.string(), "--db", single.string(), "--quiet"})));
  for (const std::string how : {"flag", "slurm", "k8s"}) {
    CAPTURE(how);
    std::vector<std::string> merge_args{"merge", (dir / (how + "-merged.sqlite")).string()};
    for (int i = 0; i < 3; ++i) {
      const auto db = (dir / (how + std::to_string(i) + ".sqlite")).string();
      merge_args.push_back(db);
      int code = -1;
      if (how == "flag") {
        code = ctvsim({"run", campaign.string(), "--db", db, "--shard", std::to_string(i) + "/3", "--quiet"});
      } else if (how == "slurm") {
        code = ctvsim({"run", campaign.string(), "--db", db, "--quiet"},
                      {"SLURM_ARRAY_TASK_ID=" + std::to_string(5 + i), "SLURM_ARRAY_TASK_MIN=5",
                       "SLURM_ARRAY_TASK_MAX=7", "SLURM_ARRAY_TASK_STEP=1", "SLURM_ARRAY_TASK_COUNT=3"});
      } else {
        code = ctvsim({"run", campaign.string(), "--db", db, "--shard-count", "3", "--quiet"},
                      {"JOB_COMPLETION_INDEX=" + std::to_string(i)});
      }
      CHECK(finished(code));
      CHECK(store::read_runs(db).size() == 2);
      CHECK(store::read_series_keys(db).size() <= 2);
      // A shard's database holds the cases of its slice only: jobs 0-1 (case 0), 2-3 (cases 0, 1), 4-5 (case 1).
      CHECK(store::read_campaign(db).cases.size() == (i == 1 ? 2U : 1U));
    }
    CHECK(ctvsim(merge_args) == 0);
    CHECK(dump_campaign_rows(dir / (how + "-merged.sqlite")) == dump_campaign_rows(single));
    CHECK(ctvsim(merge_args) == 0);  // idempotent
    CHECK(dump_campaign_rows(dir / (how + "-merged.sqlite")) == dump_campaign_rows(single));
    CHECK(store::read_campaign(dir / (how + "-merged.sqlite")).cases.size() == 2);
  }
  // The report of one shard's database lists the campaign's other cases as not run.
  const auto report = dir / "report.json";
  REQUIRE(wait_exit(spawn_process(CTVSIM_CLI, {"report", (dir / "flag0.sqlite").string(), "--format", "json"}, {},
                                  report.string(), "/dev/null")) == 0);
  const nlohmann::json j = nlohmann::json::parse(read_text(report));
  REQUIRE(j["cases"].size() == 2);
  CHECK_FALSE(j["cases"][0].value("not_run", false));
  CHECK(j["cases"][1].value("not_run", false));
  // One database reopened for another shard gains that shard's cases and runs.
  const auto both = dir / "both.sqlite";
  CHECK(finished(ctvsim({"run", campaign.string(), "--db", both.string(), "--shard", "0/3", "--quiet"})));
  CHECK(store::read_campaign(both).cases.size() == 1);
  CHECK(finished(ctvsim({"run", campaign.string(), "--db", both.string(), "--shard", "2/3", "--quiet"})));
  CHECK(store::read_campaign(both).cases.size() == 2);
  CHECK(store::read_runs(both).size() == 4);
}

TEST_CASE("ctvsim run and merge: bad inputs exit 2 and change nothing") {
  REQUIRE_MESSAGE(sphere_ready(), "missing: the WAMIT reference runs (tests/data/wamit)");
  const auto dir = fresh_directory("cli-bad");
  const auto campaign = sphere_campaign(dir, 1, 2);
  const auto other = sphere_campaign(dir, 1, 3, "other");
  const auto db = dir / "a.sqlite";
  CHECK(ctvsim({"run", campaign.string(), "--db", db.string(), "--shard", "3/3", "--quiet"}) == 2);
  CHECK(ctvsim({"run", campaign.string(), "--db", db.string(), "--quiet"}, {"JOB_COMPLETION_INDEX=1"}) == 2);
  CHECK(!std::filesystem::exists(db));

  REQUIRE(finished(ctvsim({"run", campaign.string(), "--db", db.string(), "--quiet"})));
  const auto before = file_bytes(db);
  CHECK(ctvsim({"run", other.string(), "--db", db.string(), "--quiet"}) == 2);
  CHECK(file_bytes(db) == before);

  const auto b = dir / "b.sqlite";
  REQUIRE(finished(ctvsim({"run", other.string(), "--db", b.string(), "--quiet"})));
  CHECK(ctvsim({"merge", (dir / "mixed.sqlite").string(), db.string(), b.string()}) == 2);
  CHECK(!std::filesystem::exists(dir / "mixed.sqlite"));
  CHECK(file_bytes(db) == before);

  const auto corrupt = dir / "corrupt.sqlite";
  std::ofstream(corrupt, std::ios::binary) << std::string(3000, 'z');
  const auto corrupt_before = file_bytes(corrupt);
  CHECK(ctvsim({"run", campaign.string(), "--db", corrupt.string(), "--quiet"}) == 2);
  CHECK(ctvsim({"merge", (dir / "m.sqlite").string(), corrupt.string()}) == 2);
  CHECK(file_bytes(corrupt) == corrupt_before);

  // A database whose directory cannot be created (its parent is a file).
  std::ofstream(dir / "a-file") << "not a directory";
  CHECK(ctvsim({"run", campaign.string(), "--db", (dir / "a-file" / "ctvsim.sqlite").string(), "--quiet"}) == 2);
  // --new replaces a database of another campaign.
  CHECK(finished(ctvsim({"run", other.string(), "--db", db.string(), "--new", "--quiet"})));
  CHECK(store::read_runs(db).size() == 3);
}

TEST_CASE("ctvsim run --new and merge replace only a ctvsim database; a FIFO, a device node or a link is refused") {
  REQUIRE_MESSAGE(sphere_ready(), "missing: the WAMIT reference runs (tests/data/wamit)");
  const auto dir = fresh_directory("cli-not-ours");
  const auto campaign = sphere_campaign(dir, 1, 2);
  const auto db = dir / "a.sqlite";
  REQUIRE(finished(ctvsim({"run", campaign.string(), "--db", db.string(), "--quiet"})));
  std::ofstream(dir / "notes.txt") << "three hours of notes\n";
  std::filesystem::create_directory(dir / "empty");
  REQUIRE(::mkfifo((dir / "fifo.sqlite").c_str(), 0644) == 0);
  const bool root = ::geteuid() == 0;
  if (root) {
    REQUIRE(::mknod((dir / "null.sqlite").c_str(), S_IFCHR | 0666, ::makedev(1, 3)) == 0);
  }
  std::filesystem::create_symlink(db, dir / "link.sqlite");
  const auto db_before = file_bytes(db);
  // Hostile at --db with --new: the campaign file itself, its vessel file, a text file, an empty
  // directory; at --db with and without --new and as merge's OUT: a FIFO (must not hang), a character
  // device, a link to a ctvsim database.
  const std::vector<std::filesystem::path> not_databases = {campaign, dir / "sphere-vessel.json", dir / "notes.txt",
                                                            dir / "empty"};
  for (const auto& path : not_databases) {
    CAPTURE(path);
    const auto type = std::filesystem::symlink_status(path).type();
    const auto before = std::filesystem::is_regular_file(path) ? file_bytes(path) : std::vector<char>{};
    const auto err = dir / "stderr.txt";
    CHECK(wait_exit(spawn_process(CTVSIM_CLI, {"run", campaign.string(), "--db", path.string(), "--new", "--quiet"}, {},
                                  "/dev/null", err.string())) == 2);
    CHECK(read_text(err).find(path.filename().string()) != std::string::npos);
    CHECK(std::filesystem::symlink_status(path).type() == type);
    if (type == std::filesystem::file_type::regular) {
      CHECK(file_bytes(path) == before);
    }
  }
  std::vector<std::filesystem::path> not_regular = {dir / "fifo.sqlite", dir / "link.sqlite"};
  if (root) {
    not_regular.push_back(dir / "null.sqlite");
  }
  for (const auto& path : not_regular) {
    CAPTURE(path);
    const auto type = std::filesystem::symlink_status(path).type();
    CHECK(ctvsim({"run", campaign.string(), "--db", path.string(), "--quiet"}) == 2);
    CHECK(ctvsim({"run", campaign.string(), "--db", path.string(), "--new", "--quiet"}) == 2);
    CHECK(ctvsim({"merge", path.string(), db.string()}) == 2);
    CHECK(std::filesystem::symlink_status(path).type() == type);
  }
  CHECK(file_bytes(db) == db_before);
  CHECK(std::filesystem::exists(dir / "empty"));
}

TEST_CASE("two runs on one database: the second exits 2 naming the first's PID; --new and merge change nothing") {
  REQUIRE_MESSAGE(sphere_ready(), "missing: the WAMIT reference runs (tests/data/wamit)");
  const auto dir = fresh_directory("cli-lock");
  const auto campaign = sphere_campaign(dir, 1, 4);
  const auto db = dir / "a.sqlite";
  const auto lock_file = db.string() + ".ctvsim-lock";
  const pid_t first = spawn_ctvsim({"run", campaign.string(), "--db", db.string(), "--threads", "1", "--quiet"});
  // Wait (no time limit of its own: ctest's timeout ends a hung test) until the first run holds the
  // lock, then stop it there, so that the second runs surely meet it however fast the first is.
  const std::string holder = "pid " + std::to_string(first) + " on host ";
  while (read_text(lock_file).find(holder) == std::string::npos) {
    REQUIRE(::waitpid(first, nullptr, WNOHANG) == 0);
    ::usleep(10000);
  }
  REQUIRE(::kill(first, SIGSTOP) == 0);
  const auto db_before = file_bytes(db);
  const auto err = dir / "stderr.txt";
  for (const std::vector<std::string>& args :
       {std::vector<std::string>{"run", campaign.string(), "--db", db.string(), "--quiet"},
        std::vector<std::string>{"run", campaign.string(), "--db", db.string(), "--new", "--quiet"},
        std::vector<std::string>{"merge", db.string(), (dir / "other.sqlite").string()}}) {
    CAPTURE(args[0]);
    CHECK(wait_exit(spawn_process(CTVSIM_CLI, args, {}, "/dev/null", err.string())) == 2);
    const std::string message = read_text(err);
    CAPTURE(message);
    CHECK(message.find("is in use by ctvsim run, " + holder) != std::string::npos);
    CHECK(file_bytes(db) == db_before);
  }
  REQUIRE(::kill(first, SIGCONT) == 0);
  CHECK(finished(wait_exit(first)));
  CHECK(store::read_runs(db).size() == 4);
  CHECK(!std::filesystem::exists(lock_file));
}

TEST_CASE("ctvsim run: a case whose Model cannot be built is bad input: exit 2, the case named, none of its runs stored") {
  REQUIRE_MESSAGE(sphere_ready(), "missing: the WAMIT reference runs (tests/data/wamit)");
  const auto dir = fresh_directory("cli-model");
  const auto campaign = sphere_campaign(dir, 1, 2, "bad-model");
  const auto db = dir / "bad-model.sqlite";
  const auto err = dir / "stderr.txt";
  const auto run = [&](const std::vector<std::string>& extra) {
    std::vector<std::string> args = {"run", campaign.string(), "--db", db.string(), "--quiet"};
    args.insert(args.end(), extra.begin(), extra.end());
    return wait_exit(spawn_process(CTVSIM_CLI, args, {}, "/dev/null", err.string()));
  };
  // The sphere's database has waves from 180 deg only: a case at 90 deg needs excitation the
  // database does not have, which only building its Model finds.
  SUBCASE("the first case: found before the database is opened, nothing written") {
    edit_campaign(campaign, [](nlohmann::json& j) { j["headings_deg"] = {90, 180}; });
    CHECK(ctvsim({"validate", campaign.string()}) == 0);
    CHECK(run({}) == 2);
    const std::string message = read_text(err);
    CAPTURE(message);
    CHECK(!std::filesystem::exists(db));
    CHECK(message.find("the model of case 0 (sea state 0: Hs 1 m, Tp 9 s; heading 90 deg) cannot be built") !=
          std::string::npos);
    CHECK(message.find("nothing was run and no database was written") != std::string::npos);
    // A database of the same campaign that already exists is not touched either, even with --new.
    edit_campaign(campaign, [](nlohmann::json& j) { j["headings_deg"] = {180}; });
    REQUIRE(finished(ctvsim({"run", campaign.string(), "--db", db.string(), "--quiet"})));
    const auto before = file_bytes(db);
    edit_campaign(campaign, [](nlohmann::json& j) { j["headings_deg"] = {90, 180}; });
    CHECK(run({"--new"}) == 2);
    CHECK(file_bytes(db) == before);
  }
  SUBCASE("a later case: built when its jobs come up; its jobs are neither run nor stored, the others are") {
    edit_campaign(campaign, [](nlohmann::json& j) { j["headings_deg"] = {180, 90}; });
    for (int attempt = 0; attempt < 2; ++attempt) {
      CAPTURE(attempt);
      CHECK(run({}) == 2);
      const std::string message = read_text(err);
      CAPTURE(message);
      CHECK(message.find("2 jobs were not run because their input is bad") != std::string::npos);
      CHECK(message.find("the model of case 1 (sea state 0: Hs 1 m, Tp 9 s; heading 90 deg) cannot be built") !=
            std::string::npos);
      CHECK(message.find("heading 180") == std::string::npos);
      const auto runs = store::read_runs(db);
      CHECK(runs.size() == 2);
      for (const auto& r : runs) {
        CHECK(r.key.heading_index == 0);
        CHECK(r.status == engine::RunStatus::ok);
      }
    }
  }
}

TEST_CASE("ctvsim run: hostile flags and cluster variables exit 2 naming the flag or variable; 64-bit shards") {
  REQUIRE_MESSAGE(sphere_ready(), "missing: the WAMIT reference runs (tests/data/wamit)");
  const auto dir = fresh_directory("cli-flags");
  const auto campaign = sphere_campaign(dir, 1, 2);
  const auto db = dir / "a.sqlite";
  const auto err = dir / "stderr.txt";
  // Runs `ctvsim run CAMPAIGN ARGS --quiet` with EXTRA_ENV; returns the exit code, stderr in ERR.
  const auto run = [&](std::vector<std::string> args, const std::vector<std::string>& extra_env = {}) {
    args.insert(args.begin(), {"run", campaign.string()});
    args.emplace_back("--quiet");
    return wait_exit(spawn_process(CTVSIM_CLI, args, extra_env, "/dev/null", err.string()));
  };
  struct Hostile {
    std::vector<std::string> args;
    std::vector<std::string> env;
    std::string named;  // what the message must name
  };
  const std::vector<Hostile> hostile = {
      {{"--db", db.string(), "--threads", "100000"}, {}, "--threads is 100000; allowed: 0 (every core) to"},
      {{"--db", db.string(), "--threads", "-1"}, {}, "--threads is -1"},
      {{"--db", ""}, {}, "--db is empty"},
      {{"--db", db.string()}, {"SLURM_ARRAY_TASK_ID=1"}, "SLURM_ARRAY_TASK_COUNT, SLURM_ARRAY_TASK_MIN"},
      {{"--db", db.string()}, {"SLURM_ARRAY_TASK_COUNT=3"}, "SLURM_ARRAY_TASK_ID, SLURM_ARRAY_TASK_MIN"},
      {{"--db", db.string()},
       {"SLURM_ARRAY_TASK_ID=1", "SLURM_ARRAY_TASK_COUNT=3", "SLURM_ARRAY_TASK_MIN=0", "SLURM_ARRAY_TASK_MAX=2"},
       "SLURM_ARRAY_TASK_STEP is not set"},
      {{"--db", db.string(), "--shard", "0/18446744073709551616"}, {}, "beyond the largest value allowed"},
      {{"--db", db.string(), "--shard-count", "99999999999999999999"}, {"JOB_COMPLETION_INDEX=0"}, "--shard-count"},
      {{"--db", db.string(), "--shard-count", "-2"}, {"JOB_COMPLETION_INDEX=0"}, "--shard-count is '-2'"},
  };
  for (const Hostile& h : hostile) {
    CAPTURE(h.named);
    CHECK(run(h.args, h.env) == 2);
    const std::string message = read_text(err);
    CAPTURE(message);
    CHECK(message.find(h.named) != std::string::npos);
    CHECK(!std::filesystem::exists(db));
    CHECK(!std::filesystem::exists(dir / "sphere.sqlite"));  // the campaign's own database
  }
  // Shard counts beyond 32 bits are neither truncated nor negative: 2 jobs in 2^32 + 1 shards
  // leave shard 0 empty, and shard 2^31 of 2^31 + 1 holds the second job.
  CHECK(run({"--db", db.string(), "--shard", "0/4294967297"}) == 0);
  CHECK(read_text(err).find("shard 0/4294967297: 0 jobs") != std::string::npos);
  CHECK(store::read_runs(db).empty());
  const auto wide = dir / "wide.sqlite";
  CHECK(run({"--db", wide.string(), "--shard", "2147483648/2147483649"}) == 0);
  CHECK(read_text(err).find("shard 2147483648/2147483649: 1 jobs") != std::string::npos);
  const auto runs = store::read_runs(wide);
  REQUIRE(runs.size() == 1);
  CHECK(runs[0].key.run_seed == 1);
}

TEST_CASE("ctvsim run with early_stop: each case stops at the first seed-ordered prefix meeting every target") {
  REQUIRE_MESSAGE(sphere_ready(), "missing: the WAMIT reference runs (tests/data/wamit)");
  const auto dir = fresh_directory("cli-early-stop");
  const auto campaign = sphere_campaign(dir, 2, 30, "early");
  EarlyStopSpec spec;
  spec.min_runs = 4;
  spec.friction_half_width = 0.3;
  spec.roll_rms_half_width_deg = 1.0;
  spec.lateral_half_width = 1.0;
  edit_campaign(campaign, [&spec](nlohmann::json& j) {
    j["early_stop"] = {{"min_runs", spec.min_runs}, {"friction_half_width", spec.friction_half_width},
                       {"roll_rms_half_width_deg", spec.roll_rms_half_width_deg},
                       {"lateral_half_width", spec.lateral_half_width}};
  });
  const auto one = dir / "one.sqlite";
  const auto two = dir / "two.sqlite";
  REQUIRE(finished(ctvsim({"run", campaign.string(), "--db", one.string(), "--threads", "1", "--quiet"})));
  REQUIRE(finished(ctvsim({"run", campaign.string(), "--db", two.string(), "--threads", "2", "--quiet"})));
  CHECK(dump_campaign_rows(one) == dump_campaign_rows(two));
  std::map<int, std::vector<store::StoredRun>> by_case;
  for (const auto& r : store::read_runs(one)) {
    by_case[r.case_id].push_back(r);
  }
  REQUIRE(by_case.size() == 2);
  for (auto& [case_id, runs] : by_case) {
    CAPTURE(case_id);
    std::sort(runs.begin(), runs.end(), [](const auto& a, const auto& b) { return a.key.run_seed < b.key.run_seed; });
    // The kept seeds are 0..n-1, and n is the first prefix whose ok runs number at least min_runs and
    // give every 95% half-width within its target, recomputed here from the stored rows (two-pass).
    std::vector<double> friction, roll, lateral;
    std::size_t first_satisfied = 0;
    for (std::size_t i = 0; i < runs.size(); ++i) {
      CHECK(runs[i].key.run_seed == i);
      if (runs[i].status == engine::RunStatus::ok) {
        friction.push_back(runs[i].criteria.friction);
        roll.push_back(runs[i].criteria.roll_rms_deg);
        lateral.push_back(runs[i].criteria.lateral);
      }
      const auto half_width = [](const std::vector<double>& v) {
        const double n = static_cast<double>(v.size());
        double mean = 0.0;
        for (const double x : v) mean += x / n;
        double squares = 0.0;
        for (const double x : v) squares += (x - mean) * (x - mean);
        return student_t_quantile(0.975, n - 1.0) * std::sqrt(squares / (n - 1.0) / n);
      };
      if (first_satisfied == 0 && static_cast<int>(friction.size()) >= spec.min_runs &&
          half_width(friction) <= spec.friction_half_width && half_width(roll) <= spec.roll_rms_half_width_deg &&
          half_width(lateral) <= spec.lateral_half_width) {
        first_satisfied = i + 1;
      }
    }
    CHECK(runs.size() < 30);
    CHECK(first_satisfied == runs.size());
  }
  // The two cases stop at different run counts (the targets are met at different prefixes).
  CHECK(by_case[0].size() != by_case[1].size());
  // The report says how many runs each case used.
  const auto report = dir / "report.json";
  REQUIRE(wait_exit(spawn_process(CTVSIM_CLI, {"report", one.string(), "--format", "json"}, {}, report.string())) == 0);
  const nlohmann::json j = nlohmann::json::parse(std::ifstream(report));
  REQUIRE(j["cases"].size() == 2);
  CHECK(j["cases"][0]["runs"] == by_case[0].size());
  CHECK(j["cases"][1]["runs"] == by_case[1].size());
  // A rerun finds every case stopped and runs nothing; shards refuse early stop.
  const auto before = dump_campaign_rows(one);
  CHECK(finished(ctvsim({"run", campaign.string(), "--db", one.string(), "--quiet"})));
  CHECK(dump_campaign_rows(one) == before);
  CHECK(ctvsim({"run", campaign.string(), "--db", (dir / "shard.sqlite").string(), "--shard", "0/2", "--quiet"}) == 2);
  CHECK(!std::filesystem::exists(dir / "shard.sqlite"));
}

}  // namespace ctvsim::scheduler

namespace ctvsim::scheduler {

TEST_CASE("the demo campaign (shortened) with 1 and 2 threads gives bit-identical rows") {
  REQUIRE_MESSAGE(demo_ready(), "missing: campaigns/demo.json and its hydrodynamic databases (campaigns/hydro)");
  const auto dir = fresh_directory("cli-demo");
  const auto campaign = short_demo(dir, 3);
  REQUIRE(finished(ctvsim({"run", campaign.string(), "--db", (dir / "one.sqlite").string(), "--threads", "1", "--quiet"})));
  REQUIRE(finished(ctvsim({"run", campaign.string(), "--db", (dir / "two.sqlite").string(), "--threads", "2", "--quiet"})));
  CHECK(store::read_runs(dir / "one.sqlite").size() == 6);
  CHECK(dump_campaign_rows(dir / "one.sqlite") == dump_campaign_rows(dir / "two.sqlite"));
}

}  // namespace ctvsim::scheduler
