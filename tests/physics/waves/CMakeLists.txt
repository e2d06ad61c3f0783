# Tests of physics/waves, one file per source file.
find_package(Threads REQUIRED)  # the determinism test compares draws made on several threads
ctvsim_add_doctest(test_waves
  SOURCES band_test.cpp discretisation_test.cpp dispersion_test.cpp heading_test.cpp phases_test.cpp
          quadrature_test.cpp ramp_test.cpp realisation_test.cpp record_grid_test.cpp sea_state_test.cpp
          spectrum_test.cpp spreading_test.cpp synthesis_test.cpp elevation_phase_test.cpp
  LIBS ctvsim_waves Threads::Threads
  TIMEOUT 300)
