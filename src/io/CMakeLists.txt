# io: every file tumble writes or reads back (snapshots + XDMF, checkpoint
# and grid-cache bundles, CSV tables, PNG pictures). Host only; all writes go
# through atomic_file.
set(io_sources
  atomic_file.cpp
  hdf5_file.cpp
  file_seal.cpp
  array_bundle.cpp
  xdmf.cpp
  snapshots.cpp
  csv_writer.cpp
  csv_reader.cpp
  png_file.cpp
  provenance.cpp)
target_sources(tumble_host PRIVATE ${io_sources})
# zlib: the CRC-32 of file_seal (already a dependency of libhdf5).
target_link_libraries(tumble_host PUBLIC ZLIB::ZLIB)
tumble_host_only(${io_sources})
