// The wave signals a case synthesises per run: the excitation of each of the six DOFs, then the
// elevation at the fender.
#pragma once

namespace ctvsim::engine {

// Number of synthesised wave signals: six excitation DOFs then the elevation at the fender.
inline constexpr int kWaveSignals = 7;
inline constexpr int kElevationSignal = 6;

}  // namespace ctvsim::engine
