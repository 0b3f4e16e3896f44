# sources of src/particles are added here
# host-only: the checks of a checkpoint's particle arrays (no Kokkos)
target_sources(tumble_host PRIVATE checkpoint_checks.cpp)
