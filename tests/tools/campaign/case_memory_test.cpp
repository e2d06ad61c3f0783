// Tests of tools/campaign/case_memory.cpp and the reader's memory rule: a case that would need more
// than kMaxCaseMemoryBytes is refused before anything runs, with the estimate in the message.
#include "tools/campaign/case_memory.hpp"

#include "tests/tools/campaign/campaign_fixture.hpp"

namespace ctvsim::campaign::test {

TEST_CASE("the memory estimate counts the kernels, the wave record and the wave components") {
  const scheduler::Campaign c = parse_fixture(read_fixture("campaign.json"));
  const CaseMemory regular = case_memory(c, c.sea_states[1], 10);
  CHECK(regular.radiation_samples == 3001.0);
  // 30 s / 0.01 s + 1 samples x (10 frequencies + 1 + 40 tail nodes + 36 pairs) x 8 bytes.
  CHECK(regular.radiation_bytes == doctest::Approx(3001.0 * 87.0 * 8.0).epsilon(1e-4));
  // (30 + 600) s / 0.01 s + 1 samples x (7 signals + 2 FFT words) x 8 bytes.
  CHECK(regular.wave_record_bytes == doctest::Approx(63001.0 * 9.0 * 8.0).epsilon(1e-4));
  CHECK(regular.total_bytes() < kMaxCaseMemoryBytes);
  // The irregular sea's components: its band's frequencies times the 21 directions.
  const CaseMemory irregular = case_memory(c, c.sea_states[0], 10);
  CHECK(irregular.wave_components_bytes > 21.0 * regular.wave_components_bytes);
}

TEST_CASE("rule: a case must fit in the memory a case may use; the message gives the estimate") {
  const Json campaign = read_fixture("campaign.json");
  // dt_s 1e-6 (5 GB before the first run), 1e-8 (its int sample count overflowed) and a memory_s of
  // 1e9 s are refused at the key that dominates, with the estimate and the limit.
  check_single_error(with(campaign, "/simulation/dt_s", 1e-6), "campaign.json", "/simulation/dt_s",
                     "allowed: at most 2 GB a case");
  check_single_error(with(campaign, "/simulation/dt_s", 1e-8), "campaign.json", "/simulation/dt_s",
                     "allowed: at most 2 GB a case");
  check_single_error(with(campaign, "/simulation/memory_s", 1e9), "campaign.json", "/simulation/memory_s",
                     "radiation kernels");
  check_single_error(with(campaign, "/simulation/memory_s", 1e300), "campaign.json", "/simulation/memory_s",
                     "allowed: at most 2 GB a case");
  check_single_error(with(campaign, "/simulation/duration_s", 1e300), "campaign.json", "/simulation/dt_s",
                     "wave record");
  // Ten hours of a 361-direction sea: its wave components dominate.
  const Json long_spread = with(with(campaign, "/simulation/duration_s", 36000), "/waves/directions", 361);
  check_single_error(long_spread, "campaign.json", "/waves/directions", "wave components");
  check_valid(with(long_spread, "/waves/directions", 21));
  // The message says how much and what.
  const std::vector<ValidationError> errors = errors_of(with(campaign, "/simulation/dt_s", 1e-6));
  REQUIRE(errors.size() == 1);
  CHECK(errors[0].value == "1e-06");
  CHECK(errors[0].allowed.find("makes the case of /sea_states/0 need about") != std::string::npos);
  CHECK(errors[0].allowed.find("memory_s / dt_s + 1 = 30000001 samples") != std::string::npos);
  CHECK(errors[0].allowed.find("wave record 45.36 GB for 630000001 samples") != std::string::npos);
}

}  // namespace ctvsim::campaign::test
