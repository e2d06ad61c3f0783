// The inputs a report states.
#include "tools/report/campaign_inputs.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "tools/report/criteria_catalogue.hpp"

namespace ctvsim::report {

namespace {

using Json = nlohmann::json;

constexpr const char* kNotRecorded = "(not recorded)";

// The member at PATH ("/operation/thrust_fraction") of DOCUMENT, or nullptr when absent.
const Json* member(const Json& document, const char* path) {
  const Json::json_pointer pointer(path);
  return document.contains(pointer) ? &document.at(pointer) : nullptr;
}

// The number at PATH, or NaN.
double number_at(const Json& document, const char* path) {
  const Json* value = member(document, path);
  return value != nullptr && value->is_number() ? value->get<double>() : kUnrecorded;
}

// The text at PATH, or empty.
std::string text_at(const Json& document, const char* path) {
  const Json* value = member(document, path);
  return value != nullptr && value->is_string() ? value->get<std::string>() : std::string();
}

// VALUE with UNIT, or "(not recorded)" when it is not finite.
std::string number_text(double value, const char* unit) {
  return std::isfinite(value) ? fmt::format("{:g}{}", value, unit) : std::string(kNotRecorded);
}

// NAME with its FILE in brackets when there is one; "(not recorded)" when NAME is empty.
std::string named_file(const std::string& name, const std::string& file) {
  if (name.empty()) {
    return kNotRecorded;
  }
  return file.empty() ? name : fmt::format("{} ({})", name, file);
}

// One spreading exponent for people: "long-crested" or "s = 10".
std::string spreading_text(double spreading_s) {
  return std::isinf(spreading_s) ? std::string("long-crested") : fmt::format("s = {:g}", spreading_s);
}

}  // namespace

CampaignInputs campaign_inputs_from_json(const std::string& resolved_json) {
  Json campaign;
  try {
    campaign = Json::parse(resolved_json);
  } catch (const Json::parse_error& e) {
    throw std::invalid_argument(std::string("the database's resolved campaign is not JSON: ") + e.what());
  }
  CampaignInputs in;
  if (!campaign.is_object()) {
    campaign = Json::object();
  }
  in.vessel = text_at(campaign, "/vessel/name");
  in.vessel_file = text_at(campaign, "/vessel/source_file");
  in.free_floating = campaign.contains("landing") && campaign["landing"].is_null();
  in.landing = text_at(campaign, "/landing/name");
  in.landing_file = text_at(campaign, "/landing/source_file");
  in.thrust_fraction = number_at(campaign, "/operation/thrust_fraction");
  in.bollard_pull_N = number_at(campaign, "/vessel/propulsion/bollard_pull_N");
  in.mu_static = number_at(campaign, "/landing/contact/mu_static");
  in.mu_dynamic = number_at(campaign, "/landing/contact/mu_dynamic");
  in.duration_s = number_at(campaign, "/simulation/duration_s");
  in.ramp_s = number_at(campaign, "/simulation/ramp_s");
  in.dt_s = number_at(campaign, "/simulation/dt_s");
  in.energy_cut = number_at(campaign, "/waves/energy_cut");
  const double runs = number_at(campaign, "/runs_per_case");
  in.runs_per_case = std::isfinite(runs) ? static_cast<int>(runs) : 0;
  in.early_stop = campaign.contains("early_stop") && !campaign["early_stop"].is_null();
  if (const Json* sea_states = member(campaign, "/sea_states"); sea_states != nullptr && sea_states->is_array()) {
    for (const Json& sea : *sea_states) {
      if (!sea.is_object() || !sea.contains("spreading_s")) {
        continue;  // a regular wave has no spreading
      }
      const Json& s = sea["spreading_s"];
      const double spreading_s = s.is_number() ? s.get<double>() : std::numeric_limits<double>::infinity();
      if (std::find(in.spreading_s.begin(), in.spreading_s.end(), spreading_s) == in.spreading_s.end()) {
        in.spreading_s.push_back(spreading_s);
      }
    }
  }
  return in;
}

std::vector<std::pair<std::string, std::string>> input_rows(const CampaignInputs& in) {
  std::string spreading;
  for (double s : in.spreading_s) {
    spreading += (spreading.empty() ? "" : ", ") + spreading_text(s);
  }
  const std::string thrust =
      std::isfinite(in.thrust_fraction)
          ? fmt::format("{:g} of the bollard pull, {}", in.thrust_fraction,
                        number_text(in.bollard_pull_N * display_factor(DisplayUnit::kilonewtons), " kN"))
          : std::string(kNotRecorded);
  return {
      {"Vessel", named_file(in.vessel, in.vessel_file)},
      {"Landing", in.free_floating ? std::string("none (the vessel floats free)") : named_file(in.landing, in.landing_file)},
      {"Thrust", thrust},
      {"Friction coefficient mu (static / dynamic)",
       in.free_floating ? std::string("-") : fmt::format("{} / {}", number_text(in.mu_static, ""), number_text(in.mu_dynamic, ""))},
      {"Duration per run", fmt::format("{} (ramp {} excluded from the criteria)", number_text(in.duration_s, " s"),
                                       number_text(in.ramp_s, " s"))},
      {"Time step dt", number_text(in.dt_s, " s")},
      {"Energy cut (fraction of m0 left out of the band)", number_text(in.energy_cut, "")},
      {"Spreading", spreading.empty() ? std::string("- (regular waves)") : spreading},
      {"Runs per case", in.runs_per_case > 0 ? std::to_string(in.runs_per_case) : std::string(kNotRecorded)},
      {"ctvsim version (database)", in.ctvsim_version.empty() ? std::string(kNotRecorded) : in.ctvsim_version},
      {"Database created (UTC)", in.created_utc.empty() ? std::string(kNotRecorded) : in.created_utc},
      {"Campaign fingerprint", in.campaign_fingerprint.empty() ? std::string(kNotRecorded) : in.campaign_fingerprint},
      {"Results fingerprint", in.results_fingerprint.empty() ? std::string(kNotRecorded) : in.results_fingerprint},
  };
}

}  // namespace ctvsim::report
