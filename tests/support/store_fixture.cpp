// Fixtures of the store and scheduler tests.
#include "tests/support/store_fixture.hpp"

#include <algorithm>
#include <bit>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <limits>
#include <stdexcept>
#include <thread>

#include <sqlite3.h>

#include "store/results_database.hpp"
#include "store/sqlite_handle.hpp"

namespace ctvsim::store::testing {

namespace {

// SplitMix64 (Steele, Lea & Flood 2014): a fixed integer mix, used to derive test values from keys.
std::uint64_t mix(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30U)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27U)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31U);
}

// Returns a value in [0, 1) derived from KEY and the field number FIELD.
double unit_value(const engine::JobKey& key, std::uint64_t field) {
  std::uint64_t h = mix(key.campaign_seed);
  h = mix(h ^ static_cast<std::uint64_t>(key.sea_state_index));
  h = mix(h ^ static_cast<std::uint64_t>(key.heading_index));
  h = mix(h ^ key.run_seed);
  h = mix(h ^ field);
  return static_cast<double>(h >> 11U) * 0x1.0p-53;
}

}  // namespace

CampaignRecord make_campaign(const std::string& fingerprint, int sea_states, int headings,
                             int runs_per_case, SeriesPolicy policy) {
  CampaignRecord campaign;
  campaign.name = "test-" + fingerprint;
  campaign.fingerprint = fingerprint;
  campaign.resolved_json = R"({"name":"test","fingerprint":")" + fingerprint + "\"}";
  campaign.seed = 20240611;
  campaign.runs_per_case = runs_per_case;
  campaign.series_policy = policy;
  for (int s = 0; s < sea_states; ++s) {
    for (int h = 0; h < headings; ++h) {
      CaseRecord c;
      c.case_id = s * headings + h;
      c.sea_state_index = s;
      c.heading_index = h;
      c.heading_deg = 15.0 * h;
      c.hs_m = 1.0 + 0.25 * s;
      c.tp_s = 11.3;
      c.gamma = 3.3;
      c.spreading_s = std::numeric_limits<double>::infinity();
      campaign.cases.push_back(c);
    }
  }
  return campaign;
}

engine::JobKey make_key(const CampaignRecord& campaign, int sea_state, int heading, std::uint64_t seed) {
  engine::JobKey key;
  key.campaign_seed = campaign.seed;
  key.sea_state_index = sea_state;
  key.heading_index = heading;
  key.heading_deg = 15.0 * heading;
  key.run_seed = seed;
  return key;
}

engine::RunResult make_result(const engine::JobKey& key, bool with_series) {
  engine::RunResult r;
  r.key = key;
  if (key.run_seed % 7 == 6) {
    r.status = engine::RunStatus::failed;
    r.failure_reason = "test double: blow-up at seed " + std::to_string(key.run_seed);
    r.failure_time_s = 100.0 * unit_value(key, 99);
    return r;
  }
  auto& c = r.criteria;
  c.friction = 0.1 * unit_value(key, 1);
  c.friction_carbon_trust = 0.1 * unit_value(key, 2);
  c.roll_rms_deg = 3.0 * unit_value(key, 3);
  c.lateral = 0.2 * unit_value(key, 4);
  c.waves = 50 + static_cast<int>(20 * unit_value(key, 5));
  c.slip_events = static_cast<int>(10 * unit_value(key, 6));
  c.slips_over_threshold = static_cast<int>(3 * unit_value(key, 7));
  c.total_slid_m = unit_value(key, 8);
  c.max_slip_m = 0.5 * unit_value(key, 9);
  c.max_excursion_m = 0.6 * unit_value(key, 10);
  c.stick_fraction = unit_value(key, 11);
  c.contact_losses = static_cast<int>(4 * unit_value(key, 12));
  c.mean_normal_N = 1e5 * unit_value(key, 13);
  c.max_normal_N = 2e5 * unit_value(key, 14);
  c.heave_rms_m = 0.3 * unit_value(key, 15);
  c.pitch_rms_deg = unit_value(key, 16);
  c.sway_reaction_rms_N = 1e4 * unit_value(key, 17);
  c.yaw_reaction_rms_N_m = 1e5 * unit_value(key, 18);
  c.energy_cut_frequency = 1e-4 * unit_value(key, 19);
  c.energy_cut_direction = 1e-4 * unit_value(key, 20);
  r.wall_time_s = unit_value(key, 21);
  if (with_series) {
    engine::TimeSeries s;
    for (int i = 0; i < 50; ++i) {
      const double t = 0.1 * i;
      s.t_s.push_back(t);
      s.eta_f_m.push_back(std::sin(t + unit_value(key, 30)));
      s.z_contact_W_m.push_back(0.01 * i);
      s.contact_state.push_back(i % 3);
      s.normal_N.push_back(1e5 + i);
      s.friction_N.push_back(-3e4 + i);
      s.surge_m.push_back(0.001 * i);
      s.heave_m.push_back(std::cos(t));
      s.roll_deg.push_back(0.5 * std::sin(2 * t));
      s.pitch_deg.push_back(0.2 * std::cos(3 * t));
      s.F_y_hydro_N.push_back(1e3 * std::sin(t));
      s.thrust_N.push_back(1.4e5);
    }
    r.series = std::move(s);
  }
  return r;
}

