# bench/engine: one 600 s run with its breakdown, the bare ODE step loop, peak memory (run.sh prints them).
add_executable(bench_engine bench_engine.cpp)
target_link_libraries(bench_engine PRIVATE ctvsim_engine ctvsim_campaign)
target_compile_definitions(bench_engine PRIVATE CTVSIM_VALIDATION_DIR="${PROJECT_SOURCE_DIR}/tests/data"
                                                CTVSIM_BINARY_DIR="${PROJECT_BINARY_DIR}")
