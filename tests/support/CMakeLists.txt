# Fixtures shared by the store, scheduler and command-line suites: a campaign record and
# deterministic run results without the engine, database dumps, child processes; the closed-form
# forced stick-slip reference of the contact tests.
add_library(ctvsim_test_support STATIC store_fixture.cpp child_process.cpp forced_stick_slip.cpp)
target_link_libraries(ctvsim_test_support PUBLIC ctvsim_store SQLite::SQLite3)
target_compile_definitions(ctvsim_test_support PRIVATE CTVSIM_BINARY_DIR="${PROJECT_BINARY_DIR}")
