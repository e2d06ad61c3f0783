ctvsim_add_doctest(test_engine SOURCES ode_process.cpp fender_contact_test.cpp model_test.cpp radiation_cache_test.cpp free_decay_test.cpp regular_wave_rao_test.cpp calm_water_test.cpp locks_test.cpp determinism_test.cpp run_failure_test.cpp LIBS ctvsim_engine ctvsim_test_support TIMEOUT 300)
# The time-step study runs 60 ten-minute-class runs: Release only.
ctvsim_add_doctest(test_engine_time_step SOURCES ode_process.cpp time_step_study_test.cpp LIBS ctvsim_engine
                   NO_SANITIZE TIMEOUT 600)
