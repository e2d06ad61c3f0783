// Reads a ctvsim.vessel/1 file on its own (outside a campaign), e.g. for `ctvsim hydro rao --vessel`.
#pragma once

#include <filesystem>

#include "engine/case_spec.hpp"

namespace ctvsim::campaign {

// The vessel of the file PATH, read as a campaign reads it (read_vessel: SI, defaults, ranges, its
// hydrodynamic database checked) with SITE's density and g. Throws ValidationErrors listing every
// problem, or naming PATH when it is missing or not JSON.
engine::VesselSpec load_vessel_file(const std::filesystem::path& path, const engine::SiteSpec& site);

}  // namespace ctvsim::campaign
