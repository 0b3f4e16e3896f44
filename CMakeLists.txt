# tumble: DEM simulator for granular mixing in tumbling blenders.
cmake_minimum_required(VERSION 3.18)
project(tumble VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(TUMBLE_ENABLE_TESTS "Build the test suite" ON)
option(TUMBLE_ENABLE_BENCHMARKS "Build the benchmarks" ON)
option(TUMBLE_SANITIZE "Build with address and undefined-behaviour sanitizers" OFF)
# The particle state's storage precision (src/core/precision.hpp): "double",
# or "mixed" (positions, velocities, spins and arithmetic in double; forces,
# torques, 1/I and the contact histories in float).
set(TUMBLE_PRECISION double CACHE STRING "Particle state precision: double or mixed")
set_property(CACHE TUMBLE_PRECISION PROPERTY STRINGS double mixed)
if(TUMBLE_PRECISION STREQUAL "mixed")
  add_compile_definitions(TUMBLE_MIXED_PRECISION=1)
elseif(NOT TUMBLE_PRECISION STREQUAL "double")
  message(FATAL_ERROR "TUMBLE_PRECISION must be double or mixed, not '${TUMBLE_PRECISION}'")
endif()
list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(TumbleDependencies)   # every find_package, with a clear error per miss
include(TumbleBackends)       # generates the backend type list from Kokkos_DEVICES
include(TumbleHostOnly)       # tumble_host_only(): host sources bypass nvcc

# The contact law's arithmetic (src/core/precision.hpp, LawReal): double, or
# float on a geometry computed in double (a mixed build only). "auto", the
# default, takes float in a mixed build that enables CUDA and double
# otherwise: on an H100 the float law made the study case 18 % faster than
# double (10 % over mixed with the law in double), on the 2-core CPU it made
# the pair kernel 22 % slower (benchmarks/RESULTS.md, 2026-12-24). The law's
# type is one per build, so a CUDA mixed build's CPU backends run it too.
set(TUMBLE_LAW_PRECISION auto CACHE STRING "Contact law arithmetic: auto (float in a mixed CUDA build, else double), double, or float (needs TUMBLE_PRECISION=mixed)")
set_property(CACHE TUMBLE_LAW_PRECISION PROPERTY STRINGS auto double float)
set(tumble_law_precision "${TUMBLE_LAW_PRECISION}")
if(tumble_law_precision STREQUAL "auto")
  list(FIND TUMBLE_BACKEND_NAMES cuda tumble_cuda_index)  # cmake/TumbleBackends.cmake
  if(TUMBLE_PRECISION STREQUAL "mixed" AND tumble_cuda_index GREATER -1)
    set(tumble_law_precision float)
  else()
    set(tumble_law_precision double)
  endif()
endif()
if(tumble_law_precision STREQUAL "float")
  if(NOT TUMBLE_PRECISION STREQUAL "mixed")
    message(FATAL_ERROR "TUMBLE_LAW_PRECISION=float needs TUMBLE_PRECISION=mixed (the histories and forces it writes are float there)")
  endif()
  add_compile_definitions(TUMBLE_FLOAT_LAW=1)
elseif(NOT tumble_law_precision STREQUAL "double")
  message(FATAL_ERROR "TUMBLE_LAW_PRECISION must be auto, double or float, not '${TUMBLE_LAW_PRECISION}'")
endif()
message(STATUS "tumble: precision ${TUMBLE_PRECISION}, contact law in ${tumble_law_precision} (TUMBLE_LAW_PRECISION=${TUMBLE_LAW_PRECISION})")

if(TUMBLE_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

add_subdirectory(src)
if(TUMBLE_ENABLE_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(TUMBLE_ENABLE_BENCHMARKS)
  add_subdirectory(benchmarks)
endif()
