// Tests of scheduler/shard.cpp: slices tile the job list; the shard comes from flags or environment.
#include "scheduler/shard.hpp"

#include <cstdint>
#include <limits>
#include <map>
#include <stdexcept>

#include <doctest/doctest.h>

namespace ctvsim::scheduler {

namespace {

// Returns an environment lookup over VARIABLES.
EnvironmentLookup table(std::map<std::string, std::string> variables) {
  return [variables = std::move(variables)](const char* name) -> std::optional<std::string> {
    const auto found = variables.find(name);
    if (found == variables.end()) {
      return std::nullopt;
    }
    return found->second;
  };
}

}  // namespace

TEST_CASE("the N shard slices tile the job list, contiguous, sizes within one") {
  for (const std::size_t jobs : {0UL, 1UL, 7UL, 100UL, 5200UL}) {
    for (const std::uint64_t n : {1UL, 2UL, 3UL, 7UL, 64UL}) {
      std::size_t expected_begin = 0;
      std::size_t smallest = jobs;
      std::size_t largest = 0;
      for (std::uint64_t i = 0; i < n; ++i) {
        const JobRange r = shard_range(jobs, Shard{i, n});
        CHECK(r.begin == expected_begin);
        expected_begin = r.end;
        smallest = std::min(smallest, r.size());
        largest = std::max(largest, r.size());
      }
      CHECK(expected_begin == jobs);
      CHECK(largest - smallest <= 1);
    }
  }
  CHECK(shard_range(10, Shard{1, 3}).begin == 3);
  CHECK(shard_range(10, Shard{1, 3}).end == 6);
}

TEST_CASE("shard slices of counts beyond 32 bits: no product overflows, the last slice ends at the job count") {
  constexpr std::uint64_t kMax = std::numeric_limits<std::uint64_t>::max();
  const std::size_t jobs = 3'600'000'000UL;
  // 2^32 + 1 shards: shard 0 is empty (3.6e9 < 2^32 + 1 jobs), not the whole campaign.
  CHECK(shard_range(jobs, Shard{0, 4294967297UL}).size() == 0);
  CHECK(shard_range(jobs, Shard{4294967296UL, 4294967297UL}).end == jobs);
  // I * T would overflow 64 bits: the slice is still floor(I T / N).
  const JobRange r = shard_range(kMax, Shard{kMax - 2, kMax - 1});
  CHECK(r.begin == kMax - 2);  // floor((N - 1)(N + 1) / N) = N - 1 for N = 2^64 - 2
  CHECK(r.end == kMax);
  CHECK(shard_range(jobs, Shard{2147483648UL, 2147483649UL}).end == jobs);
  CHECK(shard_range(jobs, Shard{2147483647UL, 2147483649UL}).begin == 3599999996UL);
}

TEST_CASE("--shard I/N parses and refuses malformed, out-of-range or too large values") {
  const Shard s = parse_shard("2/5");
  CHECK(s.index == 2);
  CHECK(s.count == 5);
  const Shard wide = parse_shard("2147483648/2147483649");
  CHECK(wide.index == 2147483648UL);
  CHECK(wide.count == 2147483649UL);
  CHECK(parse_shard("0/4294967297").count == 4294967297UL);
  CHECK(parse_shard("0/18446744073709551615").count == std::numeric_limits<std::uint64_t>::max());
  CHECK_THROWS_WITH_AS(parse_shard("0/18446744073709551616"), doctest::Contains("beyond the largest value allowed"),
                       std::invalid_argument);
  CHECK_THROWS_WITH_AS(parse_shard("3/3"), doctest::Contains("out of range for 3 shards (allowed: 0..2)"),
                       std::invalid_argument);
  CHECK_THROWS_WITH_AS(parse_shard("0/0"), doctest::Contains("must be >= 1"), std::invalid_argument);
  CHECK_THROWS_AS(parse_shard("-1/3"), std::invalid_argument);
  CHECK_THROWS_AS(parse_shard("1"), std::invalid_argument);
  CHECK_THROWS_AS(parse_shard("a/3"), std::invalid_argument);
  CHECK_THROWS_AS(parse_shard("1/3x"), std::invalid_argument);
  CHECK(parse_shard_count("4294967297") == 4294967297UL);
  CHECK_THROWS_WITH_AS(parse_shard_count("0"), doctest::Contains("--shard-count is 0; it must be >= 1"),
                       std::invalid_argument);
  CHECK_THROWS_WITH_AS(parse_shard_count("-3"), doctest::Contains("--shard-count is '-3'"), std::invalid_argument);
  CHECK_THROWS_WITH_AS(parse_shard_count("99999999999999999999"), doctest::Contains("beyond the largest value"),
                       std::invalid_argument);
}

// The variables of task ID of a Slurm array MIN..MAX by STEP with COUNT tasks.
std::map<std::string, std::string> slurm_task(const std::string& id, const std::string& min, const std::string& max,
                                              const std::string& step, const std::string& count) {
  return {{"SLURM_ARRAY_TASK_ID", id},
          {"SLURM_ARRAY_TASK_MIN", min},
          {"SLURM_ARRAY_TASK_MAX", max},
          {"SLURM_ARRAY_TASK_STEP", step},
          {"SLURM_ARRAY_TASK_COUNT", count}};
}

TEST_CASE("the shard comes from --shard, then Slurm, then JOB_COMPLETION_INDEX with --shard-count") {
  const auto none = table({});
  CHECK(resolve_shard(std::nullopt, std::nullopt, none).count == 1);
  CHECK(resolve_shard(std::string("1/4"), std::nullopt, table({{"JOB_COMPLETION_INDEX", "3"}})).index == 1);

  const auto slurm = resolve_shard(std::nullopt, std::nullopt, table(slurm_task("12", "10", "13", "1", "4")));
  CHECK(slurm.index == 2);
  CHECK(slurm.count == 4);
  // --array=1-9:4 gives tasks 1, 5, 9: shards 0, 1, 2 of 3.
  const auto stepped = resolve_shard(std::nullopt, std::nullopt, table(slurm_task("9", "1", "9", "4", "3")));
  CHECK(stepped.index == 2);
  CHECK(stepped.count == 3);

  const auto k8s = resolve_shard(std::nullopt, 3, table({{"JOB_COMPLETION_INDEX", "2"}}));
  CHECK(k8s.index == 2);
  CHECK(k8s.count == 3);
}

TEST_CASE("inconsistent shard sources are refused with the variable named") {
  CHECK_THROWS_WITH_AS(resolve_shard(std::nullopt, 3, table({{"JOB_COMPLETION_INDEX", "3"}})),
                       doctest::Contains("JOB_COMPLETION_INDEX=3"), std::invalid_argument);
  CHECK_THROWS_WITH_AS(resolve_shard(std::nullopt, std::nullopt, table({{"JOB_COMPLETION_INDEX", "0"}})),
                       doctest::Contains("--shard-count N is missing"), std::invalid_argument);
  CHECK_THROWS_WITH_AS(resolve_shard(std::nullopt, 2, table({})), doctest::Contains("use --shard I/N"),
                       std::invalid_argument);
  CHECK_THROWS_WITH_AS(resolve_shard(std::string("0/2"), 2, table({})), doctest::Contains("not both"),
                       std::invalid_argument);
  CHECK_THROWS_WITH_AS(resolve_shard(std::nullopt, std::nullopt, table(slurm_task("x", "0", "1", "1", "2"))),
                       doctest::Contains("SLURM_ARRAY_TASK_ID"), std::invalid_argument);
  CHECK_THROWS_WITH_AS(resolve_shard(std::nullopt, std::nullopt, table(slurm_task("5", "0", "1", "1", "2"))),
                       doctest::Contains("not on the array's grid"), std::invalid_argument);
  CHECK_THROWS_WITH_AS(resolve_shard(std::nullopt, 5, table(slurm_task("1", "0", "1", "1", "2"))),
                       doctest::Contains("disagrees"), std::invalid_argument);
  // --array=1,4,7 lists its tasks: COUNT 3 but MIN..MAX by STEP 1 is 7 tasks.
  CHECK_THROWS_WITH_AS(resolve_shard(std::nullopt, std::nullopt, table(slurm_task("4", "1", "7", "1", "3"))),
                       doctest::Contains("an array given as a list is not supported"), std::invalid_argument);
}

TEST_CASE("a Slurm array variable without the others is refused, naming each missing one") {
  // Each of the five alone, and every set of four: never the whole campaign as shard 0 of 1.
  const auto full = slurm_task("1", "0", "2", "1", "3");
  for (const auto& [name, value] : full) {
    CAPTURE(name);
    CHECK_THROWS_WITH_AS(resolve_shard(std::nullopt, std::nullopt, table({{name, value}})),
                         doctest::Contains("are not set"), std::invalid_argument);
    auto four = full;
    four.erase(name);
    CHECK_THROWS_WITH_AS(resolve_shard(std::nullopt, std::nullopt, table(four)),
                         doctest::Contains((name + " is not set").c_str()), std::invalid_argument);
  }
  CHECK_THROWS_WITH_AS(resolve_shard(std::nullopt, std::nullopt, table({{"SLURM_ARRAY_TASK_ID", "3"}})),
                       doctest::Contains("SLURM_ARRAY_TASK_COUNT, SLURM_ARRAY_TASK_MIN, SLURM_ARRAY_TASK_MAX, "
                                         "SLURM_ARRAY_TASK_STEP are not set"),
                       std::invalid_argument);
}

}  // namespace ctvsim::scheduler
