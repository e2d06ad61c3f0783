// What the results database holds, as plain C++ values: the campaign, its cases and its runs.
// These types are the store's whole vocabulary; it knows nothing of the physics beyond RunResult.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "engine/run_result.hpp"

namespace ctvsim::store {

// Which runs keep their time series (mirrors the campaign's output.time_series).
enum class SeriesPolicy {
  none,   // no series stored
  worst,  // per case, only the ok run with the largest friction criterion (ties: smallest seed)
  all     // every run that produced one
};

// One case of the campaign: a (sea state, heading) pair.
struct CaseRecord {
  int case_id = 0;                // canonical case index: sea_state_index * heading_count + heading_index
  int sea_state_index = 0;        // 0-based index into the campaign's sea states
  int heading_index = 0;          // 0-based index into the campaign's headings
  double heading_deg = 0.0;       // coming-from, relative to the bow
  bool regular = false;           // regular waves (height_m, period_s) instead of a spectrum
  double hs_m = 0.0;              // irregular: significant wave height
  double tp_s = 0.0;              // irregular: peak period
  double gamma = 0.0;             // irregular: JONSWAP peak enhancement
  double spreading_s = 0.0;       // irregular: cos-2s exponent (infinity = long-crested)
  double height_m = 0.0;          // regular: wave height
  double period_s = 0.0;          // regular: wave period
};

// The campaign a database belongs to; one per database.
struct CampaignRecord {
  std::string name;
  std::string fingerprint;              // hash of resolved_json: databases merge only when equal
  std::string resolved_json;            // the canonical resolved campaign
  std::uint64_t seed = 0;               // campaign seed (JobKey::campaign_seed)
  int runs_per_case = 0;                // seeds 0 .. runs_per_case - 1 per case
  SeriesPolicy series_policy = SeriesPolicy::none;
  std::string version;                  // ctvsim version that created the database
  std::string created_utc;              // ISO 8601, set by the store when the database is created
  std::vector<CaseRecord> cases;        // in case_id order
};

// One stored run as read back from the database.
struct StoredRun {
  int case_id = 0;
  engine::JobKey key;                   // rebuilt from the case and the campaign seed
  engine::RunStatus status = engine::RunStatus::ok;
  std::string failure_reason;           // empty when ok
  double failure_time_s = 0.0;          // simulated time of the failure (0 when ok)
  engine::RunCriteria criteria;         // failed runs: every field NaN (doubles) or 0 (counts)
  double wall_time_s = 0.0;             // wall-clock time of the run
  std::string ctvsim_version;           // version that computed the run
  bool has_series = false;              // a time series is stored for this run
  std::string corrupt_reason;           // why the row cannot be used (a criterion that is not a number,
                                        // reader.hpp); empty for a sound row
};

// The smallest view of a stored run, enough to resume a campaign and to replay early stopping.
struct StoredOutcome {
  int sea_state_index = 0;
  int heading_index = 0;
  std::uint64_t seed = 0;
  bool ok = true;
  double friction = 0.0;                // Gamma_f (fraction); NaN when failed
  double roll_rms_deg = 0.0;            // Gamma_r; NaN when failed
  double lateral = 0.0;                 // Gamma_l (fraction); NaN when failed
};

// Returns the text used in the database for POLICY ("none", "worst", "all").
const char* series_policy_name(SeriesPolicy policy);

// Returns the policy named NAME; throws StoreError for an unknown name.
SeriesPolicy series_policy_from_name(const std::string& name);

}  // namespace ctvsim::store
