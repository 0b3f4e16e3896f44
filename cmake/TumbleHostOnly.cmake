# Host-only sources (toml++, Eigen, HDF5, libpng users) never include Kokkos.
# In a CUDA build the C++ compiler is Kokkos' nvcc_wrapper, whose front end
# cannot digest toml++; --host-only makes the wrapper hand these files to the
# host compiler unchanged. The property is set in the directories of the
# targets that compile the files (the test binary's once it exists).
function(tumble_host_only)
  if(CMAKE_CXX_COMPILER MATCHES "nvcc_wrapper")
    set(targets tumble_host tumble_engine)
    if(TARGET tumble_tests)
      list(APPEND targets tumble_tests)
    endif()
    set_source_files_properties(${ARGN} TARGET_DIRECTORY ${targets} PROPERTIES COMPILE_OPTIONS "--host-only")
  endif()
endfunction()
