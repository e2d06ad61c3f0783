// The `ctvsim bem` run file (JSON): water depth, density and gravity, the irregular-frequency lid,
// the bodies (a WAMIT .gdf path or a mesh generator each, position, fixed, mass), the periods and
// headings to solve, drift and the output prefix; every bad value reported with its JSON path.
// Shared by the command and the tests that recompute a committed database.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "physics/bem/bem_problem.hpp"

namespace ctvsim::cli {

// What `ctvsim bem` computes, read and checked from the run file.
struct BemRun {
  bem::BemSettings settings;
  std::vector<bem::BemBody> bodies;
  std::vector<bool> generated;  // mesh made by a generator (written as .gdf for inspection)
  std::vector<double> periods_s;
  std::vector<double> headings_rad;
  bool drift = false;
  std::filesystem::path output_prefix;
};

// Reads and checks the run file FILE (meshes relative to it); throws std::runtime_error naming the
// file, the JSON path, the value and what is allowed, or std::exception from the mesh generators.
BemRun read_bem_run(const std::string& file);

}  // namespace ctvsim::cli
