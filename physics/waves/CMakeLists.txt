# physics/waves: sea-state spectra, spreading, bands, dispersion, discretisation, phases and synthesis.
add_library(ctvsim_waves STATIC
  band.cpp
  discretisation.cpp
  dispersion.cpp
  elevation_phase.cpp
  heading.cpp
  phases.cpp
  realisation.cpp
  quadrature.cpp
  ramp.cpp
  record_grid.cpp
  sea_state.cpp
  spectrum.cpp
  spreading.cpp
  synthesis.cpp)
target_link_libraries(ctvsim_waves PUBLIC Eigen3::Eigen PRIVATE ctvsim_random123)
