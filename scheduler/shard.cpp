// Shard slices and where the shard of a process comes from.
#include "scheduler/shard.hpp"

#include <cstdlib>
#include <stdexcept>
#include <vector>

#include "scheduler/unsigned_text.hpp"

namespace ctvsim::scheduler {

namespace {

// Returns SHARD after checking 1 <= count and 0 <= index < count; SOURCE names where it came from.
Shard checked(std::uint64_t index, std::uint64_t count, const std::string& source) {
  if (count < 1) {
    throw std::invalid_argument(source + ": the shard count is " + std::to_string(count) + ", it must be >= 1");
  }
  if (index >= count) {
    throw std::invalid_argument(source + ": shard index " + std::to_string(index) + " is out of range for " +
                                std::to_string(count) + " shards (allowed: 0.." + std::to_string(count - 1) + ")");
  }
  return Shard{index, count};
}

// Returns the shard of a Slurm array task whose variables ENVIRONMENT holds, or nothing when none
// of kSlurmArrayVariables is set; throws std::invalid_argument when only some are set or they do
// not describe the array of tasks MIN, MIN + STEP, ..., MAX.
std::optional<Shard> slurm_array_shard(const EnvironmentLookup& environment) {
  std::vector<std::string> missing;
  std::vector<std::string> values;
  for (const char* name : kSlurmArrayVariables) {
    const auto value = environment(name);
    if (value.has_value()) {
      values.push_back(*value);
    } else {
      missing.emplace_back(name);
      values.emplace_back();
    }
  }
  if (missing.size() == std::size(kSlurmArrayVariables)) {
    return std::nullopt;
  }
  if (!missing.empty()) {
    std::string names;
    for (const std::string& name : missing) {
      names += (names.empty() ? "" : ", ") + name;
    }
    throw std::invalid_argument("a Slurm array task needs all of SLURM_ARRAY_TASK_ID, _COUNT, _MIN, _MAX and _STEP; " +
                                names + (missing.size() == 1 ? " is" : " are") +
                                " not set (give --shard I/N outside a job array)");
  }
  const std::uint64_t id = parse_unsigned(values[0], "SLURM_ARRAY_TASK_ID");
  const std::uint64_t count = parse_unsigned(values[1], "SLURM_ARRAY_TASK_COUNT");
  const std::uint64_t min = parse_unsigned(values[2], "SLURM_ARRAY_TASK_MIN");
  const std::uint64_t max = parse_unsigned(values[3], "SLURM_ARRAY_TASK_MAX");
  const std::uint64_t step = parse_unsigned(values[4], "SLURM_ARRAY_TASK_STEP");
  const std::string grid = "(min " + std::to_string(min) + ", max " + std::to_string(max) + ", step " +
                           std::to_string(step) + ")";
  if (step < 1 || max < min || id < min || id > max || (id - min) % step != 0) {
    throw std::invalid_argument("Slurm array task " + values[0] + " is not on the array's grid " + grid);
  }
  if ((max - min) / step + 1 != count) {
    throw std::invalid_argument("SLURM_ARRAY_TASK_COUNT=" + values[1] + " is not the number of tasks of the range " +
                                grid + "; an array given as a list is not supported, use --shard I/N");
  }
  return checked((id - min) / step, count, "Slurm array task " + values[0]);
}

}  // namespace

JobRange shard_range(std::size_t job_count, Shard shard) {
  __extension__ using Wide = unsigned __int128;
  const auto n = static_cast<Wide>(shard.count);
  const auto i = static_cast<Wide>(shard.index);
  const auto t = static_cast<Wide>(job_count);
  return JobRange{static_cast<std::size_t>(i * t / n), static_cast<std::size_t>((i + 1) * t / n)};
}

Shard parse_shard(std::string_view text) {
  const auto slash = text.find('/');
  if (slash == std::string_view::npos) {
    throw std::invalid_argument("--shard is '" + std::string(text) + "'; expected I/N, e.g. 0/4 (I counts from 0)");
  }
  const std::uint64_t index = parse_unsigned(text.substr(0, slash), "the shard index of --shard " + std::string(text));
  const std::uint64_t count = parse_unsigned(text.substr(slash + 1), "the shard count of --shard " + std::string(text));
  return checked(index, count, "--shard " + std::string(text));
}

std::uint64_t parse_shard_count(std::string_view text) {
  const std::uint64_t count = parse_unsigned(text, "--shard-count");
  if (count < 1) {
    throw std::invalid_argument("--shard-count is " + std::string(text) + "; it must be >= 1");
  }
  return count;
}

std::optional<std::string> process_environment(const char* name) {
  const char* value = std::getenv(name);
  if (value == nullptr) {
    return std::nullopt;
  }
  return std::string(value);
}

Shard resolve_shard(const std::optional<std::string>& shard_flag, std::optional<std::uint64_t> shard_count_flag,
                    const EnvironmentLookup& environment) {
  if (shard_flag.has_value()) {
    if (shard_count_flag.has_value()) {
      throw std::invalid_argument("give either --shard I/N or --shard-count N (with JOB_COMPLETION_INDEX), not both");
    }
    return parse_shard(*shard_flag);
  }
  if (const auto slurm = slurm_array_shard(environment)) {
    if (shard_count_flag.has_value() && *shard_count_flag != slurm->count) {
      throw std::invalid_argument("--shard-count " + std::to_string(*shard_count_flag) +
                                  " disagrees with SLURM_ARRAY_TASK_COUNT=" + std::to_string(slurm->count));
    }
    return *slurm;
  }
  const auto k8s_index = environment("JOB_COMPLETION_INDEX");
  if (k8s_index.has_value()) {
    if (!shard_count_flag.has_value()) {
      throw std::invalid_argument("JOB_COMPLETION_INDEX=" + *k8s_index +
                                  " is set but --shard-count N is missing (the Indexed Job's completions)");
    }
    return checked(parse_unsigned(*k8s_index, "JOB_COMPLETION_INDEX"), *shard_count_flag,
                   "JOB_COMPLETION_INDEX=" + *k8s_index + " with --shard-count " +
                       std::to_string(*shard_count_flag));
  }
  if (shard_count_flag.has_value()) {
    throw std::invalid_argument("--shard-count is given but neither JOB_COMPLETION_INDEX nor a Slurm array "
                                "task is set; use --shard I/N");
  }
  return Shard{};
}

}  // namespace ctvsim::scheduler
