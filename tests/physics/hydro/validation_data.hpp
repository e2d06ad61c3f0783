// Paths of the WAMIT validation runs (tests/data/wamit, see its README) for the hydro tests.
#pragma once

#include <filesystem>
#include <string>

namespace ctvsim::hydro::test {

// Path prefix of validation run RUN (folder) with file stem STEM, e.g. ("Sphere", "sphere").
inline std::string validation_prefix(const std::string& run, const std::string& stem) {
  return std::string(CTVSIM_VALIDATION_DIR) + "/wamit/" + run + "/" + stem;
}

// True when the WAMIT reference runs are in tests/data/wamit (a test that needs them fails without).
inline bool have_validation_data() {
  return std::filesystem::exists(std::string(CTVSIM_VALIDATION_DIR) + "/wamit/Sphere/sphere.1");
}

}  // namespace ctvsim::hydro::test
