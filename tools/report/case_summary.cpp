// Statistics per (sea state, heading, criterion).
#include "tools/report/case_summary.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <map>
#include <stdexcept>

#include "tools/report/criteria_catalogue.hpp"

namespace ctvsim::report {

namespace {

// The catalogue entry of KEY among the criteria and figures.
const Quantity& find_quantity(const std::string& key) {
  for (const auto& list : {criteria_quantities(), figure_quantities()}) {
    for (const Quantity& q : list) {
      if (key == q.key) {
        return q;
      }
    }
  }
  throw std::invalid_argument("report: unknown quantity '" + key + "'");
}

}  // namespace

bool CaseSummary::passes_all() const {
  return std::all_of(criteria.begin(), criteria.end(), [](const QuantitySummary& q) { return q.pass; });
}

bool CaseSummary::all_failed() const { return runs > 0 && failed_runs == runs; }

bool CaseSummary::not_run() const { return runs == 0; }

std::string failure_kind(const std::string& reason) {
  if (reason.empty()) {
    return "(no reason recorded)";
  }
  const auto digit = [&](std::size_t i) { return i < reason.size() && std::isdigit(static_cast<unsigned char>(reason[i])); };
  const auto word = [&](std::size_t i) { return std::isalnum(static_cast<unsigned char>(reason[i])) || reason[i] == '_'; };
  std::string kind;
  std::size_t i = 0;
  while (i < reason.size()) {
    // A number starts at a digit, or at a sign or point before one, that does not continue a word
    // ("K55" and "x2" stay as they are).
    const bool starts = (digit(i) || ((reason[i] == '-' || reason[i] == '+' || reason[i] == '.') && digit(i + 1))) &&
                        (i == 0 || !word(i - 1));
    if (!starts) {
      kind += reason[i++];
      continue;
    }
    ++i;
    while (digit(i) || (i < reason.size() && reason[i] == '.' && digit(i + 1))) {
      ++i;
    }
    if (i < reason.size() && (reason[i] == 'e' || reason[i] == 'E')) {
      const std::size_t sign = i + 1 < reason.size() && (reason[i + 1] == '-' || reason[i + 1] == '+') ? 1 : 0;
      if (digit(i + 1 + sign)) {
        i += 1 + sign;
        while (digit(i)) {
          ++i;
        }
      }
    }
    kind += '#';
  }
  return kind;
}

std::vector<double> case_values(const ReportInput& input, int case_id, const std::string& key) {
  const Quantity& quantity = find_quantity(key);
  std::vector<double> values;
  for (const ReportRun& run : input.runs) {
    // NaN: not measured (a column a later schema added, NULL in older runs); the reader sets
    // apart every other run with a missing or non-finite value.
    if (run.case_id == case_id && run.status == engine::RunStatus::ok && !std::isnan(quantity.value(run.criteria))) {
      values.push_back(quantity.value(run.criteria));
    }
  }
  return values;
}

ReportSummary summarise_report(const ReportInput& input) {
  ReportSummary summary{input.campaign_name, input.fingerprint, input.inputs, {}, input.corrupt_runs};
  std::map<int, std::size_t> index_of_case;
  for (const ReportCase& c : input.cases) {
    index_of_case[c.case_id] = summary.cases.size();
    summary.cases.push_back(CaseSummary{c, 0, 0, {}, {}, {}});
  }
  for (const ReportRun& run : input.runs) {
    const auto found = index_of_case.find(run.case_id);
    if (found == index_of_case.end()) {
      throw std::invalid_argument("report: a run (seed " + std::to_string(run.seed) + ") names case " +
                                  std::to_string(run.case_id) + ", which the campaign does not have");
    }
    CaseSummary& c = summary.cases[found->second];
    ++c.runs;
    if (run.status != engine::RunStatus::ok) {
      ++c.failed_runs;
      ++c.failure_reasons[failure_kind(run.failure_reason)];
    }
  }
  for (CaseSummary& c : summary.cases) {
    for (const Quantity& q : criteria_quantities()) {
      QuantitySummary s{q.key, summarise_sample(case_values(input, c.case_info.case_id, q.key), q.range),
                        criterion_limit(input.limits, q.key), false};
      s.pass = s.stats.n > 0 && s.stats.mean <= *s.limit;
      c.criteria.push_back(s);
    }
    for (const Quantity& q : figure_quantities()) {
      c.figures.push_back(QuantitySummary{q.key, summarise_sample(case_values(input, c.case_info.case_id, q.key), q.range),
                                          std::nullopt, false});
    }
  }
  return summary;
}

}  // namespace ctvsim::report
