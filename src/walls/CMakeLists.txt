# walls: the solid boundaries. Header-only kernels (Kokkos), plus the host
# build of a grid's narrow band (plain C++, no Kokkos).
target_sources(tumble_host PRIVATE grid_band.cpp)
tumble_host_only(grid_band.cpp)
