// Shards: shard I of N (I from 0) runs one contiguous slice of the canonical job list.
// Contiguous (not interleaved) so that a shard builds the Models of as few cases as possible.
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <string_view>

namespace ctvsim::scheduler {

// Shard INDEX of COUNT, 0 <= index < count (64-bit: any count a scheduler can give fits).
struct Shard {
  std::uint64_t index = 0;
  std::uint64_t count = 1;
};

// A half-open range [begin, end) of canonical job indices.
struct JobRange {
  std::size_t begin = 0;
  std::size_t end = 0;

  // Returns the number of jobs in the range.
  std::size_t size() const { return end - begin; }
};

// Returns the jobs of SHARD among JOB_COUNT: [floor(I * T / N), floor((I + 1) * T / N)), so shard
// sizes differ by at most one and the N slices tile 0..T-1 exactly (the products are formed in
// 128 bits and cannot overflow). With more shards than jobs some slices are empty.
JobRange shard_range(std::size_t job_count, Shard shard);

// Parses "I/N"; throws std::invalid_argument naming TEXT when malformed, beyond 64 bits or I is
// outside 0..N-1.
Shard parse_shard(std::string_view text);

// Parses the shard count N of --shard-count; throws std::invalid_argument naming the flag and TEXT
// when it is not an integer in 1..2^64-1.
std::uint64_t parse_shard_count(std::string_view text);

// Reads an environment variable (std::getenv in production, a table in tests).
using EnvironmentLookup = std::function<std::optional<std::string>(const char* name)>;

// Returns the process environment's value of NAME, if set.
std::optional<std::string> process_environment(const char* name);

// The variables Slurm sets in every task of a job array; a shard is taken from them only when all
// are set.
inline constexpr const char* kSlurmArrayVariables[] = {"SLURM_ARRAY_TASK_ID", "SLURM_ARRAY_TASK_COUNT",
                                                       "SLURM_ARRAY_TASK_MIN", "SLURM_ARRAY_TASK_MAX",
                                                       "SLURM_ARRAY_TASK_STEP"};

// Returns the shard of this process: --shard I/N (SHARD_FLAG) first; else a Slurm array task
// ((SLURM_ARRAY_TASK_ID - SLURM_ARRAY_TASK_MIN) / SLURM_ARRAY_TASK_STEP of SLURM_ARRAY_TASK_COUNT,
// the array being the range MIN..MAX by STEP); else a Kubernetes Indexed Job (JOB_COMPLETION_INDEX
// of SHARD_COUNT_FLAG); else 0 of 1.
// Throws std::invalid_argument naming the flag or variable for malformed or out-of-range values,
// for some but not all of kSlurmArrayVariables set (naming the missing ones), for an array that
// is not the range its MIN, MAX and STEP describe, for --shard with --shard-count, for
// JOB_COMPLETION_INDEX without --shard-count, and for --shard-count without JOB_COMPLETION_INDEX
// or a Slurm array.
Shard resolve_shard(const std::optional<std::string>& shard_flag, std::optional<std::uint64_t> shard_count_flag,
                    const EnvironmentLookup& environment);

}  // namespace ctvsim::scheduler
