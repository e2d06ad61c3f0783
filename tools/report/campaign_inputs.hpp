// The inputs a report states so that a reader can tell what was simulated: from the campaign's
// resolved JSON and the database.
#pragma once

#include <limits>
#include <string>
#include <utility>
#include <vector>

namespace ctvsim::report {

// The value of a number the resolved campaign does not hold.
inline constexpr double kUnrecorded = std::numeric_limits<double>::quiet_NaN();

// What the campaign simulated and where the results come from. Numbers missing from the resolved
// campaign are NaN; texts missing are empty.
struct CampaignInputs {
  std::string vessel;                    // the vessel's name
  std::string vessel_file;               // its file as the campaign names it (empty when inline)
  bool free_floating = false;            // the campaign has no landing ("landing": null)
  std::string landing;                   // the landing's name
  std::string landing_file;              // its file as the campaign names it (empty when inline)
  double thrust_fraction = kUnrecorded;          // of the bollard pull
  double bollard_pull_N = kUnrecorded;
  double mu_static = kUnrecorded;                // Coulomb static coefficient at the landing
  double mu_dynamic = kUnrecorded;               // Coulomb dynamic coefficient
  double duration_s = kUnrecorded;               // simulated time per run, ramp included
  double ramp_s = kUnrecorded;                   // start-up ramp, left out of the criteria
  double dt_s = kUnrecorded;                     // time step
  double energy_cut = kUnrecorded;               // fraction of m0 left out of the frequency band
  std::vector<double> spreading_s;       // distinct spreading exponents of the sea states (Inf: long-crested)
  int runs_per_case = 0;                 // seeds 0 .. runs_per_case - 1 per case (0: not recorded)
  bool early_stop = false;               // the campaign may stop a case before runs_per_case
  std::string ctvsim_version;            // ctvsim version that created the database
  std::string created_utc;               // when the database was created (ISO 8601)
  std::string campaign_fingerprint;      // hash of the resolved campaign (databases merge when equal)
  std::string results_fingerprint;       // hash of every stored run (results_fingerprint.hpp)
};

// The inputs read from the resolved campaign RESOLVED_JSON (vessel, landing, operation, simulation,
// waves, sea_states, runs_per_case); the database's fields are left empty. Throws
// std::invalid_argument when the text is not JSON.
CampaignInputs campaign_inputs_from_json(const std::string& resolved_json);

// The inputs as (label, value) rows for people, in the order the reports list them, forces in kN
// ("Thrust", "0.8 of the bollard pull, 171.7 kN"); a missing value reads "(not recorded)".
std::vector<std::pair<std::string, std::string>> input_rows(const CampaignInputs& inputs);

}  // namespace ctvsim::report
