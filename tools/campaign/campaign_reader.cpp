// The campaign file: site, vessel, landing, sea states, headings, runs, simulation and output
// settings, cross-checked, resolved to canonical JSON and fingerprinted.
#include "tools/campaign/campaign_reader.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "physics/waves/band.hpp"
#include "physics/waves/discretisation.hpp"
#include "physics/waves/record_grid.hpp"
#include "physics/waves/sea_state.hpp"
#include "physics/waves/spectrum.hpp"
#include "tools/campaign/case_memory.hpp"
#include "tools/campaign/fingerprint.hpp"
#include "tools/campaign/json_document.hpp"
#include "tools/campaign/landing_reader.hpp"
#include "tools/campaign/object_reader.hpp"
#include "tools/campaign/sea_state_reader.hpp"
#include "tools/campaign/vessel_reader.hpp"

namespace ctvsim::campaign {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kMaxTimeStep_s = 0.1;                           // absolute bound on dt_s
constexpr double kStepsPerShortestPeriod = 10.0;                 // dt_s <= shortest wave period / 10
constexpr std::int64_t kMaxRunsPerCase = 1'000'000;

// The energy cuts the wave bands accept (physics/waves/band.hpp).
Interval energy_cut_range() { return Interval::closed(waves::kMinEnergyCut, waves::kMaxEnergyCut); }

// The directory relative paths of FILE start from (empty for a bare file name).
std::filesystem::path directory_of(const std::filesystem::path& file) { return file.parent_path(); }

// A referenced document (vessel or landing): inline object or file named by a path; reads it with READ.
// OR_ELSE completes the allowed-text of messages (other accepted values).
template <typename Spec, typename Read>
Spec read_referenced(ObjectReader& campaign, std::string_view key, std::string_view what, std::string_view or_else,
                     const FileSource& files, Read read, std::optional<FileContext>& context_out) {
  const Json* value = campaign.raw(key);
  const std::string allowed = "a " + std::string(what) + " file path (relative to " + campaign.context().file +
                              ") or an inline object" + std::string(or_else);
  if (value == nullptr) {
    campaign.error(key, "(missing)", "required: " + allowed);
    return Spec{};
  }
  if (value->is_object()) {
    ObjectReader reader(*value, campaign.path_of(key), campaign.context());
    Spec spec = read(reader, false);
    context_out = campaign.context();
    campaign.put(key, std::move(reader.resolved()));
    return spec;
  }
  if (!value->is_string() || value->get_ref<const std::string&>().empty()) {
    campaign.error(key, describe_json(*value), "must be " + allowed);
    return Spec{};
  }
  const std::filesystem::path written(value->get<std::string>());
  const FileContext& parent = campaign.context();
  const std::filesystem::path file = (written.is_absolute() ? written : parent.directory / written).lexically_normal();
  const std::optional<Json> document =
      load_json_document(files, file, parent.file, campaign.path_of(key), written.generic_string(), *parent.errors);
  if (!document) return Spec{};
  FileContext context;
  context.file = file.generic_string();
  context.directory = directory_of(file);
  context.directory_from_campaign =
      written.is_absolute() ? directory_of(file) : (parent.directory_from_campaign / written).parent_path().lexically_normal();
  context.errors = parent.errors;
  ObjectReader reader(*document, "", context);
  Spec spec = read(reader, true);
  spec.source_file = file;
  context_out = context;
  ResolvedJson resolved = ResolvedJson::object();
  resolved["source_file"] =
      written.is_absolute() ? file.generic_string()
                            : (parent.directory_from_campaign / written).lexically_normal().generic_string();
  for (auto& [k, v] : reader.resolved().items()) resolved[k] = std::move(v);
  campaign.put(key, std::move(resolved));
  return spec;
}

// Reads "site": water depth (or "infinite"), density and gravity.
engine::SiteSpec read_site(ObjectReader& campaign) {
  engine::SiteSpec site;
  SectionReader reader(campaign, "site");
  site.water_depth_m =
      reader->number_or_word("water_depth_m", site.water_depth_m, "infinite", Interval::positive(), "m");
  site.water_density_kg_m3 =
      reader->number("water_density_kg_m3", site.water_density_kg_m3, Interval::positive(), "kg/m^3");
  site.gravity_m_s2 = reader->number("gravity_m_s2", site.gravity_m_s2, Interval::positive(), "m/s^2");
  reader.close();
  return site;
}

// Reads "simulation": duration, ramp (shorter than the duration), time step, radiation method, memory.
engine::SimulationSpec read_simulation(ObjectReader& campaign) {
  engine::SimulationSpec simulation;
  SectionReader reader(campaign, "simulation");
  simulation.duration_s = reader->number("duration_s", simulation.duration_s, Interval::positive(), "s");
  simulation.ramp_s = reader->number("ramp_s", simulation.ramp_s, Interval::non_negative(), "s");
  if (simulation.ramp_s >= simulation.duration_s) {
    reader->error("ramp_s", format_number(simulation.ramp_s),
                  "must be shorter than duration_s (" + format_number(simulation.duration_s) + " s)");
  }
  simulation.dt_s = reader->number("dt_s", simulation.dt_s, Interval::open_closed(0.0, kMaxTimeStep_s), "s");
  simulation.radiation = reader->choice("radiation", "state_space", {"state_space", "convolution"}) == "convolution"
                             ? engine::RadiationMethod::convolution
                             : engine::RadiationMethod::state_space;
  simulation.memory_s = reader->number("memory_s", simulation.memory_s, Interval::positive(), "s");
  if (simulation.memory_s < 2.0 * simulation.dt_s) {
    reader->error("memory_s", format_number(simulation.memory_s),
                  "must be >= 2 dt_s (" + format_number(2.0 * simulation.dt_s) + " s): the retardation functions "
                  "need three samples");
  }
  reader.close();
  return simulation;
}

// Reads "waves": energy cut, number of directions, random amplitudes, the cap at the database.
engine::WaveDiscretisationSpec read_waves(ObjectReader& campaign) {
  engine::WaveDiscretisationSpec waves;
  SectionReader reader(campaign, "waves");
  waves.energy_cut = reader->number("energy_cut", waves.energy_cut, energy_cut_range(), "fraction of m0");
  const std::optional<std::int64_t> directions =
      reader->integer("directions", waves.directions, 1, waves::kMaxDirections);
  if (directions && !waves::is_valid_direction_count(static_cast<int>(*directions))) {
    reader->error("directions", std::to_string(*directions),
                  "must be odd (the mean direction is one of them), in [1, " + std::to_string(waves::kMaxDirections) +
                      "]");
  } else if (directions) {
    waves.directions = static_cast<int>(*directions);
  }
  waves.random_amplitudes = reader->boolean("random_amplitudes", waves.random_amplitudes);
  waves.cap_at_database = reader->boolean("cap_at_database", waves.cap_at_database);
  // In the resolved campaign only when on: campaigns without the cap keep their fingerprint, so
  // their databases resume.
  if (!waves.cap_at_database) reader->resolved().erase("cap_at_database");
  reader.close();
  return waves;
}

// Reads "operation": the thrust as a fraction of the bollard pull.
engine::OperationSpec read_operation(ObjectReader& campaign) {
  engine::OperationSpec operation;
  SectionReader reader(campaign, "operation");
  operation.thrust_fraction =
      reader->number("thrust_fraction", operation.thrust_fraction, Interval::closed(0.0, engine::kMaxThrustFraction),
                     "of bollard pull");
  reader.close();
  return operation;
}

// Reads "criteria": the slip threshold, the stop that ends a slip event and the four limits.
engine::CriteriaSpec read_criteria(ObjectReader& campaign) {
  engine::CriteriaSpec criteria;
  SectionReader reader(campaign, "criteria");
  criteria.slip_threshold_m = reader->number("slip_threshold_m", criteria.slip_threshold_m, Interval::positive(), "m");
  criteria.slip_min_stick_s =
      reader->number("slip_min_stick_s", criteria.slip_min_stick_s, Interval::closed(0.0, 10.0), "s");
  criteria.friction_limit =
      reader->number("friction_limit", criteria.friction_limit, Interval::open_closed(0.0, 1.0), "fraction of waves");
  criteria.carbon_trust_limit = reader->number("carbon_trust_limit", criteria.carbon_trust_limit,
                                               Interval::open_closed(0.0, 1.0), "fraction of waves");
  criteria.roll_rms_limit_deg =
      reader->number("roll_rms_limit_deg", criteria.roll_rms_limit_deg, Interval::positive(), "deg");
  criteria.lateral_limit =
      reader->number("lateral_limit", criteria.lateral_limit, Interval::positive(), "fraction of bollard pull");
  reader.close();
  return criteria;
}

// Reads "output": results database (default: the campaign's name with .sqlite, beside it) and time series.
scheduler::OutputSpec read_output(ObjectReader& campaign, const std::filesystem::path& campaign_path) {
  scheduler::OutputSpec output;
  SectionReader reader(campaign, "output");
  if (reader->has("database")) {
    output.database = reader->path("database", true).value_or(std::filesystem::path());
  } else {
    std::string stem = campaign_path.stem().string();
    if (stem.empty()) stem = "results";
    output.database = (reader->context().directory / (stem + ".sqlite")).lexically_normal();
    reader->put("database", stem + ".sqlite");
  }
  const std::string keep = reader->choice("time_series", "none", {"none", "worst", "all"});
  output.time_series = keep == "all"     ? scheduler::TimeSeriesKeep::all
                       : keep == "worst" ? scheduler::TimeSeriesKeep::worst
                                         : scheduler::TimeSeriesKeep::none;
  output.time_series_dt_s = reader->number("time_series_dt_s", output.time_series_dt_s, Interval::positive(), "s");
  reader.close();
  return output;
}

// Reads the optional "early_stop" (absent: every case runs runs_per_case runs; resolved as null).
std::optional<scheduler::EarlyStopSpec> read_early_stop(ObjectReader& campaign) {
  if (!campaign.has("early_stop")) {
    campaign.put("early_stop", nullptr);
    return std::nullopt;
  }
  scheduler::EarlyStopSpec stop;
  SectionReader reader(campaign, "early_stop");
  stop.min_runs = static_cast<int>(reader->integer("min_runs", stop.min_runs, 2, kMaxRunsPerCase).value_or(stop.min_runs));
  stop.friction_half_width =
      reader->number("friction_half_width", stop.friction_half_width, Interval::positive(), "fraction");
  stop.roll_rms_half_width_deg =
      reader->number("roll_rms_half_width_deg", stop.roll_rms_half_width_deg, Interval::positive(), "deg");
  stop.lateral_half_width =
      reader->number("lateral_half_width", stop.lateral_half_width, Interval::positive(), "fraction");
  reader.close();
  return stop;
}

// Whether SEA was read without error (its wave band can be computed): the reader leaves a zero
// height or period, and a gamma outside [1, 10], behind a bad value.
bool has_valid_parameters(const engine::SeaStateSpec& sea) {
  if (sea.regular) return sea.period_s > 0.0;
  return sea.hs_m > 0.0 && sea.tp_s > 0.0 && sea.gamma >= 1.0 && sea.gamma <= 10.0;
}

// The shortest wave period (s) in the band of SEA, or nullopt when its parameters are invalid.
std::optional<double> shortest_period_s(const engine::SeaStateSpec& sea, double energy_cut) {
  if (!has_valid_parameters(sea)) return std::nullopt;
  if (sea.regular) return sea.period_s;
  const waves::JonswapSpectrum spectrum(sea.hs_m, sea.tp_s, sea.gamma);
  return 2.0 * std::numbers::pi / waves::frequency_band(spectrum, energy_cut).omega_hi_rad_s;
}

// dt_s must resolve the shortest wave period of every sea state's band (kStepsPerShortestPeriod steps).
void check_time_step(ObjectReader& campaign, const scheduler::Campaign& c) {
  if (!energy_cut_range().contains(c.waves.energy_cut)) return;
  double shortest = kInf;
  std::size_t which = 0;
  for (std::size_t i = 0; i < c.sea_states.size(); ++i) {
    const std::optional<double> period = shortest_period_s(c.sea_states[i], c.waves.energy_cut);
    if (period && *period < shortest) {
      shortest = *period;
      which = i;
    }
  }
  if (!std::isfinite(shortest) || c.simulation.dt_s <= shortest / kStepsPerShortestPeriod) return;
  const std::string band = c.sea_states[which].regular ? "the regular wave period" : "the shortest period in the band (all but energy_cut/2 of m0 below its frequency)";
  campaign.error_below("simulation", "/dt_s", format_number(c.simulation.dt_s),
                       "must be <= a tenth of " + band + " of /sea_states/" + std::to_string(which) + ": " +
                           format_number(std::round(shortest * 1e4) / 1e4) + " s, so dt_s <= " +
                           format_number(std::floor(shortest / kStepsPerShortestPeriod * 1e5) / 1e5) + " s");
}

// Gigabytes for messages, two decimals: "4.21 GB".
std::string gigabytes(double bytes) { return format_number(std::round(bytes / 1e7) / 100.0) + " GB"; }

// Every case must fit in kMaxCaseMemoryBytes (case_memory.hpp): reports the largest case once, at the
// key of its largest part: /simulation/memory_s (radiation kernels), /simulation/dt_s (wave record)
// or /waves/directions (wave components).
// Four significant digits of X for messages ("6.283").
std::string four_digits(double x) {
  char text[32];
  std::snprintf(text, sizeof text, "%.4g", x);
  return text;
}

// Rounds the energy cut X up to two significant digits (the cut a message proposes is then enough).
double energy_cut_up(double x) {
  const double scale = std::pow(10.0, std::floor(std::log10(x)) - 1.0);
  return std::ceil(x / scale * (1.0 + 1e-9)) * scale;
}

// Every sea state's wave components must lie within the hydrodynamic database's frequencies (the
// engine interpolates the excitation there): reported at /sea_states/I with the energy_cut that
// fits, and for the upper edge the waves.cap_at_database alternative with the energy it leaves out.
void check_wave_band(ObjectReader& campaign, const scheduler::Campaign& c, const DatabaseExtent& database) {
  if (!(database.omega_max_rad_s > 0.0) || !energy_cut_range().contains(c.waves.energy_cut) ||
      !(c.simulation.dt_s > 0.0) || !(c.simulation.duration_s > 0.0) || !(c.simulation.ramp_s >= 0.0)) {
    return;
  }
  const std::string source = c.vessel.hydro.prefix.generic_string();
  const std::string range = "[" + four_digits(database.omega_min_rad_s) + ", " +
                            four_digits(database.omega_max_rad_s) + "] rad/s of the database " + source;
  waves::RecordGrid grid;
  try {
    grid = waves::make_record_grid(c.simulation.ramp_s + c.simulation.duration_s, c.simulation.dt_s);
  } catch (const std::invalid_argument&) {
    return;  // a record the engine cannot hold: the memory check reports it at dt_s
  }
  const double d_omega = grid.d_omega_rad_s();
  for (std::size_t i = 0; i < c.sea_states.size(); ++i) {
    const engine::SeaStateSpec& sea = c.sea_states[i];
    const std::string at = "/" + std::to_string(i);  // below /sea_states
    if (!has_valid_parameters(sea) || (sea.regular ? sea.height_m == 0.0 : sea.hs_m == 0.0)) continue;
    if (sea.regular) {
      const double omega = 2.0 * std::numbers::pi / sea.period_s;
      if (omega < database.omega_min_rad_s || omega > database.omega_max_rad_s) {
        campaign.error_below("sea_states", at + "/period_s", format_number(sea.period_s),
                             "must have its frequency (" + four_digits(omega) + " rad/s) inside " + range);
      }
      continue;
    }
    const waves::JonswapSpectrum spectrum(sea.hs_m, sea.tp_s, sea.gamma);
    waves::WaveSettings settings;
    settings.energy_cut = c.waves.energy_cut;
    if (c.waves.cap_at_database) settings.omega_max_rad_s = database.omega_max_rad_s;
    waves::BandHarmonics h;
    try {
      h = waves::band_harmonics(spectrum, settings, grid);
    } catch (const std::invalid_argument& e) {
      campaign.error_below("sea_states", at, "(Hs " + format_number(sea.hs_m) + " m, Tp " + format_number(sea.tp_s) + " s)",
                           std::string("must have a wave band that waves.cap_at_database can cut: ") + e.what());
      continue;
    }
    const double first_rad_s = static_cast<double>(h.first) * d_omega;
    const double last_rad_s = static_cast<double>(h.last) * d_omega;
    const std::string sea_words = "(Hs " + format_number(sea.hs_m) + " m, Tp " + format_number(sea.tp_s) + " s)";
    if (last_rad_s > database.omega_max_rad_s) {
      // The last harmonic stays inside when the band's upper edge lies below the cell edge of the
      // database's highest harmonic: energy_cut / 2 above that edge.
      const double edge_rad_s = (std::floor(database.omega_max_rad_s / d_omega) + 0.5) * d_omega;
      const double needed = energy_cut_up(2.0 * spectrum.energy_fraction_above(edge_rad_s));
      const double left_out = spectrum.energy_fraction_above(edge_rad_s);
      std::string advice = needed <= waves::kMaxEnergyCut
                               ? "waves.energy_cut >= " + format_number(needed) + " keeps it inside"
                               : "no waves.energy_cut up to " + format_number(waves::kMaxEnergyCut) + " keeps it inside";
      advice += ", or waves.cap_at_database: true ends it at " + four_digits(database.omega_max_rad_s) +
                " rad/s and leaves out " + four_digits(left_out) + " of m0 (recorded per run as energy_cut_frequency)";
      campaign.error_below("sea_states", at, sea_words,
                           "must have its wave components (energy_cut " + format_number(c.waves.energy_cut) + ": " +
                               four_digits(first_rad_s) + " to " + four_digits(last_rad_s) +
                               " rad/s) inside " + range + "; " + advice);
    } else if (first_rad_s < database.omega_min_rad_s) {
      const double edge_rad_s = (std::ceil(database.omega_min_rad_s / d_omega) - 0.5) * d_omega;
      const double needed = energy_cut_up(2.0 * spectrum.energy_fraction_below(edge_rad_s));
      const std::string advice = needed <= waves::kMaxEnergyCut
                                     ? "waves.energy_cut >= " + format_number(needed) + " keeps it inside"
                                     : "extend the database to longer periods";
      campaign.error_below("sea_states", at, sea_words,
                           "must have its wave components (energy_cut " + format_number(c.waves.energy_cut) + ": " +
                               four_digits(first_rad_s) + " to " + four_digits(last_rad_s) +
                               " rad/s) inside " + range + "; " + advice);
    }
  }
}

void check_case_memory(ObjectReader& campaign, const scheduler::Campaign& c, std::size_t database_frequencies) {
  CaseMemory largest;
  std::size_t which = 0;
  for (std::size_t i = 0; i < c.sea_states.size(); ++i) {
    if (!has_valid_parameters(c.sea_states[i])) continue;
    const CaseMemory memory = case_memory(c, c.sea_states[i], database_frequencies);
    if (memory.total_bytes() > largest.total_bytes()) {
      largest = memory;
      which = i;
    }
  }
  if (!(largest.total_bytes() > kMaxCaseMemoryBytes)) return;
  const std::string needs =
      "makes the case of /sea_states/" + std::to_string(which) + " need about " + gigabytes(largest.total_bytes()) +
      " (radiation kernels " + gigabytes(largest.radiation_bytes) + " for memory_s / dt_s + 1 = " +
      format_number(largest.radiation_samples) + " samples, wave record " + gigabytes(largest.wave_record_bytes) +
      " for " + format_number(largest.record_samples) + " samples, wave components " +
      gigabytes(largest.wave_components_bytes) +
      "); allowed: at most " + gigabytes(kMaxCaseMemoryBytes) + " a case";
  const double largest_part =
      std::max({largest.radiation_bytes, largest.wave_record_bytes, largest.wave_components_bytes});
  if (largest_part == largest.radiation_bytes) {
    campaign.error_below("simulation", "/memory_s", format_number(c.simulation.memory_s),
                         needs + ": shorten memory_s or raise dt_s");
  } else if (largest_part == largest.wave_record_bytes) {
    campaign.error_below("simulation", "/dt_s", format_number(c.simulation.dt_s),
                         needs + ": raise dt_s, or shorten duration_s or memory_s");
  } else {
    campaign.error_below("waves", "/directions", std::to_string(c.waves.directions),
                         needs + ": use fewer directions, a larger energy_cut or a shorter duration_s");
  }
}

// The fender must bear on the tubes: its length across the bow must exceed the clear gap between them.
void check_fender_spans_tubes(const scheduler::Campaign& c, const std::optional<FileContext>& landing_context,
                              const std::string& landing_path) {
  if (!landing_context || !c.landing.contact_enabled || c.landing.tube_spacing_m <= c.landing.tube_diameter_m) return;
  const double gap_m = c.landing.tube_spacing_m - c.landing.tube_diameter_m;
  const double fender_length_m = c.vessel.fender.width_m + 2.0 * c.vessel.fender.radius_m;
  if (fender_length_m > gap_m) return;
  landing_context->errors->push_back(
      {landing_context->file, landing_path + "/tubes/spacing_m", format_number(c.landing.tube_spacing_m),
       "leaves a clear gap of " + format_number(gap_m) + " m between the tubes, wider than the fender (width_m + 2 "
       "radius_m = " + format_number(fender_length_m) + " m): the fender would pass between the tubes"});
}

}  // namespace

