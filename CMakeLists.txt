# ctvsim: statistical time-domain assessment of crew-transfer-vessel boat-landing operations.
cmake_minimum_required(VERSION 3.25)
project(ctvsim VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(CTVSIM_WERROR "Treat compiler warnings as errors" OFF)
option(CTVSIM_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(CTVSIM_FUZZ "Build libFuzzer targets (needs clang and libclang-rt-14-dev)" OFF)
option(CTVSIM_BUILD_TESTS "Build the doctest suites" ON)
option(CTVSIM_BUILD_BENCH "Build the benchmarks in bench/" ON)

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(CompilerSettings)
include(Dependencies)

# Every target includes from the project root: #include "physics/waves/spectrum.hpp".
include_directories(${CMAKE_CURRENT_SOURCE_DIR})
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)

# Layers, bottom to top (docs/design/ARCHITECTURE.md, "Layers"): each links only the layers below it.
ctvsim_add_folder(physics)
ctvsim_add_folder(engine)
ctvsim_add_folder(scheduler)
ctvsim_add_folder(store)
ctvsim_add_folder(tools)
if(CTVSIM_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(CTVSIM_BUILD_BENCH AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/bench/CMakeLists.txt)
  add_subdirectory(bench)
endif()
if(CTVSIM_FUZZ)
  add_subdirectory(fuzz)
endif()
