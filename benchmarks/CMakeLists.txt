# Benchmarks print figures (particle-steps per second, memory); they assert
# nothing. Results are recorded in benchmarks/RESULTS.md.
add_executable(bench_bed bench_bed.cpp)
target_link_libraries(bench_bed PRIVATE tumble_engine)
set_target_properties(bench_bed PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
