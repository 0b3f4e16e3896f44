# Benchmarks print figures (particle-steps per second, memory); they assert
# nothing. Results are recorded in benchmarks/RESULTS.md.
configure_file(${CMAKE_SOURCE_DIR}/cmake/source_paths.hpp.in ${TUMBLE_GENERATED_DIR}/tumble/source_paths.hpp @ONLY)
foreach(bench bench_bed)
  add_executable(${bench} ${bench}.cpp)
  target_link_libraries(${bench} PRIVATE tumble_engine)
  set_target_properties(${bench} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
endforeach()
