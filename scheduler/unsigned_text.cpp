// Parsing user-written unsigned integers.
#include "scheduler/unsigned_text.hpp"

#include <charconv>
#include <limits>
#include <stdexcept>

namespace ctvsim::scheduler {

std::uint64_t parse_unsigned(std::string_view text, const std::string& what) {
  std::uint64_t value = 0;
  const auto* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, value);
  if (ec == std::errc::result_out_of_range) {
    throw std::invalid_argument(what + " is '" + std::string(text) + "', beyond the largest value allowed (" +
                                std::to_string(std::numeric_limits<std::uint64_t>::max()) + ")");
  }
  if (text.empty() || ec != std::errc() || ptr != end) {
    throw std::invalid_argument(what + " is '" + std::string(text) + "', not a non-negative integer");
  }
  return value;
}

}  // namespace ctvsim::scheduler
