// The WAMIT sphere of the validation data as an engine case (tests only): a floating hemisphere,
// R = 5 m, water depth 50 m, body origin (and centre of gravity) 2 m below the still water level.
#pragma once

#include <array>
#include <filesystem>
#include <string>

#include "engine/model.hpp"
#include "physics/hydro/wamit_reader.hpp"

namespace ctvsim::engine::testing {

// Path prefix of the sphere's WAMIT files.
inline std::string sphere_prefix() { return std::string(CTVSIM_VALIDATION_DIR) + "/wamit/Sphere/sphere"; }

// True when the sphere's WAMIT files are in tests/data/wamit (a test that needs them fails without).
inline bool sphere_available() { return std::filesystem::exists(sphere_prefix() + ".1"); }

// Free-floating sphere in calm water: mass = rho V, radius of gyration 5 m about G, no landing.
inline CaseInputs sphere_case(const std::array<bool, 6>& free, RadiationMethod method) {
  CaseInputs in;
  in.site.water_depth_m = 50.0;
  in.site.water_density_kg_m3 = 1025.0;
  in.site.gravity_m_s2 = 9.81;
  in.vessel.name = "WAMIT sphere";
  in.vessel.hydro.prefix = sphere_prefix();
  const hydro::HydroDatabase db = hydro::read_wamit(sphere_prefix(), {});
  const double mass_kg = in.site.water_density_kg_m3 * db.bodies.at(0).volume_m3;
  in.vessel.mass.mass_kg = mass_kg;
  in.vessel.mass.cog_B_m = Eigen::Vector3d::Zero();
  in.vessel.mass.inertia_G_kg_m2 = Eigen::Matrix3d::Identity() * mass_kg * 25.0;
  in.vessel.free_dofs = free;
  in.vessel.propulsion.bollard_pull_N = 1.0;
  in.operation.thrust_fraction = 0.0;
  in.landing.contact_enabled = false;
  in.sea_state.regular = true;
  in.sea_state.height_m = 0.0;
  in.heading_deg = 180.0;  // waves travelling toward +x: the database's BETA = 0
  in.simulation.ramp_s = 0.0;
  in.simulation.duration_s = 60.0;
  in.simulation.dt_s = 0.01;
  in.simulation.radiation = method;
  in.simulation.memory_s = 30.0;
  return in;
}

}  // namespace ctvsim::engine::testing
