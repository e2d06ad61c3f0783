# The `ctvsim bem` run-file reader, shared with the tests that recompute a committed database.
add_library(ctvsim_bem_run_file STATIC bem_run_file.cpp)
target_link_libraries(ctvsim_bem_run_file PUBLIC ctvsim_bem Eigen3::Eigen PRIVATE fmt::fmt nlohmann_json::nlohmann_json)
# The ctvsim executable: one file per subcommand.
add_executable(ctvsim
  main.cpp version.cpp
  command_run.cpp command_report.cpp command_simulate.cpp command_merge.cpp
  command_validate.cpp command_hydro.cpp command_bem.cpp)
target_link_libraries(ctvsim PRIVATE CLI11::CLI11 fmt::fmt nlohmann_json::nlohmann_json
  SQLite::SQLite3 TBB::tbb ctvsim_ode Eigen3::Eigen ctvsim_bem_run_file)
ctvsim_link_existing(ctvsim PRIVATE ctvsim_report ctvsim_campaign ctvsim_store ctvsim_scheduler
  ctvsim_engine ctvsim_physics)
target_compile_definitions(ctvsim PRIVATE CTVSIM_VERSION="${PROJECT_VERSION}"
  CTVSIM_ODE_VERSION="${ODE_VERSION}")
install(TARGETS ctvsim RUNTIME DESTINATION bin)
