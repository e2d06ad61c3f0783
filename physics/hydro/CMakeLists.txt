# ctvsim_hydro: hydrodynamic database (WAMIT reader) and the time-domain forces built from it.
add_library(ctvsim_hydro STATIC
  wamit_scaling.cpp
  wamit_text.cpp
  wamit_out.cpp
  wamit_reader.cpp
  database.cpp
  radiation_data.cpp
  linear_fourier.cpp
  retardation.cpp
  radiation_fit.cpp
  radiation_convolution.cpp
  radiation_state_space.cpp
  interpolation.cpp
  excitation.cpp
  drift.cpp
  restoring.cpp
  damping.cpp
  rigid_body_mass.cpp
  reference_point.cpp
  rao.cpp
  natural_frequency.cpp)
# ctvsim_waves: the dispersion relation and the incident phase that excitation.cpp refers X to the body with.
target_link_libraries(ctvsim_hydro PUBLIC Eigen3::Eigen ctvsim_waves)
