// The resolved description of one simulation case: everything a run needs, SI inside.
// Filled by the campaign reader (tools/campaign) with every default applied; read-only afterwards.
#pragma once

#include <array>
#include <filesystem>
#include <limits>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>

namespace ctvsim::engine {

// Degrees of freedom in WAMIT order (surge, sway, heave, roll, pitch, yaw).
enum class Dof : int { surge = 0, sway = 1, heave = 2, roll = 3, pitch = 4, yaw = 5 };
inline constexpr int kDofCount = 6;

// Water at the site.
struct SiteSpec {
  double water_depth_m = 14.0;                                   // still-water depth; infinity = deep water
  double water_density_kg_m3 = 1025.0;                           // rho
  double gravity_m_s2 = 9.81;                                    // g
};

// Where the vessel's linear potential-flow coefficients come from (WAMIT file prefixes).
struct HydroDatabaseSpec {
  std::filesystem::path prefix;                                  // radiation + excitation (with the pile's interaction)
  std::filesystem::path drift_prefix;                            // mean drift (vessel alone); empty = no drift
  int body_index = 1;                                            // the vessel's body number in the files (1-based)
  bool ogilvie_infinite_frequency = true;                        // A_inf fitted by Ogilvie's relation (the files may
                                                                 // lack PER = 0); false: the file's PER = 0 rows
  bool port_starboard_symmetric = true;                          // headings outside the files' list by the mirror
                                                                 // image (a hull symmetric about its centre plane)
};

// Rigid-body mass properties.
struct MassSpec {
  double mass_kg = 0.0;                                          // displacement mass
  Eigen::Vector3d cog_B_m = Eigen::Vector3d::Zero();             // centre of gravity G in vessel frame B
  Eigen::Matrix3d inertia_G_kg_m2 = Eigen::Matrix3d::Zero();     // inertia tensor about G, B axes
};

// Per-term overrides of the database's hydrostatic restoring (paper Table 1); unset = from the database.
struct RestoringOverrides {
  std::optional<double> K33_N_m;                                 // heave
  std::optional<double> K44_N_m_rad;                             // roll
  std::optional<double> K55_N_m_rad;                             // pitch
  std::optional<double> K35_N_rad;                               // heave-pitch coupling (K53 = K35)
};

// Extra (viscous) damping per DOF, F_i = -linear_i v_i - quadratic_i |v_i| v_i.
struct ExtraDampingSpec {
  std::array<double, kDofCount> linear{};                        // N s/m (translations), N m s/rad (rotations)
  std::array<double, kDofCount> quadratic{};                     // N s^2/m^2, N m s^2/rad^2 (paper roll: 1.5e6 kg m^2)
};

// Propellers pushing the bow onto the landing.
struct PropulsionSpec {
  double bollard_pull_N = 0.0;                                   // full bollard pull (paper: 17.5 t x g)
  std::vector<Eigen::Vector3d> propeller_positions_B_m;          // thrust application points, B frame
};

// The bow fender: a horizontal cylinder (capsule) across the bow.
struct FenderSpec {
  Eigen::Vector3d position_B_m = Eigen::Vector3d::Zero();        // centre of the fender's axis, B frame
  double width_m = 0.6;                                          // fender width B_f (axis length, along y)
  double radius_m = 0.2;                                         // fender section radius
};

// The crew transfer vessel.
struct VesselSpec {
  std::string name;
  std::filesystem::path source_file;                             // the vessel file, empty when inline
  HydroDatabaseSpec hydro;
  MassSpec mass;
  std::array<bool, kDofCount> free_dofs{true, false, true, true, true, false};  // paper: surge, heave, roll, pitch
  RestoringOverrides restoring;
  ExtraDampingSpec damping;
  PropulsionSpec propulsion;
  FenderSpec fender;
};

// How the fender's normal contact force is modelled.
enum class ContactModel { rigid, compliant };

// Fender-on-tube contact law.
struct ContactSpec {
  double mu_static = 0.8;                                        // Coulomb static coefficient
  double mu_dynamic = 0.6;                                       // Coulomb dynamic coefficient
  ContactModel model = ContactModel::rigid;
  double stick_speed_m_s = 0.01;                                 // at first touch: stuck below this sliding speed
  std::vector<std::pair<double, double>> force_deflection_m_N;   // compliant: (deflection m, force N), increasing
  double damping_N_s_m = 0.0;                                    // compliant: normal damping
};

// The boat landing: two vertical tubes on the fixed transition piece, in world frame W.
struct LandingSpec {
  std::string name;
  std::filesystem::path source_file;
  double tube_diameter_m = 0.4;
  double tube_spacing_m = 1.5;                                   // centre-to-centre, along y
  double tube_x_W_m = 0.0;                                       // x of the tube axes (the fender pushes toward +x)
  double tube_bottom_z_W_m = -3.0;
  double tube_top_z_W_m = 6.0;
  double pile_diameter_m = 6.0;                                  // the transition piece behind the tubes
  ContactSpec contact;
  bool contact_enabled = true;                                   // false: no landing, the vessel floats free
                                                                 // (validation runs: decay, regular-wave RAO)
};

// One sea state: irregular (JONSWAP + cos-2s) or regular.
struct SeaStateSpec {
  bool regular = false;
  double hs_m = 0.0;                                             // irregular: significant wave height
  double tp_s = 0.0;                                             // irregular: peak period
  double gamma = 3.3;                                            // irregular: JONSWAP peak enhancement (1 = PM)
  double spreading_s = std::numeric_limits<double>::infinity();  // cos-2s exponent; infinity = long-crested
  double height_m = 0.0;                                         // regular: wave height (crest to trough)
  double period_s = 0.0;                                         // regular: period
};

// Radiation-memory evaluation.
enum class RadiationMethod { state_space, convolution };

// Time integration of one run.
struct SimulationSpec {
  double duration_s = 600.0;                                     // analysed window (after the ramp)
  double ramp_s = 30.0;                                          // half-cosine ramp of all wave loads
  double dt_s = 0.01;                                            // time step (default from the dt-halving study,
                                                                 // tests/engine/time_step_study_test.cpp)
  RadiationMethod radiation = RadiationMethod::state_space;
  double memory_s = 30.0;                                        // retardation-function length
};

// Discretisation of the sea into components.
struct WaveDiscretisationSpec {
  double energy_cut = 1e-4;                                      // discarded fraction of m0 (and of the spreading)
  int directions = 21;                                           // direction count (1 for long-crested)
  bool random_amplitudes = false;                                // Rayleigh amplitudes instead of deterministic
  bool cap_at_database = false;                                  // end the band at the database's highest
                                                                 // frequency, leaving the energy above out
};

// The transfer operation.
struct OperationSpec {
  double thrust_fraction = 0.8;                                  // of the bollard pull
};

// The largest thrust fraction (of the bollard pull) a campaign may ask for; 0 is allowed only
// without a landing (a free-floating vessel needs no thrust; on a landing nothing else holds the
// fender on).
inline constexpr double kMaxThrustFraction = 1.5;

// Carbon Trust criteria and their limits.
struct CriteriaSpec {
  double slip_threshold_m = 0.3;                                 // one ladder rung
  double slip_min_stick_s = 0.1;                                 // a stop this long ends a slip event (>= 0)
  double friction_limit = 0.05;                                  // Gamma_f limit (fraction)
  double carbon_trust_limit = 0.05;                              // Carbon Trust form limit: 95% of waves without
                                                                 // a slide above the threshold (fraction)
  double roll_rms_limit_deg = 3.0;                               // Gamma_r limit
  double lateral_limit = 0.15;                                   // Gamma_l indicative limit (fraction of BP)
};

}  // namespace ctvsim::engine
