# engine/: one simulation run (issue 6): Model, State, the time step, the ODE adapter.
ctvsim_add_folder(criteria)
add_library(ctvsim_engine STATIC
  ode_runtime.cpp
  ode_world.cpp
  fender_contact.cpp
  rigid_body.cpp
  added_mass_split.cpp
  static_equilibrium.cpp
  model.cpp
  radiation_cache.cpp
  simulation.cpp
  run_signals.cpp
  run_workspace.cpp
  run.cpp
)
target_link_libraries(ctvsim_engine PUBLIC ctvsim_physics ctvsim_ode ctvsim_criteria Eigen3::Eigen)
