# bench/bem: Green-function evaluation speed (run.sh prints the figures).
add_executable(bench_green bench_green.cpp)
target_link_libraries(bench_green PRIVATE ctvsim_bem)
# Panel-solver speed (2,500-panel WAMIT sphere with lid) and the WAMIT validation sweep.
add_executable(bench_bem_sphere bench_bem_sphere.cpp)
target_link_libraries(bench_bem_sphere PRIVATE ctvsim_bem TBB::tbb)
target_compile_definitions(bench_bem_sphere PRIVATE CTVSIM_VALIDATION_DIR="${PROJECT_SOURCE_DIR}/tests/data")
add_executable(bench_bem_validate bench_bem_validate.cpp)
target_link_libraries(bench_bem_validate PRIVATE ctvsim_bem TBB::tbb)
target_compile_definitions(bench_bem_validate PRIVATE CTVSIM_VALIDATION_DIR="${PROJECT_SOURCE_DIR}/tests/data")
