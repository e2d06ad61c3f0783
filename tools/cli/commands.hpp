// The ctvsim subcommands: each adds itself to the application and reports its exit code.
#pragma once

#include <CLI/CLI.hpp>

namespace ctvsim::cli {

// Exit codes (docs/design/INTERFACE.md, "Exit codes").
inline constexpr int kExitDone = 0;
inline constexpr int kExitRunsFailed = 1;
inline constexpr int kExitBadInput = 2;
inline constexpr int kExitInterrupted = 130;

// Adds `ctvsim run`: every job of a campaign not yet in its database.
void add_run_command(CLI::App& app, int& exit_code);
// Adds `ctvsim report`: statistics and plots from a results database.
void add_report_command(CLI::App& app, int& exit_code);
// Adds `ctvsim simulate`: one run, criteria on stdout, time series to CSV.
void add_simulate_command(CLI::App& app, int& exit_code);
// Adds `ctvsim merge`: shard databases of one campaign into one.
void add_merge_command(CLI::App& app, int& exit_code);
// Adds `ctvsim validate`: checks a campaign and prints it resolved.
void add_validate_command(CLI::App& app, int& exit_code);
// Adds `ctvsim hydro info|rao|irf`: inspects a hydrodynamic database.
void add_hydro_command(CLI::App& app, int& exit_code);
// Adds `ctvsim bem`: computes a hydrodynamic database from panel meshes.
void add_bem_command(CLI::App& app, int& exit_code);

// Prints the version of ctvsim and of the libraries it was built with.
void print_version();

}  // namespace ctvsim::cli
