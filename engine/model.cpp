// build_model: everything a case's runs share, computed once.
#include "engine/model.hpp"

#include <cmath>
#include <complex>
#include <span>
#include <stdexcept>
#include <string>

#include <Eigen/Cholesky>

#include "engine/added_mass_split.hpp"
#include "engine/model_data.hpp"
#include "engine/radiation_cache.hpp"
#include "engine/static_equilibrium.hpp"
#include "physics/hydro/drift.hpp"
#include "physics/hydro/excitation.hpp"
#include "physics/hydro/dof.hpp"
#include "physics/hydro/radiation_data.hpp"
#include "physics/hydro/radiation_fit.hpp"
#include "physics/hydro/reference_point.hpp"
#include "physics/hydro/restoring.hpp"
#include "physics/hydro/retardation.hpp"
#include "physics/hydro/rigid_body_mass.hpp"
#include "physics/hydro/wamit_reader.hpp"
#include "physics/waves/elevation_phase.hpp"
#include "physics/waves/heading.hpp"
#include "physics/waves/sea_state.hpp"

namespace ctvsim::engine {

Model::Model(std::shared_ptr<const ModelData> data) : data_(std::move(data)) {}
const CaseInputs& Model::inputs() const { return data_->inputs; }
const StaticEquilibrium& Model::equilibrium() const { return data_->equilibrium; }
const AddedMassSplit& Model::added_mass_split() const { return data_->split; }
const RadiationFidelity& Model::radiation_fidelity() const { return data_->radiation_fidelity; }
long Model::steps_per_run() const { return data_->n_steps; }

namespace {

// Largest decay ratio of a free diagonal retardation function that build_model accepts.
constexpr double kMaxRetardationDecayRatio = 0.05;

// Largest mismatch of the radiation model's A(w) or B(w) against the database, over the sea state's
// band, on a free-DOF pair about G, as a fraction of the pair's scale, that build_model accepts.
constexpr double kMaxRadiationMismatch = 0.05;

// Throws std::invalid_argument("model: WHAT").
[[noreturn]] void bad_input(const std::string& what) { throw std::invalid_argument("model: " + what); }

// Checks the time, mass, propulsion and landing inputs, naming each bad value.
void validate_inputs(const CaseInputs& in) {
  const SimulationSpec& sim = in.simulation;
  if (!(sim.dt_s > 0.0) || !(sim.dt_s <= 0.1)) {
    bad_input("simulation.dt_s = " + std::to_string(sim.dt_s) + " s; allowed: 0 < dt_s <= 0.1");
  }
  if (!(sim.duration_s > 0.0) || !std::isfinite(sim.duration_s)) {
    bad_input("simulation.duration_s = " + std::to_string(sim.duration_s) + " s; allowed: > 0");
  }
  if (!(sim.ramp_s >= 0.0) || !std::isfinite(sim.ramp_s)) {
    bad_input("simulation.ramp_s = " + std::to_string(sim.ramp_s) + " s; allowed: >= 0");
  }
  if (!(sim.memory_s >= 2.0 * sim.dt_s)) {
    bad_input("simulation.memory_s = " + std::to_string(sim.memory_s) + " s; allowed: >= 2 dt_s");
  }
  const VesselSpec& v = in.vessel;
  if (!(v.mass.mass_kg > 0.0) || !std::isfinite(v.mass.mass_kg)) {
    bad_input("vessel.mass_kg = " + std::to_string(v.mass.mass_kg) + "; allowed: > 0");
  }
  const Eigen::Matrix3d& I = v.mass.inertia_G_kg_m2;
  if (!I.isApprox(I.transpose(), 1e-9) || Eigen::LLT<Eigen::Matrix3d>(I).info() != Eigen::Success) {
    bad_input("vessel inertia about G is not symmetric positive definite");
  }
  if (!(in.operation.thrust_fraction >= 0.0) || !(in.operation.thrust_fraction <= kMaxThrustFraction)) {
    bad_input("operation.thrust_fraction = " + std::to_string(in.operation.thrust_fraction) + "; allowed: 0 .. " +
              std::to_string(kMaxThrustFraction));
  }
  if (!(v.propulsion.bollard_pull_N > 0.0)) {
    bad_input("vessel.propulsion.bollard_pull = " + std::to_string(v.propulsion.bollard_pull_N) +
              " N; allowed: > 0 (it is also Gamma_l's denominator)");
  }
  if (in.operation.thrust_fraction > 0.0 && v.propulsion.propeller_positions_B_m.empty()) {
    bad_input("vessel.propulsion has no propeller positions; allowed: at least one when thrust_fraction > 0");
  }
  if (!(v.fender.radius_m > 0.0) || !(v.fender.width_m > 0.0)) {
    bad_input("vessel.fender radius_m and width_m must be > 0");
  }
  if (in.landing.contact_enabled) {
    const LandingSpec& l = in.landing;
    if (!(l.tube_diameter_m > 0.0) || !(l.tube_spacing_m > 0.0) || !(l.tube_top_z_W_m > l.tube_bottom_z_W_m)) {
      bad_input("landing tubes: need tube_diameter_m > 0, tube_spacing_m > 0 and tube_top_z_W_m > tube_bottom_z_W_m");
    }
    if (in.operation.thrust_fraction <= 0.0) {
      bad_input("operation.thrust_fraction = 0 with the landing's contact enabled: nothing holds the fender on");
    }
  }
}

// The waves module's sea state for the case.
waves::SeaState wave_sea_state(const CaseInputs& in) {
  waves::SeaState s;
  s.kind = in.sea_state.regular ? waves::SeaStateKind::regular : waves::SeaStateKind::irregular;
  s.hs_m = in.sea_state.hs_m;
  s.tp_s = in.sea_state.tp_s;
  s.gamma = in.sea_state.gamma;
  s.spreading_s = in.sea_state.spreading_s;
  s.height_m = in.sea_state.height_m;
  s.period_s = in.sea_state.period_s;
  s.heading_deg = in.heading_deg;
  return s;
}

// waves::elevation_phase on the sea's components: moves a transfer's phase reference to the point (x, y) of W.
Eigen::MatrixXcd phase_shift(const waves::WaveDiscretisation& d, double x_W_m, double y_W_m) {
  Eigen::MatrixXcd shift(d.omega_rad_s.size(), d.beta_rad.size());
  for (Eigen::Index i = 0; i < shift.rows(); ++i) {
    for (Eigen::Index j = 0; j < shift.cols(); ++j) {
      shift(i, j) = waves::elevation_phase(d.k_rad_m[i], d.beta_rad[j], x_W_m, y_W_m);
    }
  }
  return shift;
}

// Discretises the case's sea and puts the excitation, elevation and drift coefficients on its components.
void build_wave_transfers(const CaseInputs& inputs, const hydro::BodyHydro& body, ModelData& m) {
  const VesselSpec& vessel = inputs.vessel;
  const waves::SeaState sea = wave_sea_state(inputs);
  waves::validate(sea);
  waves::WaveSettings settings{inputs.waves.energy_cut, inputs.waves.directions, inputs.waves.random_amplitudes};
  if (inputs.waves.cap_at_database && !body.omega_rad_s.empty()) {
    settings.omega_max_rad_s = body.omega_rad_s.back();
  }
  if (!waves::is_long_crested(sea)) {
    waves::validate(settings);
  }
  const waves::Water water{inputs.site.water_depth_m, inputs.site.gravity_m_s2};
  m.discretisation = waves::discretise(sea, settings, water, m.grid);
  const waves::WaveDiscretisation& d = m.discretisation;
  const auto n_w = d.omega_rad_s.size();
  const auto n_b = d.beta_rad.size();
  const std::span<const double> omega(d.omega_rad_s.data(), static_cast<std::size_t>(n_w));
  const std::span<const double> beta(d.beta_rad.data(), static_cast<std::size_t>(n_b));
  hydro::ExcitationOptions x_options;
  x_options.port_starboard_symmetric = vessel.hydro.port_starboard_symmetric;
  Eigen::Matrix<std::complex<double>, 6, Eigen::Dynamic> X;
  try {
    X = hydro::excitation_coefficients(body, omega, beta, x_options);
  } catch (const std::out_of_range& e) {
    // The advice depends on what left the database: the components' frequencies or their headings.
    const bool frequencies_inside = !body.omega_rad_s.empty() && d.omega_rad_s.minCoeff() >= body.omega_rad_s.front() &&
                                    d.omega_rad_s.maxCoeff() <= body.omega_rad_s.back();
    const std::string advice = frequencies_inside
                                   ? "compute the database at the missing headings (or narrow the spreading)"
                                   : "raise waves.energy_cut or extend the database's periods";
    throw std::invalid_argument("model: the sea state's wave components (" + std::to_string(d.omega_rad_s.minCoeff()) +
                                " .. " + std::to_string(d.omega_rad_s.maxCoeff()) + " rad/s) leave the database " +
                                body.source + ": " + e.what() + "; " + advice);
  }
  // The database's phases refer to its origin, at O's horizontal position less the body offset.
  const Eigen::Vector3d offset = body.geometry ? body.geometry->position_m : Eigen::Vector3d::Zero();
  const Eigen::MatrixXcd shift_db = phase_shift(d, m.p_WO_hs_W_m.x() - offset.x(), m.p_WO_hs_W_m.y() - offset.y());
  m.transfers.assign(kWaveSignals, Eigen::MatrixXcd(n_w, n_b));
  for (Eigen::Index i = 0; i < n_w; ++i) {
    for (Eigen::Index j = 0; j < n_b; ++j) {
      for (int dof = 0; dof < 6; ++dof) {
        m.transfers[static_cast<std::size_t>(dof)](i, j) = X(dof, i * n_b + j) * shift_db(i, j);
      }
    }
  }
  m.transfers[kElevationSignal] = phase_shift(d, m.equilibrium.p_WF_W_m.x(), m.equilibrium.p_WF_W_m.y());
  if (!vessel.hydro.drift_prefix.empty()) {
    hydro::WamitReadOptions read_options;
    read_options.rho_kg_m3 = inputs.site.water_density_kg_m3;
    read_options.allow_missing_infinite_frequency = true;
    const hydro::HydroDatabase drift_db = hydro::read_wamit(vessel.hydro.drift_prefix.string(), read_options);
    const hydro::BodyHydro drift_body = hydro::select_body(drift_db, vessel.hydro.body_index - 1);
    for (auto& D : m.drift_coefficient) {
      D.resize(n_w, n_b);
    }
    for (Eigen::Index i = 0; i < n_w; ++i) {
      for (Eigen::Index j = 0; j < n_b; ++j) {
        const hydro::Vector6d D = hydro::drift_coefficient(drift_body, d.omega_rad_s[i], d.beta_rad[j],
                                                           vessel.hydro.port_starboard_symmetric);
        for (int dof = 0; dof < 6; ++dof) {
          m.drift_coefficient[static_cast<std::size_t>(dof)](i, j) = D[dof];
        }
      }
    }
  }
}

// Names mode pair (I, J) at frequency W, e.g. "roll-sway at 2.15 rad/s".
std::string pair_at(int i, int j, double w) {
  return std::string(hydro::dof_name(i)) + "-" + hydro::dof_name(j) + " at " + std::to_string(w) + " rad/s";
}

// The radiation model against the database over the sea state's band, about G on the free DOFs:
// recorded in M, refused above kMaxRadiationMismatch.
void check_radiation(const hydro::RadiationData& radiation, const RadiationModel& model, ModelData& m) {
  RadiationFidelity& f = m.radiation_fidelity;
  f.lo_rad_s = m.discretisation.omega_rad_s.minCoeff();
  f.hi_rad_s = m.discretisation.omega_rad_s.maxCoeff();
  f.added_mass_inf_fitted = m.inputs.vessel.hydro.ogilvie_infinite_frequency;
  f.added_mass_inf_fitted_O = model.added_mass_inf_fit.added_mass_inf;
  if (model.added_mass_inf_fit.file_minus_fit) f.added_mass_inf_file_minus_fit = *model.added_mass_inf_fit.file_minus_fit;
  const hydro::RadiationMismatch e = hydro::radiation_mismatch(radiation, model.transfer(), m.A_inf_O, f.lo_rad_s,
                                                               f.hi_rad_s, hydro::motion_transform_to_O(m.p_OG_B_m));
  for (int i = 0; i < 6; ++i) {
    for (int j = 0; j < 6; ++j) {
      if (!m.free[static_cast<std::size_t>(i)] || !m.free[static_cast<std::size_t>(j)]) continue;
      if (j >= i) {
        f.pairs.push_back({i, j, e.added_mass(i, j), e.added_mass_at_rad_s(i, j), e.damping(i, j), e.damping_at_rad_s(i, j)});
      }
      if (e.added_mass(i, j) > f.added_mass) {
        f.added_mass = e.added_mass(i, j);
        f.added_mass_pair = pair_at(i, j, e.added_mass_at_rad_s(i, j));
      }
      if (e.damping(i, j) > f.damping) {
        f.damping = e.damping(i, j);
        f.damping_pair = pair_at(i, j, e.damping_at_rad_s(i, j));
      }
    }
  }
  const auto refuse = [&](const char* what, double value, const std::string& pair) {
    bad_input(std::string("the radiation model's ") + what + " differs from the database " +
              m.inputs.vessel.hydro.prefix.string() + " by " + std::to_string(100.0 * value) + "% of its scale (" + pair +
              ", band " + std::to_string(f.lo_rad_s) + " .. " + std::to_string(f.hi_rad_s) +
              " rad/s, about G); allowed: <= " + std::to_string(100.0 * kMaxRadiationMismatch) +
              "% (check the database's frequency coverage, simulation.memory_s and vessel.hydro.infinite_frequency)");
  };
  if (f.added_mass > kMaxRadiationMismatch) refuse("added mass A(w)", f.added_mass, f.added_mass_pair);
  if (f.damping > kMaxRadiationMismatch) refuse("damping B(w)", f.damping, f.damping_pair);
}

}  // namespace

bool is_calm(const SeaStateSpec& sea_state) {
  return sea_state.regular ? sea_state.height_m == 0.0 : sea_state.hs_m == 0.0;
}

Model build_model(const CaseInputs& inputs, RadiationCache* radiation_cache) {
  validate_inputs(inputs);
  auto data = std::make_shared<ModelData>();
  ModelData& m = *data;
  m.inputs = inputs;
  const VesselSpec& vessel = inputs.vessel;
  const SimulationSpec& sim = inputs.simulation;
  m.dt_s = sim.dt_s;
  m.n_steps = std::lround((sim.ramp_s + sim.duration_s) / sim.dt_s);
  m.n_ramp_steps = std::lround(sim.ramp_s / sim.dt_s);
  for (int i = 0; i < 6; ++i) {
    m.free[static_cast<std::size_t>(i)] = vessel.free_dofs[static_cast<std::size_t>(i)];
  }

  // Hydrodynamic database of the vessel (with the pile's interaction when it was computed so).
  hydro::WamitReadOptions read_options;
  read_options.rho_kg_m3 = inputs.site.water_density_kg_m3;
  read_options.allow_missing_infinite_frequency = vessel.hydro.ogilvie_infinite_frequency;
  const std::string prefix = vessel.hydro.prefix.string();
  const hydro::HydroDatabase db = hydro::read_wamit(prefix, read_options);
  const int body0 = vessel.hydro.body_index - 1;
  if (body0 < 0 || body0 >= db.n_bodies) {
    bad_input("vessel.hydro.body_index = " + std::to_string(vessel.hydro.body_index) + "; " + prefix + " has " +
              std::to_string(db.n_bodies) + " bodies");
  }
  hydro::require_complete(db, body0, m.free);
  const hydro::BodyHydro body = hydro::select_body(db, body0);
  if (std::abs(body.g_m_s2 - inputs.site.gravity_m_s2) > 1e-3 * inputs.site.gravity_m_s2) {
    bad_input("site gravity " + std::to_string(inputs.site.gravity_m_s2) + " m/s^2 differs from the database's " +
              std::to_string(body.g_m_s2) + " m/s^2 (" + prefix + ".out)");
  }
  if (std::isfinite(body.depth_m) && std::isfinite(inputs.site.water_depth_m) &&
      std::abs(body.depth_m - inputs.site.water_depth_m) > 0.01 * inputs.site.water_depth_m) {
    bad_input("site water_depth_m = " + std::to_string(inputs.site.water_depth_m) + " differs from the database's " +
              std::to_string(body.depth_m) + " m (" + prefix + ".out)");
  }
  if (!body.restoring && !vessel.restoring.K33_N_m) {
    bad_input(prefix + ".hst is missing and no restoring overrides are given");
  }

  // Mass, added mass, restoring, damping.
  m.p_OG_B_m = vessel.mass.cog_B_m;
  m.M_rb_O = hydro::rigid_body_mass_matrix(vessel.mass.mass_kg, vessel.mass.cog_B_m, vessel.mass.inertia_G_kg_m2);
  hydro::RadiationData radiation = hydro::radiation_data(body);
  const RadiationKey radiation_key{prefix, vessel.hydro.body_index, inputs.site.water_density_kg_m3, sim.dt_s,
                                   sim.memory_s, sim.radiation == RadiationMethod::state_space};
  // The retardation functions and their time-domain model (the slow part: shared through the cache).
  const auto make_radiation = [&] {
    RadiationModel r;
    hydro::RetardationOptions k_options;
    k_options.dt_s = sim.dt_s;
    k_options.memory_s = sim.memory_s;
    r.K = hydro::retardation_functions(radiation, k_options);
    if (radiation_key.state_space) {
      r.state_space_fit = hydro::fit_state_space(r.K, hydro::StateSpaceFitOptions{});
      r.state_space = hydro::discretise(*r.state_space_fit, sim.dt_s);
    } else {
      r.convolution = hydro::make_convolution(r.K);
    }
    r.added_mass_inf_fit = hydro::fit_added_mass_inf(radiation, r.transfer(), r.K.memory_s);
    return r;
  };
  const std::shared_ptr<const RadiationModel> radiation_model =
      radiation_cache != nullptr ? radiation_cache->get(radiation_key, make_radiation)
                                 : std::make_shared<const RadiationModel>(make_radiation());
  const hydro::RetardationFunctions& K = radiation_model->K;
  m.A_inf_O = vessel.hydro.ogilvie_infinite_frequency ? Matrix6d(radiation_model->added_mass_inf_fit.added_mass_inf)
                                                       : Matrix6d(*body.added_mass_inf);
  for (int i = 0; i < 6; ++i) {
    if (m.free[static_cast<std::size_t>(i)] && K.decay_ratio(i, i) > kMaxRetardationDecayRatio) {
      bad_input(std::string("the retardation function of ") + hydro::dof_name(i) + " has not decayed within memory_s = " +
                std::to_string(sim.memory_s) + " s (tail/peak " + std::to_string(K.decay_ratio(i, i)) +
                "); allowed: <= " + std::to_string(kMaxRetardationDecayRatio) + ", increase simulation.memory_s");
    }
  }
  const Matrix6d M_tot_G = shift_matrix_O_to_G(m.M_rb_O + m.A_inf_O, m.p_OG_B_m);
  m.split = split_added_mass(M_tot_G, m.free);
  hydro::RestoringOverrides overrides;
  overrides.k33_N_m = vessel.restoring.K33_N_m;
  overrides.k44_Nm_rad = vessel.restoring.K44_N_m_rad;
  overrides.k55_Nm_rad = vessel.restoring.K55_N_m_rad;
  overrides.k35_N_rad = vessel.restoring.K35_N_rad;
  m.C_O = hydro::restoring_matrix(body.restoring, overrides);
  for (int i = 0; i < 6; ++i) {
    m.extra_damping.linear[i] = vessel.damping.linear[static_cast<std::size_t>(i)];
    m.extra_damping.quadratic[i] = vessel.damping.quadratic[static_cast<std::size_t>(i)];
  }
  m.state_space = radiation_model->state_space;
  m.convolution = radiation_model->convolution;

  // Propulsion, fender, landing.
  const double thrust_N = inputs.operation.thrust_fraction * vessel.propulsion.bollard_pull_N;
  m.propellers_B_m = vessel.propulsion.propeller_positions_B_m;
  m.thrust_per_propeller_N = m.propellers_B_m.empty() ? 0.0 : thrust_N / static_cast<double>(m.propellers_B_m.size());
  m.p_OF_B_m = vessel.fender.position_B_m;
  m.fender_length_m = vessel.fender.width_m;
  const LandingSpec& landing = inputs.landing;
  if (landing.contact_enabled) {
    for (double side : {-1.0, 1.0}) {
      m.tubes.push_back(TubeGeometry{landing.tube_x_W_m, 0.5 * side * landing.tube_spacing_m, landing.tube_bottom_z_W_m,
                                     landing.tube_top_z_W_m, 0.5 * landing.tube_diameter_m});
    }
  }
  m.friction = contact::FrictionLaw{landing.contact.mu_static, landing.contact.mu_dynamic, landing.contact.stick_speed_m_s};
  contact::validate(m.friction);
  if (landing.contact.model == ContactModel::compliant) {
    m.compliant.emplace(landing.contact.force_deflection_m_N, landing.contact.damping_N_s_m);
  }
  m.lateral_friction = m.free[1];

  // Static equilibrium; O's hydrostatic pose puts the surge origin at the equilibrium.
  EquilibriumInputs eq_in;
  eq_in.C_O = m.C_O;
  eq_in.free = m.free;
  eq_in.thrust_N = thrust_N;
  eq_in.propellers_B_m = m.propellers_B_m;
  eq_in.p_OF_B_m = m.p_OF_B_m;
  eq_in.fender_radius_m = vessel.fender.radius_m;
  eq_in.fender_length_m = vessel.fender.width_m;
  eq_in.tubes = m.tubes;
  eq_in.compliant = m.compliant;
  eq_in.z_O_hydrostatic_W_m = body.geometry ? body.geometry->position_m.z() : 0.0;
  eq_in.x_O_free_W_m = body.geometry ? body.geometry->position_m.x() : 0.0;
  m.equilibrium = solve_static_equilibrium(eq_in);
  m.p_WO_hs_W_m = Eigen::Vector3d(m.equilibrium.p_WO_W_m.x(), m.equilibrium.p_WO_W_m.y(), eq_in.z_O_hydrostatic_W_m);

  // Waves: components on the run's record grid, transfer coefficients at the mean position.
  m.grid = waves::make_record_grid(sim.ramp_s + sim.duration_s, sim.dt_s);
  m.calm = is_calm(inputs.sea_state);
  if (!m.calm) {
    build_wave_transfers(inputs, body, m);
    check_radiation(radiation, *radiation_model, m);
  }
  return Model(std::move(data));
}

}  // namespace ctvsim::engine
