# test_hydro: one file per source of physics/hydro (WAMIT reference runs from tests/data/wamit).
ctvsim_add_doctest(test_hydro
  SOURCES
    wamit_reader_test.cpp
    retardation_test.cpp
    radiation_fit_test.cpp
    radiation_state_space_test.cpp
    linear_fourier_test.cpp
    excitation_test.cpp
    interpolation_test.cpp
    drift_test.cpp
    restoring_test.cpp
    damping_test.cpp
    rigid_body_mass_test.cpp
    rao_test.cpp
    radiation_allocation_test.cpp
  LIBS ctvsim_hydro)
# Counts Eigen's allocations in radiation_allocation_test.cpp.
target_link_options(test_hydro PRIVATE -Wl,--wrap=malloc)
