// Tests of tools/cli/command_hydro.cpp's `ctvsim hydro rao` through the built ctvsim executable on
// the committed paper database (campaigns/hydro/ctv25_alone): several --heading values give, at
// each heading, exactly what the single-heading call gives (CSV and JSON); --plot-dof draws one DOF;
// bad headings and DOFs exit 2 with a message naming the option.
#include <sys/wait.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>
#include <vector>

#include <doctest/doctest.h>
#include <nlohmann/json.hpp>

namespace {

namespace fs = std::filesystem;

// The ctvsim executable of this build.
fs::path ctvsim_binary() { return fs::path(CTVSIM_BINARY_DIR) / "bin" / "ctvsim"; }

// A fresh empty directory under the system temporary directory.
fs::path make_temp_dir() {
  std::string pattern = (fs::temp_directory_path() / "ctvsim-hydro-XXXXXX").string();
  REQUIRE(mkdtemp(pattern.data()) != nullptr);
  return pattern;
}

// The whole content of FILE.
std::string read_text(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

// The lines of TEXT.
std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

// What one ctvsim invocation returned.
struct Outcome {
  int exit_code = -1;
  std::string out;
  std::string err;
};

// Runs `ctvsim hydro rao DATABASE <the paper CTV's mass, restoring and free DOFs> ARGS` in DIR.
Outcome run_rao(const std::string& args, const fs::path& dir) {
  REQUIRE_MESSAGE(fs::exists(ctvsim_binary()), "ctvsim is not built: " << ctvsim_binary());
  const fs::path database = fs::path(CTVSIM_SOURCE_DIR) / "campaigns" / "hydro" / "ctv25_alone";
  const std::string command = "cd '" + dir.string() + "' && '" + ctvsim_binary().string() + "' hydro rao '" +
                              database.string() +
                              "' --mass-kg 100000 --cog-m -1.1,0,1.0 --gyration-m 3.15,6.25,6.25 --free-dofs 1,3,4,5"
                              " --k33 940e3 --k44 10.5e6 --k55 32.5e6 --k35 700e3 " +
                              args + " > stdout.txt 2> stderr.txt";
  const int status = std::system(command.c_str());
  Outcome o;
  o.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  o.out = read_text(dir / "stdout.txt");
  o.err = read_text(dir / "stderr.txt");
  return o;
}

// Runs `ctvsim hydro rao DATABASE ARGS` in DIR (the vessel given by ARGS).
Outcome run_rao_with(const std::string& args, const fs::path& dir) {
  REQUIRE_MESSAGE(fs::exists(ctvsim_binary()), "ctvsim is not built: " << ctvsim_binary());
  const fs::path database = fs::path(CTVSIM_SOURCE_DIR) / "campaigns" / "hydro" / "ctv25_alone";
  const std::string command = "cd '" + dir.string() + "' && '" + ctvsim_binary().string() + "' hydro rao '" +
                              database.string() + "' " + args + " > stdout.txt 2> stderr.txt";
  const int status = std::system(command.c_str());
  Outcome o;
  o.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  o.out = read_text(dir / "stdout.txt");
  o.err = read_text(dir / "stderr.txt");
  return o;
}

// "--vessel <the shipped paper CTV's file> --free-dofs 1,3,4,5 " followed by ARGS.
std::string with_paper_vessel(const std::string& args) {
  std::string out("--vessel '");
  out.append((fs::path(CTVSIM_SOURCE_DIR) / "campaigns" / "vessels" / "ctv25.json").string());
  out.append("' --free-dofs 1,3,4,5 ");
  out.append(args);
  return out;
}

// The image height of PNG: bytes 20-23 (IHDR), big-endian.
std::uint32_t png_height(const std::string& png) {
  REQUIRE(png.size() > 24);
  std::uint32_t h = 0;
  for (int i = 20; i < 24; ++i) h = (h << 8U) | static_cast<unsigned char>(png[static_cast<std::size_t>(i)]);
  return h;
}

}  // namespace

TEST_CASE("ctvsim hydro rao with several headings: each heading's rows equal the single-heading call's") {
  const fs::path dir = make_temp_dir();
  const Outcome one = run_rao("--heading 90 --format csv", dir);
  REQUIRE_MESSAGE(one.exit_code == 0, one.err);
  const Outcome three = run_rao("--heading 0 --heading 90,180 --format csv", dir);
  REQUIRE_MESSAGE(three.exit_code == 0, three.err);
  CHECK(three.err == one.err);  // the natural frequencies do not depend on the heading

  const std::vector<std::string> single = lines_of(one.out), several = lines_of(three.out);
  REQUIRE(single.size() > 30);  // header + the database's 44 frequencies
  CHECK(single.front().rfind("omega_rad_s,period_s,surge_amp_m_per_m", 0) == 0);
  CHECK(several.front() == "heading_deg," + single.front());
  REQUIRE(several.size() == 1 + 3 * (single.size() - 1));
  // The headings one after the other: 0, then 90 (equal to the single call, digit for digit), then 180.
  const std::size_t n = single.size() - 1;
  for (std::size_t k = 0; k < n; ++k) {
    CAPTURE(k);
    CHECK(several[1 + k].rfind("0,", 0) == 0);
    CHECK(several[1 + n + k] == "90," + single[1 + k]);
    CHECK(several[1 + 2 * n + k].rfind("180,", 0) == 0);
  }

  const Outcome one_json = run_rao("--heading 90 --format json", dir);
  REQUIRE_MESSAGE(one_json.exit_code == 0, one_json.err);
  const Outcome three_json = run_rao("--heading 0,90,180 --format json --plot rao_heave --plot-dof heave", dir);
  REQUIRE_MESSAGE(three_json.exit_code == 0, three_json.err);
  const auto j1 = nlohmann::json::parse(one_json.out), j3 = nlohmann::json::parse(three_json.out);
  CHECK(j1["heading_deg"] == 90.0);
  CHECK(!j3.contains("rao"));
  REQUIRE(j3["headings"].size() == 3);
  CHECK(j3["headings"][0]["heading_deg"] == 0.0);
  CHECK(j3["headings"][1]["heading_deg"] == 90.0);
  CHECK(j3["headings"][1]["beta_deg"] == j1["beta_deg"]);
  CHECK(j3["headings"][1]["rao"] == j1["rao"]);
  CHECK(j3["headings"][2]["heading_deg"] == 180.0);
  CHECK(j3["headings"][0]["rao"] != j3["headings"][1]["rao"]);
  CHECK(j3["natural_frequency"] == j1["natural_frequency"]);
  CHECK(j3["omega_rad_s"] == j1["omega_rad_s"]);

  // --plot-dof: the amplitude and phase of one DOF (two panels), lower than the four rows of all free DOFs.
  const Outcome grid = run_rao("--heading 0,90,180 --format csv --plot grid.svg", dir);
  REQUIRE_MESSAGE(grid.exit_code == 0, grid.err);
  const std::string heave_png = read_text(dir / "rao_heave.png");
  CHECK(heave_png.rfind("\x89PNG\r\n\x1a\n", 0) == 0);
  CHECK(read_text(dir / "rao_heave.svg").find("<svg") != std::string::npos);
  CHECK(png_height(heave_png) < png_height(read_text(dir / "grid.png")));
  fs::remove_all(dir);
}

TEST_CASE("ctvsim hydro rao: a bad heading or plotted DOF exits 2 naming the option") {
  const fs::path dir = make_temp_dir();
  const Outcome junk = run_rao("--heading 0,abc --format csv", dir);
  CHECK(junk.exit_code == 2);
  CHECK(junk.err.find("--heading") != std::string::npos);
  const Outcome twice = run_rao("--heading 0 --heading 360 --format csv", dir);
  CHECK(twice.exit_code == 2);
  CHECK(twice.err.find("--heading 0 deg given twice") != std::string::npos);
  CHECK(twice.out.empty());
  const Outcome nan = run_rao("--heading nan --format json", dir);
  CHECK(nan.exit_code == 2);
  CHECK(nan.err.find("--heading nan: wave heading_deg must be finite") != std::string::npos);
  const Outcome locked = run_rao("--heading 0 --format csv --plot sway --plot-dof sway", dir);
  CHECK(locked.exit_code == 2);
  CHECK(locked.err.find("--plot-dof sway is not among the free DOFs") != std::string::npos);
  CHECK(!fs::exists(dir / "sway.png"));
  const Outcome no_plot = run_rao("--heading 0 --format csv --plot-dof heave", dir);
  CHECK(no_plot.exit_code == 2);
  CHECK(no_plot.err.find("--plot") != std::string::npos);
  const Outcome lock = run_rao("--heading 90 --format json --lock-at keel", dir);
  CHECK(lock.exit_code == 2);
  CHECK(lock.err.find("--lock-at") != std::string::npos);
  CHECK(lock.out.empty());
  fs::remove_all(dir);
}

TEST_CASE("ctvsim hydro rao locks at G by default and says where: the roll root moves from 2.15 (O) to 2.01 rad/s (G)") {
  const fs::path dir = make_temp_dir();
  const Outcome at_g = run_rao("--heading 90 --format json", dir);
  const Outcome at_o = run_rao("--heading 90 --format json --lock-at origin", dir);
  REQUIRE(at_g.exit_code == 0);
  REQUIRE(at_o.exit_code == 0);
  const nlohmann::json g = nlohmann::json::parse(at_g.out), o = nlohmann::json::parse(at_o.out);
  CHECK(g["lock_point_m"] == nlohmann::json::array({-1.1, 0.0, 1.0}));
  CHECK(o["lock_point_m"] == nlohmann::json::array({0.0, 0.0, 0.0}));
  CHECK(g["natural_frequency"]["roll"]["omega_rad_s"].get<double>() == doctest::Approx(2.01).epsilon(0.01));
  CHECK(o["natural_frequency"]["roll"]["omega_rad_s"].get<double>() == doctest::Approx(2.15).epsilon(0.01));
  fs::remove_all(dir);
}

TEST_CASE("ctvsim hydro rao --vessel reads the mass, restoring and linearised roll damping from the vessel file") {
  const fs::path dir = make_temp_dir();
  // The flags of run_rao are the paper CTV's file values; the file adds its quadratic roll damping 1.5e6.
  const Outcome flags = run_rao("--heading 90 --format json", dir);
  const Outcome file = run_rao_with(with_paper_vessel("--heading 90 --format json"), dir);
  const Outcome wide = run_rao_with(with_paper_vessel("--heading 90 --format json --roll-amplitude-deg 6"), dir);
  REQUIRE(flags.exit_code == 0);
  REQUIRE_MESSAGE(file.exit_code == 0, file.err);
  REQUIRE(wide.exit_code == 0);
  const nlohmann::json f = nlohmann::json::parse(flags.out), v = nlohmann::json::parse(file.out),
                       w = nlohmann::json::parse(wide.out);
  CHECK(v["lock_point_m"] == f["lock_point_m"]);
  for (const char* dof : {"surge", "heave", "roll", "pitch"}) {
    CAPTURE(std::string(dof));
    const nlohmann::json& from_file = v["natural_frequency"][dof];
    const nlohmann::json& from_flags = f["natural_frequency"][dof];
    REQUIRE(from_file.is_null() == from_flags.is_null());
    if (!from_flags.is_null()) {
      CHECK(from_file["omega_rad_s"].get<double>() == doctest::Approx(from_flags["omega_rad_s"].get<double>()).epsilon(1e-12));
    }
  }
  CHECK_FALSE(v["natural_frequency"]["roll"].is_null());
  // b_eq = 8 / (3 pi) omega_n X b2 at the roll natural frequency and X = 3 deg.
  const nlohmann::json& roll = v["vessel"]["roll_damping"];
  const double omega = v["natural_frequency"]["roll"]["omega_rad_s"].get<double>();
  const double expected = 8.0 / (3.0 * M_PI) * omega * (3.0 * M_PI / 180.0) * 1.5e6;
  CHECK(roll["quadratic_N_m_s2_rad2"] == 1.5e6);
  CHECK(roll["linearised_at_omega_rad_s"].get<double>() == doctest::Approx(omega).epsilon(1e-12));
  CHECK(roll["linearised_at_amplitude_deg"] == 3.0);
  CHECK(roll["equivalent_linear_N_m_s_rad"].get<double>() == doctest::Approx(expected).epsilon(1e-12));
  CHECK(w["vessel"]["roll_damping"]["equivalent_linear_N_m_s_rad"].get<double>() == doctest::Approx(2.0 * expected).epsilon(1e-12));
  // The damping lowers the roll peak, more so at the larger amplitude; away from resonance it changes little.
  const auto peak = [](const nlohmann::json& j) {
    double top = 0.0;
    for (const auto& a : j["rao"]["roll"]["amplitude_rad_per_m"]) top = std::max(top, a.get<double>());
    return top;
  };
  CHECK(peak(v) < 0.9 * peak(f));
  CHECK(peak(w) < peak(v));
  const auto& first_f = f["rao"]["roll"]["amplitude_rad_per_m"][0];
  const auto& first_v = v["rao"]["roll"]["amplitude_rad_per_m"][0];
  CHECK(first_v.get<double>() == doctest::Approx(first_f.get<double>()).epsilon(0.05));
  fs::remove_all(dir);
}

TEST_CASE("ctvsim hydro rao: --vessel with the mass or restoring flags, or neither, exits 2 naming them") {
  const fs::path dir = make_temp_dir();
  const Outcome both = run_rao_with(with_paper_vessel("--mass-kg 100000 --k44 1e7 --format csv"), dir);
  CHECK(both.exit_code == 2);
  CHECK(both.out.empty());
  CHECK(both.err.find("--vessel and --mass-kg, --k44 both give") != std::string::npos);
  const Outcome neither = run_rao_with("--free-dofs 1,3,4,5 --format csv", dir);
  CHECK(neither.exit_code == 2);
  CHECK(neither.err.find("give --vessel FILE, or --mass-kg") != std::string::npos);
  const Outcome amplitude_alone = run_rao("--format csv --roll-amplitude-deg 5", dir);
  CHECK(amplitude_alone.exit_code != 0);
  CHECK(amplitude_alone.err.find("--vessel") != std::string::npos);
  fs::remove_all(dir);
}
