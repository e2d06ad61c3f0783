// What one thread reuses from one run to the next: the wave synthesiser (its FFT plan and scratch)
// and the run's wave series. A run then rewrites memory it has already touched instead of
// faulting in megabytes of fresh pages (about 15 us a page on this project's virtual machine, some
// 2,000 pages a run). Results do not depend on it: every value a run reads is written by that run.
#pragma once

#include <optional>

#include <Eigen/Core>

#include "physics/waves/record_grid.hpp"
#include "physics/waves/synthesis.hpp"

namespace ctvsim::engine {

// One thread's reusable run memory; used by one run at a time.
class RunWorkspace {
 public:
  // The synthesiser of GRID (made again only when the grid changes).
  waves::WaveSynthesiser& synthesiser(const waves::RecordGrid& grid);

  Eigen::MatrixXd wave_series;                                   // (n_samples x kWaveSignals) of the current run

 private:
  std::optional<waves::WaveSynthesiser> synthesiser_;            // FFT plan and scratch of the last grid
};

}  // namespace ctvsim::engine
