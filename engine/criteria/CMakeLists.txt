# engine/criteria: the per-run criteria of docs/design/PHYSICS.md section 5, pure functions over
# recorded signals.
add_library(ctvsim_criteria STATIC
  window_checks.cpp
  signal_statistics.cpp
  zero_crossing.cpp
  slip_events.cpp
  contact_states.cpp
  carbon_trust.cpp
  run_criteria.cpp)
