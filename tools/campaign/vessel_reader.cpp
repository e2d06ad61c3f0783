// The vessel: hydrodynamic database, mass properties, free DOFs, restoring, damping, propulsion, fender.
#include "tools/campaign/vessel_reader.hpp"

#include <cmath>
#include <string>

#include <Eigen/Eigenvalues>

#include "tools/campaign/geometry_ranges.hpp"
#include "tools/campaign/hydro_database_check.hpp"

namespace ctvsim::campaign {

namespace {

constexpr double kKgPerTonne = 1000.0;
constexpr double kNPerKN = 1000.0;
constexpr int kMaxBodies = 100;                                  // body index bound of a WAMIT database

// The index (0 = surge .. 5 = yaw) of the DOF named NAME, or -1.
int dof_index(std::string_view name) {
  for (std::size_t k = 0; k < kDofNames.size(); ++k) {
    if (kDofNames[k] == name) return static_cast<int>(k);
  }
  return -1;
}

// Reads "hydro": the database prefixes, the body index and the infinite-frequency source.
engine::HydroDatabaseSpec read_hydro(ObjectReader& vessel) {
  engine::HydroDatabaseSpec hydro;
  const Json* value = vessel.raw("hydro");
  if (value == nullptr) {
    vessel.error("hydro", "(missing)", "required: an object {database, drift_database, body, infinite_frequency}");
    return hydro;
  }
  ObjectReader reader(*value, vessel.path_of("hydro"), vessel.context());
  hydro.prefix = reader.path("database", true).value_or(std::filesystem::path());
  const std::optional<std::filesystem::path> drift = reader.path("drift_database", false);
  if (drift) {
    hydro.drift_prefix = *drift;
  } else if (!reader.has("drift_database")) {
    reader.put("drift_database", nullptr);
  }
  hydro.body_index = static_cast<int>(reader.integer("body", 1, 1, kMaxBodies).value_or(1));
  hydro.ogilvie_infinite_frequency = reader.choice("infinite_frequency", "ogilvie", {"ogilvie", "file"}) == "ogilvie";
  hydro.port_starboard_symmetric = reader.boolean("port_starboard_symmetric", hydro.port_starboard_symmetric);
  reader.finish();
  vessel.put("hydro", std::move(reader.resolved()));
  return hydro;
}

// Reads the mass, centre of gravity and inertia (radii of gyration or a tensor about G).
engine::MassSpec read_mass(ObjectReader& vessel) {
  engine::MassSpec mass;
  const std::optional<double> mass_t = vessel.required_number("mass_t", kVesselMass_t, "t");
  if (mass_t) {
    mass.mass_kg = *mass_t * kKgPerTonne;
    vessel.put("mass_kg", mass.mass_kg);
  }
  mass.cog_B_m = vessel.vector3("centre_of_gravity_m", kVesselCoordinate_m, "m, B frame: x forward, y port, z up")
                     .value_or(Eigen::Vector3d::Zero());
  const bool has_radii = vessel.has("radii_of_gyration_m");
  const bool has_tensor = vessel.has("inertia_t_m2");
  if (has_radii == has_tensor) {
    vessel.error("radii_of_gyration_m", has_radii ? "(both given)" : "(missing)",
                 "give exactly one of radii_of_gyration_m [rxx, ryy, rzz] (m, about G) or inertia_t_m2 "
                 "(3 x 3 tensor about G, t m^2)");
    return mass;
  }
  if (has_radii) {
    const std::optional<Eigen::Vector3d> radii = vessel.vector3("radii_of_gyration_m", kGyrationRadius_m, "m");
    if (radii && mass_t) mass.inertia_G_kg_m2 = (mass.mass_kg * radii->array().square()).matrix().asDiagonal();
  } else {
    const std::optional<Eigen::Matrix3d> tensor = vessel.matrix3("inertia_t_m2", "t m^2, about G, B axes");
    if (tensor) {
      const double scale = tensor->cwiseAbs().maxCoeff();
      const bool symmetric = (*tensor - tensor->transpose()).cwiseAbs().maxCoeff() <= 1e-9 * scale;
      const bool positive = symmetric && Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(*tensor, Eigen::EigenvaluesOnly)
                                                 .eigenvalues()
                                                 .minCoeff() > 0.0;
      const double largest_radius_m =
          positive && mass_t ? std::sqrt(tensor->diagonal().maxCoeff() / *mass_t) : 0.0;
      if (!positive) {
        vessel.error("inertia_t_m2", describe_json(*vessel.raw("inertia_t_m2")),
                     "must be a symmetric positive definite 3 x 3 tensor (t m^2)");
      } else if (!kGyrationRadius_m.contains(largest_radius_m)) {
        vessel.error("inertia_t_m2", describe_json(*vessel.raw("inertia_t_m2")),
                     "must give radii of gyration sqrt(I_ii / mass_t) " + kGyrationRadius_m.describe() +
                         " m; its largest is " + format_number(largest_radius_m) + " m");
      } else {
        mass.inertia_G_kg_m2 = *tensor * kKgPerTonne;
      }
    }
  }
  ResolvedJson rows = ResolvedJson::array();
  for (Eigen::Index i = 0; i < 3; ++i) {
    rows.push_back(ResolvedJson::array(
        {mass.inertia_G_kg_m2(i, 0), mass.inertia_G_kg_m2(i, 1), mass.inertia_G_kg_m2(i, 2)}));
  }
  vessel.put("inertia_G_kg_m2", std::move(rows));
  return mass;
}

// Reads "free_dofs": distinct DOF names; default surge, heave, roll, pitch (the paper's case).
std::array<bool, engine::kDofCount> read_free_dofs(ObjectReader& vessel) {
  std::array<bool, engine::kDofCount> free{};
  const engine::VesselSpec defaults;
  const Json* value = vessel.raw("free_dofs");
  const std::string allowed = "a non-empty array of distinct names among surge, sway, heave, roll, pitch, yaw";
  if (value == nullptr) {
    free = defaults.free_dofs;
  } else if (!value->is_array() || value->empty()) {
    vessel.error("free_dofs", describe_json(*value), "must be " + allowed);
    return defaults.free_dofs;
  } else {
    for (std::size_t i = 0; i < value->size(); ++i) {
      const Json& name = (*value)[i];
      const int dof = name.is_string() ? dof_index(name.get_ref<const std::string&>()) : -1;
      const std::string suffix = index_token(i);
      if (dof < 0) {
        vessel.error_below("free_dofs", suffix, describe_json(name), "must be one of surge, sway, heave, roll, pitch, yaw");
      } else if (free[static_cast<std::size_t>(dof)]) {
        vessel.error_below("free_dofs", suffix, describe_json(name), "repeats a DOF; " + allowed);
      } else {
        free[static_cast<std::size_t>(dof)] = true;
      }
    }
  }
  ResolvedJson names = ResolvedJson::array();
  for (std::size_t k = 0; k < free.size(); ++k) {
    if (free[k]) names.push_back(std::string(kDofNames[k]));
  }
  vessel.put("free_dofs", std::move(names));
  return free;
}

// Reads one optional restoring term KEY (kN units) into TARGET (N units), also writing its SI key.
void read_restoring_term(ObjectReader& reader, std::string_view key, std::string_view si_key,
                         const Interval& allowed, std::string_view unit, std::optional<double>& target) {
  if (!reader.has(key)) return;
  const std::optional<double> value = reader.required_number(key, allowed, unit);
  if (!value) return;
  target = *value * kNPerKN;
  reader.put(si_key, *target);
}

// Reads "restoring": per-term overrides of the database's hydrostatics (paper Table 1).
engine::RestoringOverrides read_restoring(ObjectReader& vessel) {
  engine::RestoringOverrides restoring;
  const Json* value = vessel.raw("restoring");
  if (value == nullptr) {
    vessel.put("restoring", ResolvedJson::object());
    return restoring;
  }
  ObjectReader reader(*value, vessel.path_of("restoring"), vessel.context());
  const auto key_of = [](engine::Dof dof) { return kRestoringOverrideKeys[static_cast<std::size_t>(dof)]; };
  read_restoring_term(reader, key_of(engine::Dof::heave), "K33_N_m", kHeaveRestoring_kN_m, "kN/m",
                      restoring.K33_N_m);
  read_restoring_term(reader, key_of(engine::Dof::roll), "K44_N_m_rad", kRotationRestoring_kN_m_rad, "kN m/rad",
                      restoring.K44_N_m_rad);
  read_restoring_term(reader, key_of(engine::Dof::pitch), "K55_N_m_rad", kRotationRestoring_kN_m_rad, "kN m/rad",
                      restoring.K55_N_m_rad);
  read_restoring_term(reader, "K35_kN_rad", "K35_N_rad", kCouplingRestoring_kN_rad, "kN/rad", restoring.K35_N_rad);
  reader.finish();
  vessel.put("restoring", std::move(reader.resolved()));
  return restoring;
}

// Reads one damping table (KEY "linear" or "quadratic"): {dof name: coefficient >= 0}, SI.
std::array<double, engine::kDofCount> read_damping_table(ObjectReader& damping, std::string_view key,
                                                         std::string_view translation_unit,
                                                         std::string_view rotation_unit) {
  std::array<double, engine::kDofCount> table{};
  const Json* value = damping.raw(key);
  if (value != nullptr) {
    ObjectReader reader(*value, damping.path_of(key), damping.context());
    for (std::size_t k = 0; k < table.size(); ++k) {
      table[k] = reader.number(kDofNames[k], 0.0, kExtraDamping_SI, k < 3 ? translation_unit : rotation_unit);
    }
    reader.finish();
    damping.put(key, std::move(reader.resolved()));
  } else {
    ResolvedJson zeros = ResolvedJson::object();
    for (const std::string_view name : kDofNames) zeros[std::string(name)] = 0.0;
    damping.put(key, std::move(zeros));
  }
  return table;
}

// Reads "damping": extra linear and quadratic damping per DOF (SI).
engine::ExtraDampingSpec read_damping(ObjectReader& vessel) {
  engine::ExtraDampingSpec damping;
  SectionReader reader(vessel, "damping");
  damping.linear = read_damping_table(*reader, "linear", "N s/m", "N m s/rad");
  damping.quadratic = read_damping_table(*reader, "quadratic", "N s^2/m^2", "N m s^2/rad^2 = kg m^2");
  reader.close();
  return damping;
}

// Reads "propulsion": bollard pull (t, converted with the site's g) and propeller positions (B frame).
engine::PropulsionSpec read_propulsion(ObjectReader& vessel, double gravity_m_s2) {
  engine::PropulsionSpec propulsion;
  const Json* value = vessel.raw("propulsion");
  if (value == nullptr) {
    vessel.error("propulsion", "(missing)", "required: an object {bollard_pull_t, propellers_m}");
    return propulsion;
  }
  ObjectReader reader(*value, vessel.path_of("propulsion"), vessel.context());
  const std::optional<double> pull_t = reader.required_number("bollard_pull_t", kBollardPull_t, "t");
  if (pull_t) {
    propulsion.bollard_pull_N = *pull_t * kKgPerTonne * gravity_m_s2;
    reader.put("bollard_pull_N", propulsion.bollard_pull_N);
  }
  const Json* propellers = reader.raw("propellers_m");
  const std::string allowed = "a non-empty array of propeller positions [x, y, z] (m, B frame)";
  if (propellers == nullptr) {
    reader.error("propellers_m", "(missing)", "required: " + allowed);
  } else if (!propellers->is_array() || propellers->empty()) {
    reader.error("propellers_m", describe_json(*propellers), "must be " + allowed);
  } else {
    ResolvedJson positions = ResolvedJson::array();
    for (std::size_t i = 0; i < propellers->size(); ++i) {
      const Json& p = (*propellers)[i];
      const bool ok = p.is_array() && p.size() == 3 && p[0].is_number() && p[1].is_number() && p[2].is_number() &&
                      kVesselCoordinate_m.contains(p[0].get<double>()) &&
                      kVesselCoordinate_m.contains(p[1].get<double>()) &&
                      kVesselCoordinate_m.contains(p[2].get<double>());
      if (!ok) {
        reader.error_below("propellers_m", index_token(i), describe_json(p),
                           "must be a position [x, y, z] of 3 numbers, each " + kVesselCoordinate_m.describe() +
                               " (m, B frame)");
        continue;
      }
      propulsion.propeller_positions_B_m.emplace_back(p[0].get<double>(), p[1].get<double>(), p[2].get<double>());
      positions.push_back(ResolvedJson::array({p[0].get<double>(), p[1].get<double>(), p[2].get<double>()}));
    }
    reader.put("propellers_m", std::move(positions));
  }
  reader.finish();
  vessel.put("propulsion", std::move(reader.resolved()));
  return propulsion;
}

// Reads "fender": position of its axis centre (B frame), width across the bow and section radius.
engine::FenderSpec read_fender(ObjectReader& vessel) {
  engine::FenderSpec fender;
  const Json* value = vessel.raw("fender");
  if (value == nullptr) {
    vessel.error("fender", "(missing)", "required: an object {position_m, width_m, radius_m}");
    return fender;
  }
  ObjectReader reader(*value, vessel.path_of("fender"), vessel.context());
  fender.position_B_m =
      reader.vector3("position_m", kVesselCoordinate_m, "m, B frame").value_or(Eigen::Vector3d::Zero());
  fender.width_m = reader.number("width_m", fender.width_m, kFenderWidth_m, "m");
  fender.radius_m = reader.number("radius_m", fender.radius_m, kFenderRadius_m, "m");
  reader.finish();
  vessel.put("fender", std::move(reader.resolved()));
  return fender;
}

}  // namespace

std::optional<engine::Dof> dof_from_name(std::string_view name) {
  const int index = dof_index(name);
  if (index < 0) return std::nullopt;
  return static_cast<engine::Dof>(index);
}

engine::VesselSpec read_vessel(ObjectReader& vessel, bool in_file, const engine::SiteSpec& site, const FileSource& files,
                               DatabaseExtent& database) {
  engine::VesselSpec spec;
  vessel.schema("ctvsim.vessel/1", in_file);
  const std::string default_name =
      in_file && !std::filesystem::path(vessel.context().file).stem().empty()
          ? std::filesystem::path(vessel.context().file).stem().string()
          : std::string("vessel");
  spec.name = vessel.string("name", default_name).value_or(default_name);
  spec.hydro = read_hydro(vessel);
  spec.mass = read_mass(vessel);
  spec.free_dofs = read_free_dofs(vessel);
  spec.restoring = read_restoring(vessel);
  spec.damping = read_damping(vessel);
  spec.propulsion = read_propulsion(vessel, site.gravity_m_s2);
  spec.fender = read_fender(vessel);
  vessel.finish();
  database = check_hydro_database(spec, site, vessel, files);
  return spec;
}

}  // namespace ctvsim::campaign
