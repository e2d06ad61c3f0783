// Presence and content checks of the WAMIT database a vessel names.
#include "tools/campaign/hydro_database_check.hpp"

#include <algorithm>
#include <cmath>
#include <exception>
#include <string>
#include <utility>

#include "physics/hydro/database.hpp"
#include "physics/hydro/restoring.hpp"
#include "physics/hydro/wamit_reader.hpp"
#include "tools/campaign/vessel_reader.hpp"

namespace ctvsim::campaign {

namespace {

// PREFIX with EXTENSION appended ("hydro/ctv" + ".1").
std::filesystem::path with_extension(const std::filesystem::path& prefix, const char* extension) {
  return std::filesystem::path(prefix.string() + extension);
}

// Whether a free heave, roll or pitch takes its restoring from the database (no override given).
bool needs_database_restoring(const engine::VesselSpec& spec) {
  const auto is_free = [&](engine::Dof dof) { return spec.free_dofs[static_cast<std::size_t>(dof)]; };
  return (is_free(engine::Dof::heave) && !spec.restoring.K33_N_m) ||
         (is_free(engine::Dof::roll) && !spec.restoring.K44_N_m_rad) ||
         (is_free(engine::Dof::pitch) && !spec.restoring.K55_N_m_rad) ||
         (is_free(engine::Dof::heave) && is_free(engine::Dof::pitch) && !spec.restoring.K35_N_rad);
}

// A path as a JSON string, for error values.
std::string quoted(const std::filesystem::path& path) {
  return Json(path.generic_string()).dump(-1, ' ', false, Json::error_handler_t::replace);
}

// The files of PREFIX that the WAMIT reader uses, read from FILES (absent ones left empty).
hydro::WamitTexts read_wamit_texts(const std::filesystem::path& prefix, const FileSource& files) {
  hydro::WamitTexts texts;
  texts.prefix = prefix.generic_string();
  texts.radiation = files.read(with_extension(prefix, ".1"));
  texts.haskind = files.read(with_extension(prefix, ".2"));
  texts.diffraction = files.read(with_extension(prefix, ".3"));
  texts.froude_krylov = files.read(with_extension(prefix, ".3fk"));
  texts.scattering = files.read(with_extension(prefix, ".3sc"));
  texts.hydrostatics = files.read(with_extension(prefix, ".hst"));
  texts.drift_momentum = files.read(with_extension(prefix, ".8"));
  texts.drift_pressure = files.read(with_extension(prefix, ".9"));
  texts.summary = files.read(with_extension(prefix, ".out"));
  texts.config = files.read(with_extension(prefix, ".cfg"));
  return texts;
}

// Whether two water depths (m, +infinity = deep water) agree to 1e-6 relative.
bool same_depth(double a_m, double b_m) {
  if (std::isinf(a_m) || std::isinf(b_m)) return std::isinf(a_m) && std::isinf(b_m);
  return std::fabs(a_m - b_m) <= 1e-6 * std::max(std::fabs(a_m), std::fabs(b_m));
}

// A depth for messages: "14 m" or "infinite".
std::string depth_words(double depth_m) { return std::isinf(depth_m) ? "infinite" : format_number(depth_m) + " m"; }

// Reports each free heave, roll or pitch that neither BODY's .hst nor an override gives restoring
// (hydro::unrestored_free_dofs, the engine's own check), naming the override key that would fix it.
void check_free_dofs_restored(const engine::VesselSpec& spec, const hydro::BodyHydro& body,
                              const ObjectReader& vessel) {
  hydro::RestoringOverrides overrides;
  overrides.k33_N_m = spec.restoring.K33_N_m;
  overrides.k44_Nm_rad = spec.restoring.K44_N_m_rad;
  overrides.k55_Nm_rad = spec.restoring.K55_N_m_rad;
  overrides.k35_N_rad = spec.restoring.K35_N_rad;
  hydro::DofMask free{};
  for (std::size_t k = 0; k < free.size(); ++k) free[k] = spec.free_dofs[k];
  const hydro::Matrix6d c = hydro::restoring_matrix(body.restoring, overrides);
  for (const int d : hydro::unrestored_free_dofs(c, free)) {
    const char index = static_cast<char>('1' + d);                // WAMIT's 1-based mode number
    std::string allowed = "gives the free ";
    allowed += kDofNames[static_cast<std::size_t>(d)];
    allowed += " no restoring (C";
    allowed += {index, index};
    allowed += " = " + format_number(c(d, d)) + " in " + spec.hydro.prefix.generic_string() + ".hst); a free heave, "
               "roll or pitch needs restoring > 0: add its (";
    allowed += {index, ',', index};
    allowed += ") line to the .hst or give " + vessel.path_of("restoring") + "/";
    allowed += kRestoringOverrideKeys[static_cast<std::size_t>(d)];
    vessel.error_below("hydro", "/database", quoted(spec.hydro.prefix), std::move(allowed));
  }
}

// Returns the frequency extent of DB.
DatabaseExtent extent_of(const hydro::HydroDatabase& db) {
  DatabaseExtent extent;
  extent.frequencies = db.omega_rad_s.size();
  if (!db.omega_rad_s.empty()) {
    extent.omega_min_rad_s = db.omega_rad_s.front();
    extent.omega_max_rad_s = db.omega_rad_s.back();
  }
  return extent;
}

// Parses the database of SPEC and reports what the vessel needs but it lacks; returns its extent
// (empty when it does not parse).
DatabaseExtent check_database_content(const engine::VesselSpec& spec, const engine::SiteSpec& site, const ObjectReader& vessel,
                            const FileSource& files) {
  const hydro::WamitTexts texts = read_wamit_texts(spec.hydro.prefix, files);
  hydro::WamitReadOptions options;
  options.rho_kg_m3 = site.water_density_kg_m3;
  options.allow_missing_infinite_frequency = spec.hydro.ogilvie_infinite_frequency;
  if (!texts.summary) {
    options.g_m_s2 = site.gravity_m_s2;  // without a .out, the site's g and ULEN = 1 m dimensionalise
    options.ulen_m = 1.0;
  }
  hydro::HydroDatabase db;
  try {
    db = hydro::build_wamit_database(texts, options);
  } catch (const std::exception& e) {
    vessel.error_below("hydro", "/database", quoted(spec.hydro.prefix),
                       std::string("must be a readable WAMIT database: ") + e.what());
    return DatabaseExtent{};
  }
  if (!std::isnan(db.depth_m) && !same_depth(db.depth_m, site.water_depth_m)) {
    vessel.error_below("hydro", "/database", quoted(spec.hydro.prefix),
                       "was computed for water depth " + depth_words(db.depth_m) + " (its .out), but the site's "
                       "water_depth_m is " + depth_words(site.water_depth_m));
  }
  const int body0 = spec.hydro.body_index - 1;
  if (body0 >= db.n_bodies) {
    vessel.error_below("hydro", "/body", std::to_string(spec.hydro.body_index),
                       "must be a body of " + spec.hydro.prefix.generic_string() + " (it has " +
                           std::to_string(db.n_bodies) + ")");
    return extent_of(db);
  }
  check_free_dofs_restored(spec, hydro::select_body(db, body0), vessel);
  for (int d = 0; d < engine::kDofCount; ++d) {
    if (!spec.free_dofs[static_cast<std::size_t>(d)]) continue;
    hydro::DofMask only{};
    only[static_cast<std::size_t>(d)] = true;
    try {
      hydro::require_complete(db, body0, only);
    } catch (const std::exception& e) {
      vessel.error_below("hydro", "/database", quoted(spec.hydro.prefix),
                         std::string("must hold every DOF the vessel frees (free_dofs): ") + e.what());
    }
  }
  return extent_of(db);
}

}  // namespace

DatabaseExtent check_hydro_database(const engine::VesselSpec& spec, const engine::SiteSpec& site,
                                    const ObjectReader& vessel, const FileSource& files) {
  DatabaseExtent extent;
  if (!spec.hydro.prefix.empty()) {
    bool complete = true;
    const auto report_missing = [&](const std::string& what) {
      vessel.error_below("hydro", "/database", quoted(spec.hydro.prefix),
                         "must be the prefix of a WAMIT database; " + what + " is missing or unreadable");
      complete = false;
    };
    const std::filesystem::path radiation = with_extension(spec.hydro.prefix, ".1");
    const std::filesystem::path diffraction = with_extension(spec.hydro.prefix, ".3");
    const std::filesystem::path haskind = with_extension(spec.hydro.prefix, ".2");
    const std::filesystem::path hydrostatics = with_extension(spec.hydro.prefix, ".hst");
    if (!files.is_readable(radiation)) report_missing(radiation.generic_string() + " (added mass and damping)");
    if (!files.is_readable(diffraction) && !files.is_readable(haskind)) {
      report_missing(diffraction.generic_string() + " (wave excitation; or " + haskind.generic_string() + ")");
    }
    if (needs_database_restoring(spec) && !files.is_readable(hydrostatics)) {
      report_missing(hydrostatics.generic_string() + " (hydrostatic restoring, needed: no override in /restoring)");
    }
    if (complete) extent = check_database_content(spec, site, vessel, files);
  }
  if (!spec.hydro.drift_prefix.empty()) {
    const std::filesystem::path pressure = with_extension(spec.hydro.drift_prefix, ".9");
    const std::filesystem::path momentum = with_extension(spec.hydro.drift_prefix, ".8");
    if (!files.is_readable(pressure) && !files.is_readable(momentum)) {
      vessel.error_below("hydro", "/drift_database", quoted(spec.hydro.drift_prefix),
                         "must be the prefix of a WAMIT mean-drift database; neither " + pressure.generic_string() +
                             " (pressure integration) nor " + momentum.generic_string() + " (momentum) is readable");
    }
  }
  return extent;
}

}  // namespace ctvsim::campaign
