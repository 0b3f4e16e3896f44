# host-only: the neighbour list as a checkpoint holds it (no Kokkos)
target_sources(tumble_host PRIVATE saved_list.cpp)
