# tests/tools/cli/: the ctvsim executable, run as a user runs it.
ctvsim_add_doctest(test_cli SOURCES validate_command_test.cpp report_command_test.cpp bem_command_test.cpp
  hydro_command_test.cpp simulate_command_test.cpp
  LIBS nlohmann_json::nlohmann_json ctvsim_store ctvsim_bem ctvsim_hydro)
add_dependencies(test_cli ctvsim)
