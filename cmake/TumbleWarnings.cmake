# tumble_warnings(<target> <PUBLIC|PRIVATE|INTERFACE>): -Wall -Wextra for the
# host compiler on tumble's own code.
#
# In a CUDA build the C++ compiler is Kokkos' nvcc_wrapper. It hands
# "-Xcompiler a,b" to the host compiler, both for the files it gives nvcc and
# for --host-only ones (tumble_host_only(), where the commas become spaces).
# The space matters: the wrapper does not parse "-Xcompiler=a,b" and passes it
# on whole, which g++ refuses ("unrecognized command-line option
# '-Xcompiler=-Wall'"). SHELL: keeps the two words together and stops CMake
# merging this -Xcompiler with another option's.
#
# Third-party headers stay quiet: Kokkos, Eigen, Catch2, CLI11 and toml++
# come in as imported targets or system paths (-isystem).
function(tumble_warnings target scope)
  if(CMAKE_CXX_COMPILER MATCHES "nvcc_wrapper")
    target_compile_options(${target} ${scope} "SHELL:-Xcompiler -Wall,-Wextra")
  else()
    target_compile_options(${target} ${scope} -Wall -Wextra)
  endif()
endfunction()
