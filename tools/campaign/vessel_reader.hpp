// Reads a vessel (a ctvsim.vessel/1 file or an inline object) into SI.
#pragma once

#include <array>
#include <cstddef>
#include <optional>
#include <string_view>

#include "engine/case_spec.hpp"
#include "tools/campaign/file_source.hpp"
#include "tools/campaign/hydro_database_check.hpp"
#include "tools/campaign/object_reader.hpp"

namespace ctvsim::campaign {

inline constexpr std::array<std::string_view, engine::kDofCount> kDofNames{"surge", "sway", "heave",
                                                                           "roll",  "pitch", "yaw"};

// The key of "restoring" that overrides the diagonal term of each DOF ("" where there is none).
inline constexpr std::array<std::string_view, engine::kDofCount> kRestoringOverrideKeys{"", "", "K33_kN_m",
                                                                                        "K44_kN_m_rad",
                                                                                        "K55_kN_m_rad", ""};

// The DOF named NAME (surge .. yaw), or nullopt.
std::optional<engine::Dof> dof_from_name(std::string_view name);

// Reads the vessel object of VESSEL: SI conversion (t -> kg, kN -> N, bollard pull t -> N with the
// SITE's g), defaults, range checks, and its hydrodynamic database checked in FILES (parsed with the
// site's density and g). IN_FILE: the object is a whole vessel file (its "schema" is then required).
// DATABASE gets the database's frequency extent (empty when it did not parse).
engine::VesselSpec read_vessel(ObjectReader& vessel, bool in_file, const engine::SiteSpec& site,
                               const FileSource& files, DatabaseExtent& database);

}  // namespace ctvsim::campaign
