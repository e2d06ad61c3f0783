# tests/physics/bem/: the panel solver and its Green functions.
ctvsim_add_doctest(test_bem_solver
  SOURCES rankine_panel_test.cpp gdf_format_test.cpp mesh_check_test.cpp hydrostatics_test.cpp
          bem_solver_test.cpp bem_wamit_test.cpp mean_drift_test.cpp catamaran_mesh_test.cpp
          wamit_output_test.cpp irregular_frequency_lid_test.cpp
          damping_lid_test.cpp
  LIBS ctvsim_bem NO_SANITIZE TIMEOUT 1200
  # The 5,832-panel RM3 comparison (one period: about 80 s CPU and 2.7 GB) is out of the default
  # run; `make validate-bem` runs it, or `build/release/bin/test_bem_solver --test-case='RM3*'`.
  ARGS "--test-case-exclude=RM3*")
ctvsim_add_doctest(test_bem_green
  SOURCES green_bessel_test.cpp green_infinite_depth_test.cpp green_finite_depth_test.cpp
  LIBS ctvsim_bem)
