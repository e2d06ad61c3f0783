// The boat landing: two vertical tubes in front of the transition piece, and the contact law.
#include "tools/campaign/landing_reader.hpp"

#include <cmath>
#include <optional>
#include <string>
#include <utility>

#include "physics/contact/fender_law.hpp"
#include "tools/campaign/geometry_ranges.hpp"

namespace ctvsim::campaign {

namespace {

constexpr double kNPerKN = 1000.0;
constexpr std::size_t kMaxCurvePoints = 10000;                   // force-deflection table length bound

// Reads "tubes": diameter and spacing (required), axis x and vertical extent (world frame W).
void read_tubes(ObjectReader& landing, engine::LandingSpec& spec) {
  const Json* value = landing.raw("tubes");
  if (value == nullptr) {
    landing.error("tubes", "(missing)", "required: an object {diameter_m, spacing_m, x_m, bottom_z_m, top_z_m}");
    spec.tube_diameter_m = 0.0;
    spec.tube_spacing_m = 0.0;
    return;
  }
  ObjectReader reader(*value, landing.path_of("tubes"), landing.context());
  spec.tube_diameter_m = reader.required_number("diameter_m", kTubeDiameter_m, "m").value_or(0.0);
  const std::optional<double> spacing = reader.required_number("spacing_m", kTubeSpacing_m, "m");
  spec.tube_spacing_m = spacing.value_or(0.0);
  if (spacing && spec.tube_diameter_m > 0.0 && *spacing <= spec.tube_diameter_m) {
    reader.error("spacing_m", format_number(*spacing),
                 "must exceed the tube diameter (" + format_number(spec.tube_diameter_m) + " m): the tubes overlap");
  }
  spec.tube_x_W_m = reader.number("x_m", spec.tube_x_W_m, kLandingCoordinate_m, "m, world frame");
  spec.tube_bottom_z_W_m = reader.number("bottom_z_m", spec.tube_bottom_z_W_m, kLandingCoordinate_m, "m, world frame");
  spec.tube_top_z_W_m = reader.number("top_z_m", spec.tube_top_z_W_m, kLandingCoordinate_m, "m, world frame");
  if (spec.tube_top_z_W_m <= spec.tube_bottom_z_W_m) {
    reader.error("top_z_m", format_number(spec.tube_top_z_W_m),
                 "must be above bottom_z_m (" + format_number(spec.tube_bottom_z_W_m) + " m)");
  }
  reader.finish();
  landing.put("tubes", std::move(reader.resolved()));
}

// Reads "force_deflection": [[deflection_m, force_kN], ...], both strictly increasing from (0, 0)
// (contact::force_deflection_point_problem: the rules the compliant fender enforces).
void read_force_deflection(ObjectReader& contact, bool required, engine::ContactSpec& spec) {
  const Json* value = contact.raw("force_deflection");
  const std::string allowed = "an array of at least 2 points [deflection_m >= 0, force_kN >= 0], deflection and "
                              "force both strictly increasing, no force at zero deflection";
  if (value == nullptr) {
    if (required) contact.error("force_deflection", "(missing)", "required when model is \"compliant\": " + allowed);
    contact.put("force_deflection", ResolvedJson::array());
    contact.put("force_deflection_m_N", ResolvedJson::array());
    return;
  }
  if (!value->is_array() || value->size() < 2 || value->size() > kMaxCurvePoints) {
    contact.error("force_deflection", describe_json(*value),
                  "must be " + allowed + " (at most " + std::to_string(kMaxCurvePoints) + ")");
    return;
  }
  ResolvedJson written = ResolvedJson::array();
  ResolvedJson si = ResolvedJson::array();
  std::optional<std::pair<double, double>> previous;
  for (std::size_t i = 0; i < value->size(); ++i) {
    const Json& point = (*value)[i];
    const std::string suffix = index_token(i);
    const bool numbers = point.is_array() && point.size() == 2 && point[0].is_number() && point[1].is_number();
    if (!numbers || !kFenderDeflectionRange_m.contains(point[0].get<double>()) ||
        !kFenderForceRange_kN.contains(point[1].get<double>())) {
      contact.error_below("force_deflection", suffix, describe_json(point),
                          "must be a point [deflection_m " + kFenderDeflectionRange_m.describe() + ", force_kN " +
                              kFenderForceRange_kN.describe() + "]");
      previous.reset();
      continue;
    }
    const double deflection_m = point[0].get<double>();
    const double force_N = point[1].get<double>() * kNPerKN;
    if (i == 0 || previous) {
      const std::string problem = contact::force_deflection_point_problem(previous, deflection_m, force_N);
      if (!problem.empty()) {
        contact.error_below("force_deflection", suffix, describe_json(point),
                            (i == 0 ? "must start the curve: " : "must follow the point before: ") + problem);
      }
    }
    previous.emplace(deflection_m, force_N);
    spec.force_deflection_m_N.emplace_back(deflection_m, force_N);
    written.push_back(ResolvedJson::array({deflection_m, point[1].get<double>()}));
    si.push_back(ResolvedJson::array({deflection_m, force_N}));
  }
  contact.put("force_deflection", std::move(written));
  contact.put("force_deflection_m_N", std::move(si));
}

// Reads "contact": Coulomb coefficients, normal model and its parameters.
engine::ContactSpec read_contact(ObjectReader& landing) {
  engine::ContactSpec spec;
  SectionReader reader(landing, "contact");
  spec.mu_static = reader->number("mu_static", spec.mu_static, kFrictionCoefficient, "Coulomb static coefficient");
  spec.mu_dynamic =
      reader->number("mu_dynamic", spec.mu_dynamic, kFrictionCoefficient, "Coulomb dynamic coefficient");
  if (spec.mu_dynamic > spec.mu_static) {
    reader->error("mu_dynamic", format_number(spec.mu_dynamic),
                  "must not exceed mu_static (" + format_number(spec.mu_static) + ")");
  }
  const bool compliant = reader->choice("model", "rigid", {"rigid", "compliant"}) == "compliant";
  spec.model = compliant ? engine::ContactModel::compliant : engine::ContactModel::rigid;
  spec.stick_speed_m_s = reader->number("stick_speed_m_s", spec.stick_speed_m_s, kStickSpeed_m_s, "m/s");
  read_force_deflection(*reader, compliant, spec);
  const double damping_kN_s_m = reader->number("damping_kN_s_m", 0.0, kContactDamping_kN_s_m, "kN s/m");
  spec.damping_N_s_m = damping_kN_s_m * kNPerKN;
  reader->put("damping_N_s_m", spec.damping_N_s_m);
  reader.close();
  return spec;
}

}  // namespace

engine::LandingSpec read_landing(ObjectReader& landing, bool in_file) {
  engine::LandingSpec spec;
  landing.schema("ctvsim.landing/1", in_file);
  const std::string stem = std::filesystem::path(landing.context().file).stem().string();
  const std::string default_name = in_file && !stem.empty() ? stem : std::string("landing");
  spec.name = landing.string("name", default_name).value_or(default_name);
  read_tubes(landing, spec);
  spec.pile_diameter_m = landing.number("pile_diameter_m", spec.pile_diameter_m, kPileDiameter_m, "m");
  spec.contact = read_contact(landing);
  landing.finish();
  return spec;
}

}  // namespace ctvsim::campaign
