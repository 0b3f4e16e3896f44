# Host-only sources (toml++, Eigen, HDF5, libpng users) never include Kokkos.
# In a CUDA build the C++ compiler is Kokkos' nvcc_wrapper, whose front end
# cannot digest toml++; --host-only makes the wrapper hand these files to the
# host compiler unchanged.
function(tumble_host_only)
  if(CMAKE_CXX_COMPILER MATCHES "nvcc_wrapper")
    set_source_files_properties(${ARGN} DIRECTORY ${CMAKE_SOURCE_DIR}
                                PROPERTIES COMPILE_OPTIONS "--host-only")
  endif()
endfunction()
