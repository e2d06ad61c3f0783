# tests/: mirrors the source tree; one doctest executable per module folder.
add_library(ctvsim_doctest_main STATIC doctest_main.cpp)
target_link_libraries(ctvsim_doctest_main PUBLIC doctest::doctest)
target_compile_definitions(ctvsim_doctest_main PUBLIC
  CTVSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  CTVSIM_VALIDATION_DIR="${PROJECT_SOURCE_DIR}/tests/data"
  CTVSIM_BINARY_DIR="${PROJECT_BINARY_DIR}")

# The suites of the sanitizer build (`make test-sanitize` builds this target, not the whole tree).
add_custom_target(ctvsim_sanitize_suites)

# Adds doctest executable NAME built from SOURCES and linked to LIBS, registered with ctest.
# Every suite also runs in the sanitizer build unless marked NO_SANITIZE (too slow there);
# ARGS are extra doctest options (e.g. a test-case filter).
function(ctvsim_add_doctest name)
  cmake_parse_arguments(T "NO_SANITIZE" "TIMEOUT" "SOURCES;LIBS;ARGS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ctvsim_doctest_main ${T_LIBS})
  add_test(NAME ${name} COMMAND ${name} --no-intro=true --duration=false ${T_ARGS}
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  if(T_TIMEOUT)
    set_tests_properties(${name} PROPERTIES TIMEOUT ${T_TIMEOUT})
  else()
    set_tests_properties(${name} PROPERTIES TIMEOUT 900)
  endif()
  if(NOT T_NO_SANITIZE)
    set_tests_properties(${name} PROPERTIES LABELS sanitize)
    add_dependencies(ctvsim_sanitize_suites ${name})
  endif()
endfunction()

foreach(folder support physics/waves physics/hydro physics/bem physics/contact engine engine/criteria scheduler store
               tools/campaign tools/report tools/cli validation)
  ctvsim_add_folder(${folder})
endforeach()
