set(io_sources atomic_file.cpp)
target_sources(tumble_host PRIVATE ${io_sources})
tumble_host_only(${io_sources})