std::vector<std::string> dump_table(const std::filesystem::path& db, const std::string& table,
                                    const std::vector<std::string>& excluded) {
  sqlite3* conn = nullptr;
  if (sqlite3_open_v2(db.c_str(), &conn, SQLITE_OPEN_READONLY, nullptr) != SQLITE_OK) {
    sqlite3_close(conn);
    throw std::runtime_error("cannot open " + db.string());
  }
  std::string order = table == "campaign" ? "id" : table == "cases" ? "case_id" : "case_id, seed";
  const std::string sql = "SELECT * FROM " + table + " ORDER BY " + order;
  sqlite3_stmt* stmt = nullptr;
  if (sqlite3_prepare_v2(conn, sql.c_str(), -1, &stmt, nullptr) != SQLITE_OK) {
    const std::string message = sqlite3_errmsg(conn);
    sqlite3_close(conn);
    throw std::runtime_error("cannot dump " + table + ": " + message);
  }
  std::vector<std::string> rows;
  while (sqlite3_step(stmt) == SQLITE_ROW) {
    std::string row;
    for (int i = 0; i < sqlite3_column_count(stmt); ++i) {
      const std::string name = sqlite3_column_name(stmt, i);
      if (std::find(excluded.begin(), excluded.end(), name) != excluded.end()) {
        continue;
      }
      row += name + "=";
      switch (sqlite3_column_type(stmt, i)) {
        case SQLITE_NULL:
          row += "NULL";
          break;
        case SQLITE_INTEGER:
          row += std::to_string(sqlite3_column_int64(stmt, i));
          break;
        case SQLITE_FLOAT: {
          char hex[32];
          std::snprintf(hex, sizeof hex, "%016llx",
                        static_cast<unsigned long long>(std::bit_cast<std::uint64_t>(sqlite3_column_double(stmt, i))));
          row += hex;
          break;
        }
        default: {
          const auto* bytes = static_cast<const unsigned char*>(sqlite3_column_blob(stmt, i));
          const int n = sqlite3_column_bytes(stmt, i);
          for (int k = 0; k < n; ++k) {
            char hex[4];
            std::snprintf(hex, sizeof hex, "%02x", bytes[k]);
            row += hex;
          }
        }
      }
      row += ";";
    }
    rows.push_back(row);
  }
  sqlite3_finalize(stmt);
  sqlite3_close(conn);
  return rows;
}

std::vector<std::string> dump_campaign_rows(const std::filesystem::path& db) {
  std::vector<std::string> rows = dump_table(db, "campaign", {"created_utc"});
  for (const auto* table : {"cases", "runs", "series"}) {
    const auto part = dump_table(db, table, {"wall_time_s"});
    rows.insert(rows.end(), part.begin(), part.end());
  }
  return rows;
}

long long committed_runs(const std::filesystem::path& db) {
  try {
    Connection conn(db, Connection::Mode::read_only);
    return conn.query_int("SELECT count(*) FROM runs");
  } catch (const StoreError&) {
    return 0;
  }
}

void wait_for_committed_runs(const std::filesystem::path& db, long long rows, int timeout_s) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(timeout_s);
  while (committed_runs(db) < rows && std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
}

std::vector<char> file_bytes(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  return std::vector<char>(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

void write_every_run(const std::filesystem::path& path, const CampaignRecord& campaign, bool with_series) {
  ResultsDatabase db(path, campaign, OpenPolicy::resume, "0.1.0-test");
  std::vector<engine::RunResult> results;
  for (const auto& c : campaign.cases) {
    for (int seed = 0; seed < campaign.runs_per_case; ++seed) {
      results.push_back(
          make_result(make_key(campaign, c.sea_state_index, c.heading_index, static_cast<std::uint64_t>(seed)),
                      with_series));
    }
  }
  db.write_batch(results);
}

std::filesystem::path fresh_directory(const std::string& name) {
  const std::filesystem::path dir = std::filesystem::path(CTVSIM_BINARY_DIR) / "test-scratch" / name;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

}  // namespace ctvsim::store::testing
