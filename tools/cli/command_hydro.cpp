// `ctvsim hydro info|irf|rao`: inspects a hydrodynamic database (WAMIT files given by prefix).
#include <cctype>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <numbers>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <fmt/core.h>
#include <nlohmann/json.hpp>

#include "physics/hydro/damping.hpp"
#include "physics/hydro/database.hpp"
#include "physics/hydro/natural_frequency.hpp"
#include "physics/hydro/radiation_fit.hpp"
#include "physics/hydro/radiation_state_space.hpp"
#include "physics/hydro/rao.hpp"
#include "physics/hydro/restoring.hpp"
#include "physics/hydro/retardation.hpp"
#include "physics/hydro/rigid_body_mass.hpp"
#include "physics/hydro/wamit_reader.hpp"
#include "physics/waves/heading.hpp"
#include "tools/campaign/vessel_file.hpp"
#include "tools/cli/commands.hpp"
#include "tools/report/line_plot.hpp"
#include "tools/report/rao_plot.hpp"

namespace ctvsim::cli {
namespace {

using nlohmann::json;
constexpr double kPi = std::numbers::pi;

// The roll amplitude at which `hydro rao --vessel` linearises the vessel's quadratic roll damping by
// default: 3 deg, the Carbon Trust roll limit (an RMS), so the damping is that of a vessel working
// near the limit.
constexpr double kRollLinearisationAmplitude_deg = 3.0;

// Options shared by the three subcommands.
struct HydroArgs {
  std::string prefix;
  double rho_kg_m3 = 1025.0;
  std::optional<double> g_m_s2;
  int body = 1;
  std::string format;
  std::string plot;
  bool ogilvie = false;
  double dt_s = 0.05;
  double memory_s = 30.0;
  double mass_kg = 0.0;
  std::vector<double> cog_m;
  std::string lock_at = "cog";                                   // rao: the point whose DOFs --free-dofs frees
  std::vector<double> gyration_m;
  std::vector<int> free_dofs;
  std::vector<double> headings_deg;
  std::string plot_dof;
  std::optional<double> k33, k44, k55, k35;
  std::string vessel;                                            // rao: vessel file instead of the mass and restoring flags
  double roll_amplitude_deg = kRollLinearisationAmplitude_deg;   // rao --vessel: amplitude of the roll linearisation
};

// The database of ARGS and its selected body's view.
std::pair<hydro::HydroDatabase, hydro::BodyHydro> load(const HydroArgs& args) {
  hydro::WamitReadOptions opt;
  opt.rho_kg_m3 = args.rho_kg_m3;
  opt.g_m_s2 = args.g_m_s2;
  opt.allow_missing_infinite_frequency = args.ogilvie;
  hydro::HydroDatabase db = hydro::read_wamit(args.prefix, opt);
  hydro::BodyHydro body = hydro::select_body(db, args.body - 1);
  return {std::move(db), std::move(body)};
}

// A 6 x 6 matrix as nested JSON arrays (rows).
json matrix_json(const Eigen::MatrixXd& m) {
  json rows = json::array();
  for (Eigen::Index i = 0; i < m.rows(); ++i) {
    json row = json::array();
    for (Eigen::Index j = 0; j < m.cols(); ++j) row.push_back(m(i, j));
    rows.push_back(row);
  }
  return rows;
}

// A vector as a JSON array.
json vector_json(const Eigen::Vector3d& v) { return json::array({v.x(), v.y(), v.z()}); }

// Depth as JSON: a number, "infinite" or "unknown".
json depth_json(double depth_m) {
  if (std::isinf(depth_m)) return "infinite";
  if (std::isnan(depth_m)) return "unknown";
  return depth_m;
}

// The least-squares A_inf of BODY by Ogilvie's relation with the memory of ARGS.
hydro::AddedMassInfFit ogilvie(const hydro::BodyHydro& body, const HydroArgs& args) {
  const hydro::RadiationData data = hydro::radiation_data(body);
  hydro::RetardationOptions ro;
  ro.dt_s = 0.02;
  ro.memory_s = std::max(args.memory_s, 60.0);
  const hydro::RetardationFunctions k = hydro::retardation_functions(data, ro);
  return hydro::fit_added_mass_inf(data, hydro::retardation_transfer(k), k.memory_s);
}

// Prints the summary of the database: JSON with 6 x 6 arrays, or a table.
void run_info(const HydroArgs& args) {
  const auto [db, body] = load(args);
  json j;
  j["source"] = db.source;
  j["rho_kg_m3"] = db.rho_kg_m3;
  j["g_m_s2"] = db.g_m_s2;
  j["ulen_m"] = db.ulen_m;
  j["depth_m"] = depth_json(db.depth_m);
  j["n_bodies"] = db.n_bodies;
  j["body"] = args.body;
  j["omega_rad_s"] = db.omega_rad_s;
  json beta = json::array();
  for (double b : db.beta_rad) beta.push_back(b * 180.0 / kPi);
  j["beta_deg"] = beta;
  if (body.geometry) {
    j["position_m"] = vector_json(body.geometry->position_m);
    j["volume_m3"] = body.geometry->volume_m3;
    j["centre_of_buoyancy_m"] = vector_json(body.geometry->centre_of_buoyancy_m);
    j["centre_of_gravity_m"] = vector_json(body.geometry->centre_of_gravity_m);
  }
  j["restoring"] = body.restoring ? matrix_json(*body.restoring) : json(nullptr);
  j["added_mass_zero"] = body.added_mass_zero ? matrix_json(*body.added_mass_zero) : json(nullptr);
  if (body.added_mass_inf) {
    j["added_mass_inf"] = matrix_json(*body.added_mass_inf);
    j["added_mass_inf_source"] = "file (PER = 0)";
  }
  if (args.ogilvie || !body.added_mass_inf) {
    const auto e = ogilvie(body, args);
    j["added_mass_inf_ogilvie"] = matrix_json(e.added_mass_inf);
    j["added_mass_inf_ogilvie_spread"] = matrix_json(e.spread);
    if (!body.added_mass_inf) {
      j["added_mass_inf"] = j["added_mass_inf_ogilvie"];
      j["added_mass_inf_source"] = "Ogilvie";
    }
  }
  j["files"] = {{"radiation", db.radiation_file},
                {"excitation", db.excitation ? json(db.excitation->file) : json(nullptr)},
                {"restoring", db.restoring ? json(db.restoring_file) : json(nullptr)},
                {"drift", db.drift ? json(db.drift->file) : json(nullptr)}};
  if (args.format == "json") {
    std::printf("%s\n", j.dump(2).c_str());
    return;
  }
  std::string out = fmt::format("database   {}\nrho        {} kg/m^3\ng          {} m/s^2\nULEN       {} m\n", db.source,
                                db.rho_kg_m3, db.g_m_s2, db.ulen_m);
  out += fmt::format("depth      {}\nbodies     {} (showing body {})\n", j["depth_m"].dump(), db.n_bodies, args.body);
  out += fmt::format("omega      {} frequencies, {:.4f} .. {:.4f} rad/s\n", db.omega_rad_s.size(),
                     db.omega_rad_s.front(), db.omega_rad_s.back());
  out += fmt::format("headings   {} deg\n", beta.dump());
  if (body.geometry) {
    out += fmt::format("volume     {:.6g} m^3, CoB {}, CoG {} m\n", body.geometry->volume_m3,
                       j["centre_of_buoyancy_m"].dump(), j["centre_of_gravity_m"].dump());
  }
  const auto table = [&](const char* name, const std::optional<hydro::Matrix6d>& m) {
    out += fmt::format("{}\n", name);
    if (!m) {
      out += "  (absent)\n";
      return;
    }
    for (int r = 0; r < 6; ++r) {
      out += " ";
      for (int c = 0; c < 6; ++c) out += fmt::format(" {:12.5g}", (*m)(r, c));
      out += "\n";
    }
  };
  table("restoring C (N/m, N, N m/rad)", body.restoring);
  table("added mass A(0) (kg, kg m, kg m^2)", body.added_mass_zero);
  table("added mass A(inf) (kg, kg m, kg m^2)", body.added_mass_inf);
  std::fputs(out.c_str(), stdout);
}

// The stem of the plot files FILE asks for: FILE without a .png or .svg extension (both are written).
std::filesystem::path plot_stem(const std::string& file) {
  std::filesystem::path stem(file);
  if (stem.extension() == ".png" || stem.extension() == ".svg") {
    stem.replace_extension();
  }
  return stem;
}

// Prints K_ij(t) of the body's significant pairs beside the fitted state-space response, as CSV.
void run_irf(const HydroArgs& args) {
  const auto [db, body] = load(args);
  hydro::RadiationData data = hydro::radiation_data(body);
  hydro::RetardationOptions ro;
  ro.dt_s = args.dt_s;
  ro.memory_s = args.memory_s;
  const hydro::RetardationFunctions k = hydro::retardation_functions(data, ro);
  const hydro::StateSpaceFit fit = hydro::fit_state_space(k, {});
  std::string out = "t_s";
  for (const auto& p : fit.pairs) out += fmt::format(",K{}{},K{}{}_fit", p.i + 1, p.j + 1, p.i + 1, p.j + 1);
  out += "\n";
  // Diagonal pairs normalised by K_ii(0) so that all fit on one panel: data solid, fit dashed.
  report::LinePanel panel;
  panel.x_label = "time t [s]";
  panel.y_label = "K_ii(t) / K_ii(0)";
  for (const auto& p : fit.pairs) {
    if (p.i != p.j) continue;
    const report::Rgb colour = report::series_colour(panel.series.size() / 2);
    panel.series.push_back({fmt::format("K{}{}", p.i + 1, p.j + 1), {}, {}, colour, 1.5, false});
    panel.series.push_back({fmt::format("K{}{} fit", p.i + 1, p.j + 1), {}, {}, colour, 1.5, true});
  }
  for (int s = 0; s < k.n_samples(); ++s) {
    const double t = s * k.dt_s;
    out += fmt::format("{:.4f}", t);
    std::size_t d = 0;
    for (const auto& p : fit.pairs) {
      const double kv = k.at(s, p.i, p.j), fv = hydro::fitted_retardation(p, t);
      out += fmt::format(",{:.8g},{:.8g}", kv, fv);
      if (p.i == p.j) {
        const double scale = std::abs(k.at(0, p.i, p.j)) > 0.0 ? std::abs(k.at(0, p.i, p.j)) : 1.0;
        panel.series[d].x.push_back(t);
        panel.series[d].y.push_back(kv / scale);
        panel.series[d + 1].x.push_back(t);
        panel.series[d + 1].y.push_back(fv / scale);
        d += 2;
      }
    }
    out += "\n";
  }
  std::fputs(out.c_str(), stdout);
  for (const auto& p : fit.pairs) {
    std::fprintf(stderr, "K%d%d: order %d, relative RMS fit error %.2e, decay ratio %.1e, tail ratio %.2f\n", p.i + 1,
                 p.j + 1, p.order, p.relative_rms_error, k.decay_ratio(p.i, p.j), k.tail_ratio(p.i, p.j));
  }
  std::fprintf(stderr, "largest pole real part %.3e 1/s (stable: < 0)\n", hydro::max_pole_real_part(fit));
  if (!args.plot.empty()) {
    report::LineFigure figure;
    figure.title = fmt::format("{} body {}: K_ii(t) / K_ii(0), data and state-space fit", db.source, args.body);
    figure.panels = {panel};
    report::write_line_figure(figure, plot_stem(args.plot));
  }
}

// The RAOs of the free DOFs at one wave heading.
struct HeadingRaos {
  double heading_deg = 0.0;          // waves coming from, relative to the bow, deg, wrapped to [0, 360)
  double beta_rad = 0.0;             // WAMIT propagation angle, rad
  std::vector<hydro::Vector6cd> x;   // per database frequency: complex amplitude per unit wave amplitude (m/m, rad/m)
};

// The legend text of a heading: "heading 90 deg (beam)"; head, beam and following seas named.
std::string heading_label(double heading_deg) {
  const auto at = [heading_deg](double h) { return std::abs(heading_deg - h) < 1e-9; };
  std::string label = fmt::format("heading {:g} deg", heading_deg);
  if (at(0.0)) label += " (head)";
  if (at(90.0) || at(270.0)) label += " (beam)";
  if (at(180.0)) label += " (following)";
  return label;
}

// "heading 0 deg" or "headings 0, 45, 90 deg" for the figure titles.
std::string headings_text(const std::vector<HeadingRaos>& raos) {
  std::string list;
  for (const auto& r : raos) list += fmt::format("{}{:g}", list.empty() ? "" : ", ", r.heading_deg);
  return fmt::format("{} {} deg", raos.size() > 1 ? "headings" : "heading", list);
}

// "14 m depth", "infinite depth" or nothing (depth unknown), for the figure titles.
std::string depth_text(double depth_m) {
  if (std::isinf(depth_m)) return ", infinite depth";
  if (std::isnan(depth_m)) return "";
  return fmt::format(", {:g} m depth", depth_m);
}

// The 0-based index of the DOF named NAME ("surge" .. "yaw").
int dof_index(const std::string& name) {
  for (int d = 0; d < hydro::kDofCount; ++d) {
    if (name == hydro::dof_name(d)) return d;
  }
  throw std::invalid_argument("unknown DOF '" + name + "' (surge, sway, heave, roll, pitch or yaw)");
}

// The amplitude and phase of the free DOFs of X as JSON: {"heave": {"amplitude_m_per_m": [...], "phase_deg": [...]}, ...}.
json rao_json(const std::vector<hydro::Vector6cd>& x, const hydro::DofMask& free) {
  json dofs;
  for (int d = 0; d < hydro::kDofCount; ++d) {
    if (!free[static_cast<std::size_t>(d)]) continue;
    json amp = json::array(), ph = json::array();
    for (const auto& v : x) {
      amp.push_back(std::abs(v(d)));
      ph.push_back(std::arg(v(d)) * 180.0 / kPi);
    }
    dofs[hydro::dof_name(d)] = {{std::string("amplitude_") + (d < 3 ? "m_per_m" : "rad_per_m"), amp}, {"phase_deg", ph}};
  }
  return dofs;
}

// The RAO curves of DOF D, one per heading; rotations in deg/m as the paper's Figure 6.
std::vector<report::RaoCurve> rao_curves(const std::vector<HeadingRaos>& raos, const std::vector<double>& omega_rad_s, int d) {
  const double to_display = d < 3 ? 1.0 : 180.0 / kPi;
  std::vector<report::RaoCurve> curves;
  for (const auto& r : raos) {
    report::RaoCurve curve{heading_label(r.heading_deg), omega_rad_s, {}, {}};
    for (const auto& v : r.x) {
      curve.amplitude.push_back(std::abs(v(d)) * to_display);
      curve.phase_deg.push_back(std::arg(v(d)) * 180.0 / kPi);
    }
    curves.push_back(std::move(curve));
  }
  return curves;
}

// The flags of ARGS that give the vessel's mass, centre of gravity, gyration or restoring, comma-separated.
std::string vessel_flags_given(const HydroArgs& args) {
  std::string given;
  const auto add = [&given](bool present, const char* flag) {
    if (present) given += (given.empty() ? "" : ", ") + std::string(flag);
  };
  add(args.mass_kg > 0.0, "--mass-kg");
  add(!args.cog_m.empty(), "--cog-m");
  add(!args.gyration_m.empty(), "--gyration-m");
  add(args.k33.has_value(), "--k33");
  add(args.k44.has_value(), "--k44");
  add(args.k55.has_value(), "--k55");
  add(args.k35.has_value(), "--k35");
  return given;
}

// How the vessel file's roll damping entered the RAOs.
struct RollDampingUsed {
  double quadratic_N_m_s2_rad2 = 0.0;  // b2 of the file
  double linear_N_m_s_rad = 0.0;        // b1 of the file
  double omega_rad_s = 0.0;             // frequency of the linearisation (the roll natural frequency)
  double amplitude_deg = 0.0;           // roll amplitude of the linearisation
  double equivalent_N_m_s_rad = 0.0;    // b1 + 8 / (3 pi) omega X b2, added to B44
};

// The system of a vessel file: its mass about G, restoring overrides on BODY's hydrostatics, and its
// extra damping linearised (linear terms as they are; roll's quadratic term at the roll natural
// frequency and ARGS.roll_amplitude_deg). Throws for a quadratic term on any other DOF.
hydro::RaoSystem vessel_system(const HydroArgs& args, const hydro::BodyHydro& body, RollDampingUsed& roll) {
  engine::SiteSpec site;
  site.water_density_kg_m3 = args.rho_kg_m3;
  if (args.g_m_s2) site.gravity_m_s2 = *args.g_m_s2;
  const engine::VesselSpec vessel = campaign::load_vessel_file(args.vessel, site);
  constexpr int kRoll = static_cast<int>(engine::Dof::roll);
  hydro::RaoSystem sys;
  sys.mass = hydro::rigid_body_mass_matrix(vessel.mass.mass_kg, vessel.mass.cog_B_m, vessel.mass.inertia_G_kg_m2);
  const hydro::RestoringOverrides ov{vessel.restoring.K33_N_m, vessel.restoring.K44_N_m_rad,
                                     vessel.restoring.K55_N_m_rad, vessel.restoring.K35_N_rad};
  sys.restoring = hydro::restoring_matrix(body.restoring, ov);
  sys.lock_point_m = args.lock_at == "cog" ? vessel.mass.cog_B_m : Eigen::Vector3d::Zero();
  for (int d = 0; d < 6; ++d) {
    const auto i = static_cast<std::size_t>(d);
    sys.extra_linear_damping(d, d) = vessel.damping.linear[i];
    if (d != kRoll && vessel.damping.quadratic[i] != 0.0) {
      throw std::invalid_argument(fmt::format("--vessel {}: damping.quadratic.{} = {:g}: hydro rao linearises the roll's "
                                              "quadratic damping only", args.vessel, hydro::dof_name(d),
                                              vessel.damping.quadratic[i]));
    }
  }
  roll.quadratic_N_m_s2_rad2 = vessel.damping.quadratic[kRoll];
  roll.linear_N_m_s_rad = vessel.damping.linear[kRoll];
  roll.amplitude_deg = args.roll_amplitude_deg;
  roll.equivalent_N_m_s_rad = roll.linear_N_m_s_rad;
  if (roll.quadratic_N_m_s2_rad2 != 0.0) {
    hydro::DofMask free{false, false, false, false, false, false};
    for (int d : args.free_dofs) {
      if (d >= 1 && d <= 6) free[static_cast<std::size_t>(d - 1)] = true;
    }
    const auto wn = hydro::natural_frequencies(body, sys.mass, sys.restoring, free, sys.lock_point_m);
    if (!free[kRoll] || !wn[kRoll]) {
      throw std::invalid_argument(fmt::format("--vessel {}: the roll damping is quadratic and is linearised at the roll "
                                              "natural frequency, which {}", args.vessel,
                                              free[kRoll] ? "lies outside the database's frequencies" : "needs roll free (--free-dofs 4)"));
    }
    roll.omega_rad_s = *wn[kRoll];
    roll.equivalent_N_m_s_rad += hydro::equivalent_linear_damping(roll.quadratic_N_m_s2_rad2, roll.omega_rad_s, roll.amplitude_deg * kPi / 180.0);
    sys.extra_linear_damping(kRoll, kRoll) = roll.equivalent_N_m_s_rad;
  }
  return sys;
}

// The system of the flags --mass-kg, --cog-m, --gyration-m and --k33 .. --k35 (no extra damping).
hydro::RaoSystem flag_system(const HydroArgs& args, const hydro::BodyHydro& body) {
  if (args.mass_kg <= 0.0 || args.cog_m.size() != 3 || args.gyration_m.size() != 3) {
    throw std::invalid_argument("give --vessel FILE, or --mass-kg, --cog-m x,y,z and --gyration-m rxx,ryy,rzz");
  }
  hydro::RaoSystem sys;
  sys.mass = hydro::rigid_body_mass_matrix(args.mass_kg, Eigen::Vector3d(args.cog_m[0], args.cog_m[1], args.cog_m[2]),
                                           Eigen::Vector3d(args.gyration_m[0], args.gyration_m[1], args.gyration_m[2]));
  hydro::RestoringOverrides ov{args.k33, args.k44, args.k55, args.k35};
  sys.restoring = hydro::restoring_matrix(body.restoring, ov);
  sys.lock_point_m = args.lock_at == "cog" ? Eigen::Vector3d(args.cog_m[0], args.cog_m[1], args.cog_m[2])
                                           : Eigen::Vector3d::Zero();
  return sys;
}

// Prints the RAOs of the free DOFs (amplitude and phase) at each heading asked for and their natural frequencies.
void run_rao(const HydroArgs& args) {
  if (!args.vessel.empty() && !vessel_flags_given(args).empty()) {
    throw std::invalid_argument("--vessel and " + vessel_flags_given(args) +
                                " both give the vessel's mass or restoring: use the file or the flags, not both");
  }
  const auto [db, body] = load(args);
  std::optional<RollDampingUsed> roll;
  hydro::RaoSystem sys;
  if (args.vessel.empty()) {
    sys = flag_system(args, body);
  } else {
    roll.emplace();
    sys = vessel_system(args, body, *roll);
  }
  sys.free = {false, false, false, false, false, false};
  for (int d : args.free_dofs) {
    if (d < 1 || d > 6) throw std::invalid_argument("--free-dofs: DOF " + std::to_string(d) + " outside 1..6");
    sys.free[static_cast<std::size_t>(d - 1)] = true;
  }
  const int plot_dof = args.plot_dof.empty() ? -1 : dof_index(args.plot_dof);  // -1: every free DOF
  if (plot_dof >= 0 && !sys.free[static_cast<std::size_t>(plot_dof)]) {
    throw std::invalid_argument("--plot-dof " + args.plot_dof + " is not among the free DOFs (--free-dofs)");
  }
  hydro::require_complete(db, args.body - 1, sys.free);
  // Each heading as given, wrapped to [0, 360) deg in degrees (so 45 prints as 45), and its propagation angle.
  std::vector<std::pair<double, double>> headings;
  for (double h : args.headings_deg) {
    try {
      const double beta = waves::propagation_angle_rad(h);
      double wrapped = std::fmod(h, 360.0) + 0.0;
      if (wrapped < 0.0) wrapped += 360.0;
      headings.emplace_back(wrapped < 360.0 ? wrapped : 0.0, beta);
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument(fmt::format("--heading {}: {}", h, e.what()));
    }
  }
  if (headings.empty()) headings.emplace_back(waves::heading_deg_from_propagation(body.beta_rad.front()), body.beta_rad.front());
  std::vector<HeadingRaos> raos;
  for (const auto& [heading, beta] : headings) {
    for (const auto& r : raos) {
      if (std::abs(r.heading_deg - heading) < 1e-9) {
        throw std::invalid_argument(fmt::format("--heading {:g} deg given twice (headings wrap at 360 deg)", heading));
      }
    }
    try {
      raos.push_back({heading, beta, hydro::response_amplitude_operators(body, sys, beta)});
    } catch (const std::out_of_range& e) {
      throw std::invalid_argument(fmt::format("--heading {:g}: {}", heading, e.what()));
    }
  }
  const auto wn = hydro::natural_frequencies(body, sys.mass, sys.restoring, sys.free, sys.lock_point_m);
  const bool several = raos.size() > 1;
  if (args.format == "json") {
    // One heading: its RAOs at the top level; several: one object per heading in "headings".
    json j;
    j["source"] = db.source;
    j["body"] = args.body;
    j["lock_point_m"] = vector_json(sys.lock_point_m);
    if (roll) {
      j["vessel"] = {{"file", args.vessel},
                     {"roll_damping", {{"linear_N_m_s_rad", roll->linear_N_m_s_rad},
                                       {"quadratic_N_m_s2_rad2", roll->quadratic_N_m_s2_rad2},
                                       {"linearised_at_omega_rad_s", roll->quadratic_N_m_s2_rad2 != 0.0 ? json(roll->omega_rad_s) : json(nullptr)},
                                       {"linearised_at_amplitude_deg", roll->quadratic_N_m_s2_rad2 != 0.0 ? json(roll->amplitude_deg) : json(nullptr)},
                                       {"equivalent_linear_N_m_s_rad", roll->equivalent_N_m_s_rad}}}};
    }
    if (!several) {
      j["heading_deg"] = raos.front().heading_deg;
      j["beta_deg"] = raos.front().beta_rad * 180.0 / kPi;
    }
    j["omega_rad_s"] = body.omega_rad_s;
    if (several) {
      json headings = json::array();
      for (const auto& r : raos) {
        headings.push_back({{"heading_deg", r.heading_deg}, {"beta_deg", r.beta_rad * 180.0 / kPi}, {"rao", rao_json(r.x, sys.free)}});
      }
      j["headings"] = headings;
    } else {
      j["rao"] = rao_json(raos.front().x, sys.free);
    }
    json nat;
    for (int d = 0; d < 6; ++d) {
      if (!sys.free[static_cast<std::size_t>(d)]) continue;
      const auto& w = wn[static_cast<std::size_t>(d)];
      nat[hydro::dof_name(d)] = w ? json{{"omega_rad_s", *w}, {"period_s", 2.0 * kPi / *w}} : json(nullptr);
    }
    j["natural_frequency"] = nat;
    std::printf("%s\n", j.dump(2).c_str());
  } else {
    // One heading: one row per frequency; several: a leading heading_deg column, the headings one after the other.
    const auto unit = [](int d) { return d < 3 ? "m_per_m" : "rad_per_m"; };
    std::string out = several ? "heading_deg,omega_rad_s,period_s" : "omega_rad_s,period_s";
    for (int d = 0; d < 6; ++d) {
      if (sys.free[static_cast<std::size_t>(d)]) out += fmt::format(",{}_amp_{},{}_phase_deg", hydro::dof_name(d), unit(d), hydro::dof_name(d));
    }
    out += "\n";
    for (const auto& r : raos) {
      for (std::size_t k = 0; k < r.x.size(); ++k) {
        if (several) out += fmt::format("{:.6g},", r.heading_deg);
        out += fmt::format("{:.6g},{:.6g}", body.omega_rad_s[k], 2.0 * kPi / body.omega_rad_s[k]);
        for (int d = 0; d < 6; ++d) {
          if (sys.free[static_cast<std::size_t>(d)]) out += fmt::format(",{:.6g},{:.5g}", std::abs(r.x[k](d)), std::arg(r.x[k](d)) * 180.0 / kPi);
        }
        out += "\n";
      }
    }
    std::fputs(out.c_str(), stdout);
    if (roll && roll->quadratic_N_m_s2_rad2 != 0.0) {
      std::fprintf(stderr, "roll damping %g N m s^2/rad^2 linearised at %.4f rad/s and %g deg: %g N m s/rad\n", roll->quadratic_N_m_s2_rad2,
                   roll->omega_rad_s, roll->amplitude_deg, roll->equivalent_N_m_s_rad);
    }
    for (int d = 0; d < 6; ++d) {
      const auto& w = wn[static_cast<std::size_t>(d)];
      if (sys.free[static_cast<std::size_t>(d)]) {
        if (w) std::fprintf(stderr, "%s natural frequency %.4f rad/s (period %.3f s)\n", hydro::dof_name(d), *w, 2.0 * kPi / *w);
        else std::fprintf(stderr, "%s: no natural frequency in the database range\n", hydro::dof_name(d));
      }
    }
  }
  if (!args.plot.empty()) {
    const std::string name = std::filesystem::path(db.source).filename().string() +
                             (db.n_bodies > 1 ? fmt::format(" body {}", args.body) : std::string());
    const auto amplitude_label = [](int d) { return fmt::format("{} [{}]", hydro::dof_name(d), d < 3 ? "m/m" : "deg/m"); };
    report::LineFigure figure;
    if (plot_dof >= 0) {
      // The paper's Figure 5 or 6: one DOF, amplitude above phase, one curve per heading.
      std::string dof = hydro::dof_name(plot_dof);
      dof[0] = static_cast<char>(std::toupper(static_cast<unsigned char>(dof[0])));
      figure = report::rao_figure(fmt::format("{} RAO of {}{}", dof, name, depth_text(db.depth_m)), amplitude_label(plot_dof),
                                  rao_curves(raos, body.omega_rad_s, plot_dof), wn[static_cast<std::size_t>(plot_dof)]);
    } else {
      // One row per free DOF (report::rao_figure: amplitude and phase, the natural frequency marked).
      figure.title = fmt::format("{}: RAOs, {}{}", name, headings_text(raos), depth_text(db.depth_m));
      figure.columns = 2;
      figure.shared_legend = true;
      figure.panel_height_px = 260.0;
      for (int d = 0; d < 6; ++d) {
        if (!sys.free[static_cast<std::size_t>(d)]) continue;
        report::LineFigure dof =
            report::rao_figure("", amplitude_label(d), rao_curves(raos, body.omega_rad_s, d), wn[static_cast<std::size_t>(d)]);
        dof.panels[0].title = fmt::format("{}: amplitude", hydro::dof_name(d));
        dof.panels[1].title = fmt::format("{}: phase", hydro::dof_name(d));
        figure.panels.insert(figure.panels.end(), dof.panels.begin(), dof.panels.end());
      }
    }
    report::write_line_figure(figure, plot_stem(args.plot));
  }
}

// Runs WHAT with ARGS, turning bad input into exit code 2 with the message on stderr.
void guarded(const char* what, void (*run)(const HydroArgs&), const HydroArgs& args, int& exit_code) {
  try {
    run(args);
    exit_code = kExitDone;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "ctvsim hydro %s: %s\n", what, e.what());
    exit_code = kExitBadInput;
  }
}

// The options every subcommand has.
void add_common(CLI::App* sub, HydroArgs& args) {
  sub->add_option("PREFIX", args.prefix, "WAMIT path prefix (PREFIX.1, .3, .hst, .out, ...)")->required();
  sub->add_option("--rho", args.rho_kg_m3, "Water density, kg/m^3 (default 1025)")->check(CLI::PositiveNumber);
  sub->add_option("--g", args.g_m_s2, "Gravity for dimensionalising, m/s^2 (default: the .out's)")->check(CLI::PositiveNumber);
  sub->add_option("--body", args.body, "Body number, 1-based (default 1)")->check(CLI::PositiveNumber);
}

}  // namespace