scheduler::Campaign parse_campaign(std::string_view text, const std::filesystem::path& path, const FileSource& files) {
  std::vector<ValidationError> errors;
  const std::string file = path.generic_string();
  const std::optional<Json> document = parse_json_document(text, file, errors);
  if (!document) throw ValidationErrors(std::move(errors));

  FileContext context{file, directory_of(path), std::filesystem::path(), &errors};
  ObjectReader reader(*document, "", context);
  scheduler::Campaign c;
  c.source_file = path;
  reader.schema(kCampaignSchema, true);
  const std::string stem = path.stem().string().empty() ? std::string("campaign") : path.stem().string();
  c.name = reader.string("name", stem).value_or(stem);
  c.seed = reader.required_unsigned("seed").value_or(0);
  c.site = read_site(reader);

  DatabaseExtent database;
  std::optional<FileContext> vessel_context;
  std::optional<FileContext> landing_context;
  c.vessel = read_referenced<engine::VesselSpec>(
      reader, "vessel", "ctvsim.vessel/1", "", files,
      [&](ObjectReader& r, bool in_file) { return read_vessel(r, in_file, c.site, files, database); },
      vessel_context);
  if (const Json* landing = reader.raw("landing"); landing != nullptr && landing->is_null()) {
    c.landing.contact_enabled = false;  // no landing: the vessel floats free (decay and RAO campaigns)
    reader.put("landing", nullptr);
  } else {
    c.landing = read_referenced<engine::LandingSpec>(
        reader, "landing", "ctvsim.landing/1", ", or null (no landing: the vessel floats free)", files,
        [&](ObjectReader& r, bool in_file) { return read_landing(r, in_file); }, landing_context);
  }
  c.sea_states = read_sea_states(reader);
  c.headings_deg = read_headings(reader);
  c.runs_per_case = static_cast<int>(reader.integer("runs_per_case", std::nullopt, 1, kMaxRunsPerCase).value_or(1));
  c.simulation = read_simulation(reader);
  c.waves = read_waves(reader);
  c.operation = read_operation(reader);
  c.criteria = read_criteria(reader);
  c.output = read_output(reader, path);
  c.early_stop = read_early_stop(reader);
  reader.finish();

  check_time_step(reader, c);
  check_case_memory(reader, c, database.frequencies);
  check_wave_band(reader, c, database);
  if (c.output.time_series_dt_s < c.simulation.dt_s) {
    reader.error_below("output", "/time_series_dt_s", format_number(c.output.time_series_dt_s),
                       "must be >= simulation dt_s (" + format_number(c.simulation.dt_s) + " s)");
  }
  if (c.early_stop && c.early_stop->min_runs > c.runs_per_case) {
    reader.error_below("early_stop", "/min_runs", std::to_string(c.early_stop->min_runs),
                       "must be <= runs_per_case (" + std::to_string(c.runs_per_case) + ")");
  }
  if (c.landing.contact_enabled && c.operation.thrust_fraction == 0.0) {
    reader.error_below("operation", "/thrust_fraction", "0",
                       "must be > 0 with a landing (nothing else holds the fender on); 0 is allowed with "
                       "landing null (a free-floating vessel)");
  }
  const bool landing_inline = document->is_object() && document->contains("landing") && (*document)["landing"].is_object();
  check_fender_spans_tubes(c, landing_context, landing_inline ? "/landing" : "");

  if (!errors.empty()) throw ValidationErrors(std::move(errors));
  ResolvedJson resolved = std::move(reader.resolved());
  c.resolved_json = resolved.dump();
  resolved.erase("output");
  c.fingerprint = hex_64(fnv1a_64(resolved.dump()));
  return c;
}

scheduler::Campaign load_campaign(const std::filesystem::path& path) {
  const DiskFileSource disk;
  const std::optional<std::string> text = disk.read(path);
  if (!text) {
    throw ValidationErrors({{path.generic_string(), "", "(file)", "must be a readable campaign file; it is missing or unreadable"}});
  }
  return parse_campaign(*text, path, disk);
}

}  // namespace ctvsim::campaign
