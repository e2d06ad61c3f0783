// One thread's reusable run memory.
#include "engine/run_workspace.hpp"

namespace ctvsim::engine {

waves::WaveSynthesiser& RunWorkspace::synthesiser(const waves::RecordGrid& grid) {
  const bool same = synthesiser_ && synthesiser_->grid().dt_s == grid.dt_s &&
                    synthesiser_->grid().n_samples == grid.n_samples &&
                    synthesiser_->grid().fft_length == grid.fft_length;
  if (!same) {
    synthesiser_.emplace(grid);
  }
  return *synthesiser_;
}

}  // namespace ctvsim::engine
