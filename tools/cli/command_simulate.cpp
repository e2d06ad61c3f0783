// `ctvsim simulate`: one run of a campaign's case: criteria as JSON on stdout, the analysed
// window's time series to a CSV file, its slip events to a figure (docs/design/INTERFACE.md,
// docs/results.md).
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <optional>
#include <stdexcept>
#include <string>
#include <system_error>
#include <vector>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "engine/model.hpp"
#include "engine/ode_runtime.hpp"
#include "engine/run.hpp"
#include "physics/hydro/dof.hpp"
#include "scheduler/unsigned_text.hpp"
#include "store/output_file.hpp"
#include "store/store_error.hpp"
#include "tools/campaign/campaign_reader.hpp"
#include "tools/cli/commands.hpp"
#include "tools/report/slip_events_plot.hpp"

namespace ctvsim::cli {

namespace {

// How the case's radiation model reproduces its database, as JSON (docs/engine.md, "Radiation").
nlohmann::ordered_json radiation_json(const engine::RadiationFidelity& f) {
  nlohmann::ordered_json j;
  j["band_rad_s"] = {f.lo_rad_s, f.hi_rad_s};
  j["added_mass_mismatch"] = f.added_mass;
  j["added_mass_mismatch_at"] = f.added_mass_pair;
  j["damping_mismatch"] = f.damping;
  j["damping_mismatch_at"] = f.damping_pair;
  j["added_mass_inf"] = f.added_mass_inf_fitted ? "fitted" : "file";
  if (f.added_mass_inf_file_minus_fit) {
    // The file's PER = 0 rows less the fitted A_inf, per DOF, as a fraction of the fitted diagonal.
    nlohmann::ordered_json relative;
    const auto& d = *f.added_mass_inf_file_minus_fit;
    const Eigen::Matrix<double, 6, 6>& fitted = *f.added_mass_inf_fitted_O;
    for (int i = 0; i < 6; ++i) relative[hydro::dof_name(i)] = fitted(i, i) != 0.0 ? d(i, i) / fitted(i, i) : 0.0;
    j["added_mass_inf_file_minus_fit"] = relative;
  }
  nlohmann::ordered_json pairs = nlohmann::ordered_json::array();
  for (const engine::RadiationPairMismatch& p : f.pairs) {
    pairs.push_back({{"pair", std::string(hydro::dof_name(p.i)) + "-" + hydro::dof_name(p.j)},
                     {"added_mass", p.added_mass},
                     {"added_mass_at_rad_s", p.added_mass_at_rad_s},
                     {"damping", p.damping},
                     {"damping_at_rad_s", p.damping_at_rad_s}});
  }
  j["pairs"] = pairs;
  return j;
}

// What the command line asked for.
struct SimulateOptions {
  std::string campaign;
  double heading_deg = 0.0;
  std::string seed;                                              // run seed, 0..2^64-1
  int sea_state = 0;
  std::string out;
  std::string plot_dir;                                          // slip-events figure to this directory
  std::optional<double> plot_from_s, plot_to_s;                  // its window (default: the analysed window)
};

// The criteria and identity of RESULT as JSON.
nlohmann::ordered_json result_json(const engine::RunResult& r) {
  nlohmann::ordered_json j;
  j["sea_state_index"] = r.key.sea_state_index;
  j["heading_deg"] = r.key.heading_deg;
  j["seed"] = r.key.run_seed;
  j["status"] = r.status == engine::RunStatus::ok ? "ok" : "failed";
  if (r.status == engine::RunStatus::failed) {
    j["failure_reason"] = r.failure_reason;
    j["failure_time_s"] = r.failure_time_s;
  }
  const engine::RunCriteria& c = r.criteria;
  j["criteria"] = {{"friction", c.friction},
                   {"friction_carbon_trust", c.friction_carbon_trust},
                   {"roll_rms_deg", c.roll_rms_deg},
                   {"lateral", c.lateral},
                   {"waves", c.waves},
                   {"slip_events", c.slip_events},
                   {"slips_over_threshold", c.slips_over_threshold},
                   {"total_slid_m", c.total_slid_m},
                   {"max_slip_m", c.max_slip_m},
                   {"max_excursion_m", c.max_excursion_m},
                   {"stick_fraction", c.stick_fraction},
                   {"contact_losses", c.contact_losses},
                   {"mean_normal_N", c.mean_normal_N},
                   {"max_normal_N", c.max_normal_N},
                   {"heave_rms_m", c.heave_rms_m},
                   {"pitch_rms_deg", c.pitch_rms_deg},
                   {"sway_reaction_rms_N", c.sway_reaction_rms_N},
                   {"yaw_reaction_rms_N_m", c.yaw_reaction_rms_N_m},
                   {"coulomb_slide_breach", c.coulomb_slide_breach},
                   {"coulomb_stick_breach", c.coulomb_stick_breach},
                   {"energy_cut_frequency", c.energy_cut_frequency},
                   {"energy_cut_direction", c.energy_cut_direction}};
  j["wall_time_s"] = r.wall_time_s;
  return j;
}

// The file name stem of the slip-events figure in the --plot directory (STEM.png and STEM.svg).
constexpr const char* kSlipEventsStem = "slip_events";

// Returns every file CAMPAIGN was read from: the campaign, vessel and landing files and the files of
// its hydrodynamic databases (every PREFIX.* file of each prefix).
std::vector<store::CommandInput> campaign_inputs(const scheduler::Campaign& campaign) {
  std::vector<store::CommandInput> inputs{{"the campaign file", campaign.source_file},
                                          {"the vessel file", campaign.vessel.source_file},
                                          {"the landing file", campaign.landing.source_file}};
  for (const std::filesystem::path& prefix : {campaign.vessel.hydro.prefix, campaign.vessel.hydro.drift_prefix}) {
    if (prefix.empty()) {
      continue;
    }
    const std::filesystem::path dir = prefix.parent_path().empty() ? "." : prefix.parent_path();
    const std::string start = prefix.filename().string() + ".";
    std::error_code ec;
    for (const auto& entry : std::filesystem::directory_iterator(dir, ec)) {
      if (entry.path().filename().string().starts_with(start)) {
        inputs.push_back({"a file of the hydrodynamic database", entry.path()});
      }
    }
  }
  return inputs;
}

// Writes SERIES as CSV to PATH. @throws std::runtime_error when the file cannot be written.
void write_series_csv(const engine::TimeSeries& s, const std::string& path) {
  std::ofstream out(path);
  if (!out) {
    throw std::runtime_error("cannot write " + path);
  }
  out << "t_s,eta_f_m,z_contact_W_m,contact_state,normal_N,friction_N,surge_m,heave_m,roll_deg,pitch_deg,"
         "F_y_hydro_N,thrust_N\n";
  for (std::size_t k = 0; k < s.t_s.size(); ++k) {
    out << fmt::format("{:.4f},{:.6g},{:.6g},{},{:.6g},{:.6g},{:.6g},{:.6g},{:.6g},{:.6g},{:.6g},{:.6g}\n", s.t_s[k],
                       s.eta_f_m[k], s.z_contact_W_m[k], s.contact_state[k], s.normal_N[k], s.friction_N[k],
                       s.surge_m[k], s.heave_m[k], s.roll_deg[k], s.pitch_deg[k], s.F_y_hydro_N[k], s.thrust_N[k]);
  }
  if (!out) {
    throw std::runtime_error("cannot write " + path);
  }
}

// Runs the job; returns the exit code.
int simulate(const SimulateOptions& options) {
  scheduler::Campaign campaign;
  try {
    campaign = campaign::load_campaign(options.campaign);
  } catch (const campaign::ValidationErrors& e) {
    std::fprintf(stderr, "ctvsim simulate: %s: %zu error(s); nothing was run\n", options.campaign.c_str(),
                 e.errors().size());
    for (const campaign::ValidationError& error : e.errors()) {
      std::fprintf(stderr, "  %s\n", campaign::format_error(error).c_str());
    }
    return kExitBadInput;
  }
  const auto n_sea_states = static_cast<int>(campaign.sea_states.size());
  if (options.sea_state < 0 || options.sea_state >= n_sea_states) {
    std::fprintf(stderr, "ctvsim simulate: --sea-state %d; allowed: 0 .. %d (%s has %d sea states)\n",
                 options.sea_state, n_sea_states - 1, options.campaign.c_str(), n_sea_states);
    return kExitBadInput;
  }
  if (!std::isfinite(options.heading_deg)) {
    std::fprintf(stderr, "ctvsim simulate: --heading must be finite\n");
    return kExitBadInput;
  }
  std::uint64_t run_seed = 0;
  try {
    run_seed = scheduler::parse_unsigned(options.seed, "--seed");
  } catch (const std::invalid_argument& e) {
    std::fprintf(stderr, "ctvsim simulate: %s; nothing was run\n", e.what());
    return kExitBadInput;
  }
  try {
    const std::vector<store::CommandInput> read = campaign_inputs(campaign);
    store::refuse_output_that_is_input(options.out, "--out", read);
    if (!options.plot_dir.empty()) {
      for (const char* extension : {".png", ".svg"}) {
        store::refuse_output_that_is_input(std::filesystem::path(options.plot_dir) / (kSlipEventsStem + std::string(extension)),
                                           "--plot", read);
      }
    }
  } catch (const store::StoreError& e) {
    std::fprintf(stderr, "ctvsim simulate: %s; nothing was run\n", e.what());
    return kExitBadInput;
  }
  engine::CaseInputs inputs;
  inputs.site = campaign.site;
  inputs.vessel = campaign.vessel;
  inputs.landing = campaign.landing;
  inputs.sea_state = campaign.sea_states[static_cast<std::size_t>(options.sea_state)];
  inputs.heading_deg = options.heading_deg;
  inputs.simulation = campaign.simulation;
  inputs.waves = campaign.waves;
  inputs.operation = campaign.operation;
  inputs.criteria = campaign.criteria;
  engine::JobKey key;
  key.campaign_seed = campaign.seed;
  key.sea_state_index = options.sea_state;
  key.heading_deg = options.heading_deg;
  key.run_seed = run_seed;
  for (std::size_t i = 0; i < campaign.headings_deg.size(); ++i) {
    if (campaign.headings_deg[i] == options.heading_deg) {
      key.heading_index = static_cast<int>(i);
    }
  }
  const engine::OdeProcess ode_process;
  const engine::OdeThread ode_thread;
  engine::Model model = [&] {
    try {
      return engine::build_model(inputs);
    } catch (const std::exception& e) {
      std::fprintf(stderr, "ctvsim simulate: %s: %s; nothing was run\n", options.campaign.c_str(), e.what());
      throw;
    }
  }();
  // The figure is drawn from every step (the criteria's own resolution), and so is the CSV beside it.
  const bool plot = !options.plot_dir.empty();
  const double window_from_s = campaign.simulation.ramp_s;
  const double window_to_s = campaign.simulation.ramp_s + campaign.simulation.duration_s;
  const double from_s = options.plot_from_s.value_or(window_from_s);
  const double to_s = options.plot_to_s.value_or(window_to_s);
  if (plot && !(std::isfinite(from_s) && std::isfinite(to_s) && from_s >= window_from_s && to_s <= window_to_s &&
                from_s < to_s)) {
    std::fprintf(stderr,
                 "ctvsim simulate: --plot-from-s %g --plot-to-s %g; allowed: %g <= from < to <= %g s (the analysed "
                 "window of %s); nothing was run\n",
                 from_s, to_s, window_from_s, window_to_s, options.campaign.c_str());
    return kExitBadInput;
  }
  const bool keep_series = !options.out.empty() || plot;
  const engine::RunResult result =
      engine::run(model, key, keep_series, plot ? campaign.simulation.dt_s : campaign.output.time_series_dt_s);
  if (!options.out.empty() && result.series) {
    write_series_csv(*result.series, options.out);
  }
  if (plot && result.series) {
    std::filesystem::create_directories(options.plot_dir);
    const report::SlipEventPlotSpec spec{
        fmt::format("heading {:g} deg, sea state {}, seed {} of {}", options.heading_deg, options.sea_state,
                    run_seed, campaign.name),
        campaign.criteria.slip_threshold_m, campaign.criteria.slip_min_stick_s,
        campaign.landing.contact.mu_static, campaign.landing.contact.mu_dynamic, from_s, to_s};
    report::write_slip_events_plot(*result.series, spec, options.plot_dir, kSlipEventsStem);
  }
  nlohmann::ordered_json out = result_json(result);
  out["radiation"] = radiation_json(model.radiation_fidelity());
  std::fputs(out.dump(2).c_str(), stdout);
  std::fputc('\n', stdout);
  if (result.status == engine::RunStatus::failed) {
    std::fprintf(stderr, "ctvsim simulate: the run failed at t = %.3f s: %s\n", result.failure_time_s,
                 result.failure_reason.c_str());
    return kExitRunsFailed;
  }
  return kExitDone;
}

}  // namespace

void add_simulate_command(CLI::App& app, int& exit_code) {
  auto* cmd = app.add_subcommand("simulate", "one run: criteria as JSON, time series to CSV");
  static SimulateOptions options;
  cmd->add_option("CAMPAIGN", options.campaign, "Campaign file (JSON)")->required();
  cmd->add_option("--heading", options.heading_deg, "Wave heading, deg (coming from, 0 = head seas)")->required();
  cmd->add_option("--seed", options.seed, "Run seed, 0..2^64-1")->required();
  cmd->add_option("--sea-state", options.sea_state, "Sea-state index (from 0)");
  cmd->add_option("--out", options.out, "Time-series CSV file");
  cmd->add_option("--plot", options.plot_dir, "Directory for the run's slip-events figure (slip_events.png, .svg)");
  cmd->add_option("--plot-from-s", options.plot_from_s, "Start of the figure's window, s (default: the analysed window's)");
  cmd->add_option("--plot-to-s", options.plot_to_s, "End of the figure's window, s (default: the analysed window's)");
  cmd->callback([&exit_code] {
    try {
      exit_code = simulate(options);
    } catch (const std::exception& e) {
      std::fprintf(stderr, "ctvsim simulate: %s\n", e.what());
      exit_code = kExitBadInput;
    }
  });
}

}  // namespace ctvsim::cli
