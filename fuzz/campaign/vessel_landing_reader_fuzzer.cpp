// libFuzzer target: the vessel and landing readers on arbitrary input, under a fixed valid campaign.
// The input is split at NUL bytes into up to five parts: the vessel file, the landing file, and the
// WAMIT .1, .3 and .hst files that every database prefix the vessel names reads as (so the seeds'
// own prefixes, e.g. the shipped vessel's ../hydro/ctv25_pile, reach the database checks). Any
// outcome but a result or ValidationErrors is a bug.
#include <array>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

#include "tools/campaign/campaign_reader.hpp"

namespace {

// The campaign around the fuzzed files: every key valid, the vessel and landing in files.
constexpr std::string_view kCampaign = R"({
  "schema": "ctvsim.campaign/1", "seed": 1, "vessel": "vessel.json", "landing": "landing.json",
  "sea_states": [{"hs_m": 1.5, "tp_s": 8.0, "spreading_s": 10}, {"height_m": 1.0, "period_s": 8.0}],
  "headings_deg": [0, 90], "runs_per_case": 1
})";

// The input's parts, in order: vessel.json, landing.json, PREFIX.1, PREFIX.3, PREFIX.hst.
constexpr std::size_t kParts = 5;

// The fuzzed files: the vessel and landing at fixed paths, the WAMIT files at any prefix.
class FuzzFiles final : public ctvsim::campaign::FileSource {
 public:
  // Serves the first COUNT of PARTS.
  FuzzFiles(const std::array<std::string_view, kParts>& parts, std::size_t count) : parts_(parts), count_(count) {}

  // The part PATH stands for, or nullopt.
  std::optional<std::string> read(const std::filesystem::path& path) const override {
    const std::optional<std::size_t> part = part_of(path);
    if (!part || *part >= count_) return std::nullopt;
    return std::string(parts_[*part]);
  }

  // Whether PATH stands for a part of the input.
  bool is_readable(const std::filesystem::path& path) const override { return read(path).has_value(); }

 private:
  // The index of the part PATH stands for: by name for the vessel and landing, by extension for WAMIT files.
  static std::optional<std::size_t> part_of(const std::filesystem::path& path) {
    const std::string name = path.lexically_normal().generic_string();
    if (name == "fuzz/vessel.json") return 0;
    if (name == "fuzz/landing.json") return 1;
    const std::string extension = path.extension().string();
    if (extension == ".1") return 2;
    if (extension == ".3") return 3;
    if (extension == ".hst") return 4;
    return std::nullopt;
  }

  std::array<std::string_view, kParts> parts_;
  std::size_t count_;
};

}  // namespace

// Parses the fixed campaign with one fuzz input as its vessel, landing and database (see the header comment).
extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::string_view rest(reinterpret_cast<const char*>(data), size);
  std::array<std::string_view, kParts> parts{};
  std::size_t count = 0;
  while (count < parts.size()) {
    const std::size_t nul = rest.find('\0');
    parts[count++] = rest.substr(0, nul);
    if (nul == std::string_view::npos) break;
    rest.remove_prefix(nul + 1);
  }
  const FuzzFiles files(parts, count);
  try {
    ctvsim::campaign::parse_campaign(kCampaign, "fuzz/campaign.json", files);
  } catch (const ctvsim::campaign::ValidationErrors&) {
  }
  return 0;
}
