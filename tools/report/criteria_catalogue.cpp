// The quantities the report summarises.
#include "tools/report/criteria_catalogue.hpp"

#include <array>
#include <limits>
#include <stdexcept>

namespace ctvsim::report {

namespace {

using engine::RunCriteria;

// A share of waves or of time: 0 to 1.
constexpr ValueRange kFraction{0.0, 1.0};
// A count, an RMS, a length, a force, a relative excess or a ratio of counts (Gamma_f counts slides per wave and
// exceeds 1 when several slides share a wave): 0 upwards.
constexpr ValueRange kNonNegative{0.0, std::numeric_limits<double>::infinity()};

const std::array<Quantity, 4> kCriteria{{
    {"friction", "Friction Gamma_f", "friction", DisplayUnit::percent, [](const RunCriteria& c) { return c.friction; }, kNonNegative},
    {"friction_carbon_trust", "Friction, Carbon Trust form", "carbon-trust", DisplayUnit::percent,
     [](const RunCriteria& c) { return c.friction_carbon_trust; }, kFraction},
    {"roll_rms_deg", "Roll RMS Gamma_r", "roll", DisplayUnit::degrees,
     [](const RunCriteria& c) { return c.roll_rms_deg; }, kNonNegative},
    {"lateral", "Lateral Gamma_l", "lateral", DisplayUnit::percent, [](const RunCriteria& c) { return c.lateral; }, kNonNegative},
}};

const std::array<Quantity, 13> kFigures{{
    {"waves", "Zero up-crossing waves", "waves", DisplayUnit::count,
     [](const RunCriteria& c) { return double(c.waves); }, kNonNegative},
    {"slip_events", "Slip events", "slips", DisplayUnit::count,
     [](const RunCriteria& c) { return double(c.slip_events); }, kNonNegative},
    {"slips_over_threshold", "Slips over threshold", "large-slips", DisplayUnit::count,
     [](const RunCriteria& c) { return double(c.slips_over_threshold); }, kNonNegative},
    {"max_slip_m", "Largest slip", "max-slip", DisplayUnit::metres, [](const RunCriteria& c) { return c.max_slip_m; }, kNonNegative},
    {"total_slid_m", "Total slid distance", "slid", DisplayUnit::metres,
     [](const RunCriteria& c) { return c.total_slid_m; }, kNonNegative},
    {"stick_fraction", "Stick time", "stick", DisplayUnit::percent,
     [](const RunCriteria& c) { return c.stick_fraction; }, kFraction},
    {"contact_losses", "Contact losses", "losses", DisplayUnit::count,
     [](const RunCriteria& c) { return double(c.contact_losses); }, kNonNegative},
    {"mean_normal_N", "Mean normal force", "normal", DisplayUnit::kilonewtons,
     [](const RunCriteria& c) { return c.mean_normal_N; }, kNonNegative},
    {"heave_rms_m", "Heave RMS", "heave", DisplayUnit::metres, [](const RunCriteria& c) { return c.heave_rms_m; }, kNonNegative},
    {"pitch_rms_deg", "Pitch RMS", "pitch", DisplayUnit::degrees, [](const RunCriteria& c) { return c.pitch_rms_deg; }, kNonNegative},
    {"sway_reaction_rms_N", "Sway lock reaction RMS", "sway", DisplayUnit::kilonewtons,
     [](const RunCriteria& c) { return c.sway_reaction_rms_N; }, kNonNegative},
    {"coulomb_slide_breach", "Coulomb breach while sliding", "slide-breach", DisplayUnit::percent,
     [](const RunCriteria& c) { return c.coulomb_slide_breach; }, kNonNegative},
    {"coulomb_stick_breach", "Coulomb breach while stuck", "stick-breach", DisplayUnit::percent,
     [](const RunCriteria& c) { return c.coulomb_stick_breach; }, kNonNegative},
}};

}  // namespace

std::span<const Quantity> criteria_quantities() { return kCriteria; }

std::span<const Quantity> figure_quantities() { return kFigures; }

double criterion_limit(const engine::CriteriaSpec& limits, const std::string& key) {
  if (key == "friction") {
    return limits.friction_limit;
  }
  if (key == "friction_carbon_trust") {
    return limits.carbon_trust_limit;
  }
  if (key == "roll_rms_deg") {
    return limits.roll_rms_limit_deg;
  }
  if (key == "lateral") {
    return limits.lateral_limit;
  }
  throw std::invalid_argument("report: no limit for '" + key +
                              "'; criteria are friction, friction_carbon_trust, roll_rms_deg, lateral");
}

double display_factor(DisplayUnit unit) {
  constexpr double kPercentPerFraction = 100.0;
  constexpr double kKilonewtonsPerNewton = 1e-3;
  switch (unit) {
    case DisplayUnit::percent: return kPercentPerFraction;
    case DisplayUnit::kilonewtons: return kKilonewtonsPerNewton;
    default: return 1.0;
  }
}

const char* display_unit_text(DisplayUnit unit) {
  switch (unit) {
    case DisplayUnit::percent: return "%";
    case DisplayUnit::degrees: return "deg";
    case DisplayUnit::metres: return "m";
    case DisplayUnit::kilonewtons: return "kN";
    case DisplayUnit::count: return "";
  }
  return "";
}

}  // namespace ctvsim::report
