# physics/bem/: constant-panel boundary element solver and its free-surface Green functions (issue 5).
add_library(ctvsim_bem STATIC
  bem_problem.cpp
  bem_solver.cpp
  body_generators.cpp
  catamaran_mesh.cpp
  damping_lid.cpp
  gdf_format.cpp
  green_bessel.cpp
  green_dispersion.cpp
  green_finite_depth.cpp
  green_function.cpp
  green_infinite_depth.cpp
  green_limits.cpp
  hydrostatics.cpp
  incident_wave.cpp
  influence_matrices.cpp
  irregular_frequency_lid.cpp
  mean_drift.cpp
  mesh_check.cpp
  panel_mesh.cpp
  panel_model.cpp
  rankine_panel.cpp
  rigid_body_motion.cpp
  wamit_output.cpp
)
# ctvsim_waves: the Gauss-Legendre rules of the Green-function tabulations.
target_link_libraries(ctvsim_bem PUBLIC Eigen3::Eigen ctvsim_waves)
