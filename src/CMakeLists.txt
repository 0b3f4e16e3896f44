# Two libraries, following the data flow:
#  tumble_host   host-only stages (case files, geometry construction, mixing
#                analysis, file output). Never includes Kokkos, so a CUDA
#                build compiles it with the plain host compiler.
#  tumble_engine the Kokkos stages (particles, contact laws, contact search,
#                walls, integration) and the commands that drive them,
#                instantiated for every enabled backend.
add_library(tumble_host STATIC)
target_include_directories(tumble_host PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(tumble_host PUBLIC Eigen3::Eigen tomlplusplus::tomlplusplus
                      PNG::PNG OpenMP::OpenMP_CXX ${HDF5_C_LIBRARIES})
target_include_directories(tumble_host PUBLIC ${HDF5_C_INCLUDE_DIRS})
target_compile_definitions(tumble_host PUBLIC ${HDF5_C_DEFINITIONS})
# Build facts as a generated header: string macros on the command line do not
# survive nvcc_wrapper's quoting in a CUDA build.
configure_file(${CMAKE_SOURCE_DIR}/cmake/build_config.hpp.in ${TUMBLE_GENERATED_DIR}/tumble/build_config.hpp @ONLY)
target_include_directories(tumble_host PUBLIC ${TUMBLE_GENERATED_DIR})
# The git revision, checked at every build (tumble --version, run records).
add_custom_target(tumble_git_revision
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${CMAKE_SOURCE_DIR} -DOUT=${TUMBLE_GENERATED_DIR}/tumble/git_revision.hpp
          -P ${CMAKE_SOURCE_DIR}/cmake/GitRevision.cmake
  BYPRODUCTS ${TUMBLE_GENERATED_DIR}/tumble/git_revision.hpp
  COMMENT "git revision")
add_dependencies(tumble_host tumble_git_revision)
# Warnings (cmake/TumbleWarnings.cmake) as a usage requirement of tumble_host:
# every target of tumble links it, directly or through tumble_engine (the
# engine, the tumble executable, tumble_tests, the benchmarks), so all of
# them compile with -Wall -Wextra, under nvcc_wrapper too.
include(TumbleWarnings)
tumble_warnings(tumble_host PUBLIC)

add_library(tumble_engine STATIC)
target_include_directories(tumble_engine PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${TUMBLE_GENERATED_DIR})
target_link_libraries(tumble_engine PUBLIC tumble_host Kokkos::kokkos CLI11::CLI11 nlohmann_json::nlohmann_json)

foreach(stage core model config particles laws contacts walls geometry integration analysis io app)
  add_subdirectory(${stage})
endforeach()

add_executable(tumble app/main.cpp)
target_link_libraries(tumble PRIVATE tumble_engine)
set_target_properties(tumble PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
