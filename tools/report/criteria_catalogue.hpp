// The quantities the report summarises: the four criteria with limits, and per-run figures.
#pragma once

#include <span>
#include <string>

#include "engine/case_spec.hpp"
#include "engine/run_result.hpp"
#include "tools/report/statistics.hpp"

namespace ctvsim::report {

// How a quantity is shown in human-readable output.
enum class DisplayUnit {
  percent,      // stored as a fraction, shown x 100 with "%"
  degrees,      // shown as stored, "deg"
  metres,       // "m"
  kilonewtons,  // stored in N, shown / 1000 with "kN"
  count         // a plain number
};

// One summarised quantity: its JSON key, its labels, its unit and how to read it from a run.
struct Quantity {
  const char* key;                                   // JSON and CSV key (the RunCriteria field name)
  const char* label;                                 // human label, e.g. "Friction Gamma_f"
  const char* short_name;                            // one word used in tables, e.g. "friction"
  DisplayUnit unit;
  double (*value)(const engine::RunCriteria&);       // the per-run value in SI or as a fraction
  ValueRange range;                                  // the values it can take (fractions of waves: [0, 1])
};

// The four acceptance criteria, in report order: friction (Gamma_f), friction_carbon_trust (the
// Carbon Trust form), roll_rms_deg, lateral.
std::span<const Quantity> criteria_quantities();

// Per-run figures reported with statistics but no limit (waves, slips, contact, motions ...).
std::span<const Quantity> figure_quantities();

// The limit of criterion KEY in the campaign's criteria ("friction", "friction_carbon_trust",
// "roll_rms_deg", "lateral"); throws std::invalid_argument for any other key.
double criterion_limit(const engine::CriteriaSpec& limits, const std::string& key);

// Factor from stored value to displayed value (100 for percent, 1/1000 for kilonewtons, else 1).
double display_factor(DisplayUnit unit);

// Unit text shown beside a displayed value ("%", "deg", "m", "kN"; empty for plain numbers).
const char* display_unit_text(DisplayUnit unit);

}  // namespace ctvsim::report
