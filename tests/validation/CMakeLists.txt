# tests/validation/: the shipped paper case (campaigns/) checked against independent references.
# About 1 s in Release, 5 s under ASan+UBSan (one coarse mesh at two frequencies).
ctvsim_add_doctest(test_validation
  SOURCES paper_hydro_test.cpp
  LIBS ctvsim_bem ctvsim_hydro nlohmann_json::nlohmann_json TIMEOUT 120)
# The paper's CTV on its landing: Coulomb at the fender under a slow push (a few seconds).
ctvsim_add_doctest(test_validation_contact
  SOURCES paper_contact_test.cpp ../engine/ode_process.cpp
  LIBS ctvsim_campaign ctvsim_scheduler ctvsim_engine TIMEOUT 300)
# The paper's CTV at dt 0.01 and 0.005 s, 20 runs each (about 15 s in Release): Release only.
ctvsim_add_doctest(test_validation_time_step
  SOURCES paper_time_step_test.cpp ../engine/ode_process.cpp
  LIBS ctvsim_campaign ctvsim_scheduler ctvsim_engine NO_SANITIZE TIMEOUT 600)
# The paper's CTV floating free in beam seas against a frequency-domain solution of its database,
# 40 runs (about 20 s in Release): Release only.
ctvsim_add_doctest(test_validation_free_floating
  SOURCES paper_free_floating_test.cpp ../engine/ode_process.cpp
  LIBS ctvsim_campaign ctvsim_scheduler ctvsim_engine NO_SANITIZE TIMEOUT 600)
# The paper CTV + pile excitation interpolated between the committed grid points against the panel
# solver run there on the committed mesh (8 frequencies, about 25 s in Release): Release only.
ctvsim_add_doctest(test_validation_excitation
  SOURCES excitation_interpolation_test.cpp
  LIBS ctvsim_bem_run_file ctvsim_bem ctvsim_hydro fmt::fmt NO_SANITIZE TIMEOUT 300)