void add_hydro_command(CLI::App& app, int& exit_code) {
  auto* cmd = app.add_subcommand("hydro", "inspects a hydrodynamic database");
  cmd->require_subcommand(1);
  static HydroArgs info_args, irf_args, rao_args;

  auto* info = cmd->add_subcommand("info", "frequencies, headings, depth, volume, C, A(0), A(inf), dimensional");
  add_common(info, info_args);
  info->add_option("--format", info_args.format, "json or table")->required()->check(CLI::IsMember({"json", "table"}));
  info->add_flag("--ogilvie", info_args.ogilvie, "Also give A(inf) from Ogilvie's relation (and accept files without PER = 0)");
  info->callback([&exit_code] { guarded("info", run_info, info_args, exit_code); });

  auto* irf = cmd->add_subcommand("irf", "retardation functions K_ij(t) and the fitted state-space response");
  add_common(irf, irf_args);
  irf->add_option("--format", irf_args.format, "csv")->required()->check(CLI::IsMember({"csv"}));
  irf->add_option("--plot", irf_args.plot, "Plot of the diagonal K_ii(t): FILE.png and FILE.svg (a .png or .svg extension given is dropped)");
  irf->add_option("--dt", irf_args.dt_s, "Sample interval, s (default 0.05)")->check(CLI::PositiveNumber);
  irf->add_option("--memory", irf_args.memory_s, "Memory, s (default 30)")->check(CLI::PositiveNumber);
  irf->add_flag("--ogilvie", irf_args.ogilvie, "Accept files without PER = 0 rows");
  irf->callback([&exit_code] { guarded("irf", run_irf, irf_args, exit_code); });

  auto* rao = cmd->add_subcommand("rao", "frequency-domain RAOs of the free DOFs and their natural frequencies");
  add_common(rao, rao_args);
  auto* vessel = rao->add_option(
      "--vessel", rao_args.vessel,
      "Vessel file (ctvsim.vessel/1): mass, centre of gravity, inertia, restoring and extra damping instead of "
      "--mass-kg, --cog-m, --gyration-m and --k33..--k35 (not both). Linear damping is added to B(w); the quadratic "
      "roll damping b2 |v| v is linearised by equal energy per cycle, b_eq = 8/(3 pi) omega X b2, at the roll "
      "natural frequency omega and the amplitude X of --roll-amplitude-deg");
  vessel->check(CLI::ExistingFile);
  rao->add_option("--roll-amplitude-deg", rao_args.roll_amplitude_deg,
                  "With --vessel: roll amplitude X of the damping linearisation, deg (default: the Carbon Trust roll limit)")
      ->check(CLI::PositiveNumber)
      ->capture_default_str()
      ->needs(vessel);
  rao->add_option("--mass-kg", rao_args.mass_kg, "Vessel mass, kg (or --vessel)")->check(CLI::PositiveNumber);
  rao->add_option("--cog-m", rao_args.cog_m, "Centre of gravity x,y,z in the body frame, m (or --vessel)")->delimiter(',')->expected(3);
  rao->add_option("--gyration-m", rao_args.gyration_m, "Radii of gyration rxx,ryy,rzz about G, m (or --vessel)")->delimiter(',')->expected(3);
  rao->add_option("--free-dofs", rao_args.free_dofs, "Free DOFs, 1..6 (e.g. 1,3,4,5)")->required()->delimiter(',');
  rao->add_option("--lock-at", rao_args.lock_at,
                  "Point whose DOFs --free-dofs frees and the others lock: cog (G, as the engine; default) or origin "
                  "(the database reference O); the RAOs are O's motion")
      ->check(CLI::IsMember({"cog", "origin"}));
  rao->add_option("--heading", rao_args.headings_deg,
                  "Wave heading, deg, coming from, 0 = head seas; repeat or comma-separate for several (default: the database's first)")
      ->delimiter(',');
  rao->add_option("--k33", rao_args.k33, "Heave restoring override, N/m");
  rao->add_option("--k44", rao_args.k44, "Roll restoring override, N m/rad");
  rao->add_option("--k55", rao_args.k55, "Pitch restoring override, N m/rad");
  rao->add_option("--k35", rao_args.k35, "Heave-pitch restoring override, N/rad");
  rao->add_option("--format", rao_args.format, "csv or json")->required()->check(CLI::IsMember({"csv", "json"}));
  auto* plot = rao->add_option("--plot", rao_args.plot,
                               "Plot of the RAOs (amplitude and phase per free DOF, one curve per heading): FILE.png and FILE.svg (a .png or .svg extension given is dropped)");
  rao->add_option("--plot-dof", rao_args.plot_dof, "Plot only this free DOF (the paper's Figures 5 and 6)")
      ->check(CLI::IsMember({"surge", "sway", "heave", "roll", "pitch", "yaw"}))
      ->needs(plot);
  rao->callback([&exit_code] { guarded("rao", run_rao, rao_args, exit_code); });
}

}  // namespace ctvsim::cli
