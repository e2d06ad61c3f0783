// Unsigned integers written by users (flags, environment variables): the whole text, 64 bits, no
// silent clamping.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

namespace ctvsim::scheduler {

// Parses the whole of TEXT as an integer in 0..2^64-1; throws std::invalid_argument naming WHAT
// and TEXT when it is empty, signed, not an integer, or beyond 2^64-1.
std::uint64_t parse_unsigned(std::string_view text, const std::string& what);

}  // namespace ctvsim::scheduler
