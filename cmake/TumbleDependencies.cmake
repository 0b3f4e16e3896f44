# Finds every dependency of tumble. A miss stops the configure step with the
# name of the missing piece and the command that installs it.

macro(tumble_require pkg hint)
  find_package(${pkg} ${ARGN} QUIET)
  if(NOT ${pkg}_FOUND)
    message(FATAL_ERROR
      "tumble: ${pkg} was not found.\n"
      "  Install it with:  ${hint}\n"
      "  (scripts/bootstrap installs every dependency of tumble.)")
  endif()
endmacro()

find_package(Kokkos 3.4 QUIET)
if(NOT Kokkos_FOUND)
  message(FATAL_ERROR
    "tumble: Kokkos (3.4 or newer) was not found.\n"
    "  Build one into the checkout with:  scripts/bootstrap   (or scripts/bootstrap --cuda)\n"
    "  then configure with -DKokkos_ROOT=$PWD/.deps/kokkos-openmp (or kokkos-cuda),\n"
    "  or point Kokkos_ROOT at your own Kokkos 3.4/4.x installation.")
endif()
message(STATUS "tumble: Kokkos ${Kokkos_VERSION} with devices: ${Kokkos_DEVICES}")

tumble_require(Eigen3 "apt-get install libeigen3-dev" 3.3 NO_MODULE)
tumble_require(CLI11 "apt-get install libcli11-dev" CONFIG)
tumble_require(tomlplusplus "apt-get install libtomlplusplus-dev" CONFIG)
tumble_require(PNG "apt-get install libpng-dev")
tumble_require(ZLIB "apt-get install zlib1g-dev")
tumble_require(nlohmann_json "apt-get install nlohmann-json3-dev" 3.2 CONFIG)
# Users' vessel and baffle meshes (STL, OBJ); linked to tumble_host only,
# and only geometry/triangle_mesh.cpp includes its headers.
tumble_require(assimp "apt-get install libassimp-dev" 5 CONFIG)
tumble_require(OpenMP "apt-get install build-essential (g++ with OpenMP)")
set(HDF5_PREFER_PARALLEL OFF)
find_package(HDF5 COMPONENTS C QUIET)
if(NOT HDF5_FOUND)
  message(FATAL_ERROR "tumble: HDF5 (C library) was not found.\n  Install it with:  apt-get install libhdf5-dev")
endif()
if(TUMBLE_ENABLE_TESTS)
  tumble_require(Catch2 "apt-get install catch2" 2 CONFIG)
  find_package(Python3 COMPONENTS Interpreter QUIET)
endif()
find_program(TUMBLE_GNUPLOT gnuplot)
if(NOT TUMBLE_GNUPLOT)
  message(WARNING "tumble: gnuplot not found; mixing-curve plots will be skipped at run time "
                  "(apt-get install gnuplot-nox)")
endif()
