// The statistics as JSON.
#include "tools/report/report_json.hpp"

#include <cmath>

#include <nlohmann/json.hpp>

#include "tools/report/report_warnings.hpp"

namespace ctvsim::report {

namespace {

using Json = nlohmann::ordered_json;

// VALUE, or null when it is not finite (JSON has no NaN).
Json number_or_null(double value) { return std::isfinite(value) ? Json(value) : Json(nullptr); }

// The sea state as the campaign names it, with its 0-based index.
Json sea_state_json(const ReportCase& c) {
  Json j;
  j["index"] = c.sea_state_index;
  if (c.sea_state.regular) {
    j["regular"] = true;
    j["height_m"] = c.sea_state.height_m;
    j["period_s"] = c.sea_state.period_s;
  } else {
    j["hs_m"] = c.sea_state.hs_m;
    j["tp_s"] = c.sea_state.tp_s;
    j["gamma"] = c.sea_state.gamma;
    j["spreading_s"] = std::isfinite(c.sea_state.spreading_s) ? Json(c.sea_state.spreading_s) : Json("long_crested");
  }
  return j;
}

// The statistics of one quantity; limit and pass only for criteria (pass null when NOT_RUN).
Json quantity_json(const QuantitySummary& q, bool not_run) {
  const SampleStatistics& s = q.stats;
  Json j;
  j["n"] = s.n;
  j["mean"] = number_or_null(s.mean);
  j["std"] = number_or_null(s.std);
  j["p10"] = number_or_null(s.p10);
  j["p90"] = number_or_null(s.p90);
  j["min"] = number_or_null(s.min);
  j["max"] = number_or_null(s.max);
  j["ci95"] = Json::array({number_or_null(s.ci95_low), number_or_null(s.ci95_high)});
  if (q.limit) {
    j["limit"] = *q.limit;
    j["pass"] = not_run ? Json(nullptr) : Json(q.pass);
  }
  return j;
}

// A text, or null when it is empty.
Json text_or_null(const std::string& text) { return text.empty() ? Json(nullptr) : Json(text); }

// The Inputs section: what the campaign simulated, in SI units and fractions, and the database's identity.
Json inputs_json(const CampaignInputs& in) {
  Json j;
  j["vessel"] = Json{{"name", text_or_null(in.vessel)}, {"file", text_or_null(in.vessel_file)}};
  j["landing"] = in.free_floating ? Json(nullptr)
                                  : Json{{"name", text_or_null(in.landing)}, {"file", text_or_null(in.landing_file)},
                                         {"mu_static", number_or_null(in.mu_static)},
                                         {"mu_dynamic", number_or_null(in.mu_dynamic)}};
  j["thrust_fraction"] = number_or_null(in.thrust_fraction);
  j["bollard_pull_N"] = number_or_null(in.bollard_pull_N);
  j["duration_s"] = number_or_null(in.duration_s);
  j["ramp_s"] = number_or_null(in.ramp_s);
  j["dt_s"] = number_or_null(in.dt_s);
  j["energy_cut"] = number_or_null(in.energy_cut);
  Json spreading = Json::array();
  for (double s : in.spreading_s) {
    spreading.push_back(std::isfinite(s) ? Json(s) : Json("long_crested"));
  }
  j["spreading_s"] = spreading;
  j["runs_per_case"] = in.runs_per_case;
  j["early_stop"] = in.early_stop;
  j["ctvsim_version"] = text_or_null(in.ctvsim_version);
  j["created_utc"] = text_or_null(in.created_utc);
  j["campaign_fingerprint"] = text_or_null(in.campaign_fingerprint);
  j["results_fingerprint"] = text_or_null(in.results_fingerprint);
  return j;
}

}  // namespace

std::string report_json(const ReportSummary& summary) {
  Json root;
  root["campaign"] = Json{{"name", summary.campaign_name}, {"fingerprint", summary.fingerprint}};
  root["inputs"] = inputs_json(summary.inputs);
  root["missing_runs"] = missing_runs(summary);
  root["warnings"] = report_warnings(summary);
  Json cases = Json::array();
  for (const CaseSummary& c : summary.cases) {
    Json j;
    j["sea_state"] = sea_state_json(c.case_info);
    j["heading_deg"] = c.case_info.heading_deg;
    j["runs"] = c.runs;
    j["failed_runs"] = c.failed_runs;
    j["ok_runs"] = c.runs - c.failed_runs;
    j["all_failed"] = c.all_failed();
    j["not_run"] = c.not_run();
    Json reasons = Json::object();
    for (const auto& [kind, count] : c.failure_reasons) {
      reasons[kind] = count;
    }
    j["failure_reasons"] = reasons;
    Json criteria = Json::object();
    for (const QuantitySummary& q : c.criteria) {
      criteria[q.key] = quantity_json(q, c.not_run());
    }
    j["criteria"] = criteria;
    Json figures = Json::object();
    for (const QuantitySummary& q : c.figures) {
      figures[q.key] = quantity_json(q, c.not_run());
    }
    j["figures"] = figures;
    cases.push_back(j);
  }
  root["cases"] = cases;
  Json corrupt = Json::array();
  for (const CorruptRun& run : summary.corrupt_runs) {
    corrupt.push_back(Json{{"case_id", run.case_id}, {"seed", run.seed}, {"reason", run.reason}});
  }
  root["corrupt_runs"] = corrupt;
  return root.dump(2) + "\n";
}

}  // namespace ctvsim::report
