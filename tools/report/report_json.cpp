// The statistics as JSON.
#include "tools/report/report_json.hpp"

#include <cmath>

#include <nlohmann/json.hpp>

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

// The statistics of one quantity; limit and pass only for criteria.
Json quantity_json(const QuantitySummary& q) {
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
    j["pass"] = q.pass;
  }
  return j;
}

}  // namespace

std::string report_json(const ReportSummary& summary) {
  Json root;
  root["campaign"] = Json{{"name", summary.campaign_name}, {"fingerprint", summary.fingerprint}};
  Json cases = Json::array();
  for (const CaseSummary& c : summary.cases) {
    Json j;
    j["sea_state"] = sea_state_json(c.case_info);
    j["heading_deg"] = c.case_info.heading_deg;
    j["runs"] = c.runs;
    j["failed_runs"] = c.failed_runs;
    j["ok_runs"] = c.runs - c.failed_runs;
    j["all_failed"] = c.all_failed();
    Json reasons = Json::object();
    for (const auto& [kind, count] : c.failure_reasons) {
      reasons[kind] = count;
    }
    j["failure_reasons"] = reasons;
    Json criteria = Json::object();
    for (const QuantitySummary& q : c.criteria) {
      criteria[q.key] = quantity_json(q);
    }
    j["criteria"] = criteria;
    Json figures = Json::object();
    for (const QuantitySummary& q : c.figures) {
      figures[q.key] = quantity_json(q);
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
