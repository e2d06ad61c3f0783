// The Model of one case (sea state x heading): everything that does not change between the runs
// of the case, built once, immutable, shared read-only (const&) by every worker. Like MuJoCo's
// mjModel; each run's mutable State lives inside engine::run.
#pragma once

#include <array>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "engine/case_spec.hpp"

namespace ctvsim::engine {

// The resolved inputs of one case (campaign reader output, SI, defaults applied).
struct CaseInputs {
  SiteSpec site;                                                 // water depth, density, gravity
  VesselSpec vessel;                                             // hull, mass, propulsion, fender
  LandingSpec landing;                                           // tubes and contact law
  SeaStateSpec sea_state;                                        // irregular, regular, or calm (zero height)
  double heading_deg = 0.0;                                      // coming-from, relative to the bow
  SimulationSpec simulation;                                     // duration, ramp, dt, radiation method
  WaveDiscretisationSpec waves;                                  // energy cut, directions, amplitudes
  OperationSpec operation;                                       // thrust fraction
  CriteriaSpec criteria;                                         // slip threshold and limits
};

// The start of every run: the static equilibrium of thrust, contact and restoring (no waves).
struct StaticEquilibrium {
  std::array<double, kDofCount> xi{};                            // displacement of the reference point from the
                                                                 // free-floating hydrostatic pose: m (surge, sway,
                                                                 // heave), rad (roll, pitch, yaw), W axes
  Eigen::Vector3d p_WO_W_m = Eigen::Vector3d::Zero();            // reference point O (database origin) in W
  Eigen::Vector3d p_WF_W_m = Eigen::Vector3d::Zero();            // fender axis centre F in W
  double normal_force_N = 0.0;                                   // total fender normal force (both tubes)
  double thrust_N = 0.0;                                         // total thrust
  double fender_deflection_m = 0.0;                              // compliant fender compression (0 rigid)
  int iterations = 0;                                            // fixed-point iterations used
};

// How the infinite-frequency added mass is shared between ODE's body (scalar mass, 3 x 3 inertia)
// and a remainder applied from the previous step's acceleration.
struct AddedMassSplit {
  double ode_mass_kg = 0.0;                                      // ODE body mass
  Eigen::Matrix3d ode_inertia_G_kg_m2 = Eigen::Matrix3d::Zero(); // ODE inertia about G, B axes
  Eigen::Matrix<double, 6, 6> remainder_G = Eigen::Matrix<double, 6, 6>::Zero();  // (M + A_inf) - M_ode about G,
                                                                 // B axes: kg, kg m, kg m^2
  double spectral_radius = 0.0;                                  // of the lag iteration on the free DOFs (< 1 stable)
};

// The largest mismatch of one pair of DOFs about G (fractions of the pair's scale) and where.
struct RadiationPairMismatch {
  int i = 0, j = 0;                                              // DOFs, 0-based (surge .. yaw)
  double added_mass = 0.0, added_mass_at_rad_s = 0.0;            // |A_rec - A| / scale and its frequency
  double damping = 0.0, damping_at_rad_s = 0.0;                  // |B_rec - B| / scale and its frequency
};

// How the radiation model of the runs reproduces the database's A(w) and B(w) over the band of the
// sea state's wave components, on the free-DOF pairs about G (physics/hydro/radiation_fit.hpp).
struct RadiationFidelity {
  double lo_rad_s = 0.0;                                         // band checked (0 .. 0 in calm water: none)
  double hi_rad_s = 0.0;
  double added_mass = 0.0;                                       // largest |A_rec - A| / pair scale
  std::string added_mass_pair;                                   // where: "roll-roll at 2.1 rad/s"
  double damping = 0.0;                                          // largest |B_rec - B| / pair scale
  std::string damping_pair;                                      // where
  std::vector<RadiationPairMismatch> pairs;                      // every free-DOF pair (i <= j)
  bool added_mass_inf_fitted = true;                             // A_inf fitted (true) or the file's (false)
  std::optional<Eigen::Matrix<double, 6, 6>> added_mass_inf_fitted_O;  // the fitted A_inf about O: kg, kg m, kg m^2
  std::optional<Eigen::Matrix<double, 6, 6>> added_mass_inf_file_minus_fit;  // the file's A_inf less the
                                                                 // fitted one, about O, same units
};

struct ModelData;  // engine/model_data.hpp: the engine's internal view

// One case, ready to run. Cheap to copy (shares its immutable data).
class Model {
 public:
  explicit Model(std::shared_ptr<const ModelData> data);
  // The inputs it was built from.
  [[nodiscard]] const CaseInputs& inputs() const;
  // The static equilibrium every run starts from.
  [[nodiscard]] const StaticEquilibrium& equilibrium() const;
  // The added-mass treatment and its stability margin.
  [[nodiscard]] const AddedMassSplit& added_mass_split() const;
  // How its radiation model reproduces the database.
  [[nodiscard]] const RadiationFidelity& radiation_fidelity() const;
  // Time steps of one run (ramp + duration) / dt.
  [[nodiscard]] long steps_per_run() const;
  // The engine's internal data.
  [[nodiscard]] const ModelData& data() const { return *data_; }

 private:
  std::shared_ptr<const ModelData> data_;                        // immutable, shared by copies
};

// True for calm water: a regular sea of zero height or an irregular one of zero Hs.
bool is_calm(const SeaStateSpec& sea_state);

class RadiationCache;

// Builds the model of one case: reads the hydrodynamic database(s), builds the radiation model,
// discretises the sea, interpolates the excitation onto the wave components, splits the added mass,
// solves the static equilibrium.
// @throws std::invalid_argument / std::runtime_error with a message naming the input and the allowed
// range for invalid physics (bad mass properties, fender that misses the tubes, an added-mass split
// whose lag iteration would be unstable, a database that lacks a free DOF, ...). RADIATION_CACHE,
// when given, shares the radiation model between the cases of one vessel (the same numbers as
// without it, made once).
Model build_model(const CaseInputs& inputs, RadiationCache* radiation_cache = nullptr);

}  // namespace ctvsim::engine
