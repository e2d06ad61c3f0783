// One simulation run: a job of a Model, from static equilibrium through the wave ramp and the
// analysed window, to its criteria (docs/design/PHYSICS.md sections 3 to 5;
// docs/design/ARCHITECTURE.md, "The time step").
#pragma once

#include "engine/model.hpp"
#include "engine/run_result.hpp"

namespace ctvsim::engine {

// Runs job KEY of MODEL on the calling thread (which must hold an OdeThread). Deterministic: the
// same model and key give bit-identical results on any thread, in any order. With KEEP_SERIES the
// result carries the analysed window's signals sampled every SERIES_DT_S (rounded to a whole number
// of steps, at least one). A numerical failure (NaN, blow-up) does not throw: the result is marked
// failed with the reason and the simulated time.
// @throws std::invalid_argument when KEY's heading is not the model's or SERIES_DT_S <= 0 with KEEP_SERIES.
RunResult run(const Model& model, const JobKey& key, bool keep_series, double series_dt_s);

}  // namespace ctvsim::engine
