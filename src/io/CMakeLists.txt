# io: every file tumble writes or reads back (snapshots + XDMF, checkpoint
# and grid-cache bundles, CSV tables, PNG pictures). Host only; all writes go
# through atomic_file.
set(io_sources
  atomic_file.cpp
  hdf5_file.cpp
  array_bundle.cpp
  xdmf.cpp
  snapshots.cpp
  csv_writer.cpp
  csv_reader.cpp
  png_file.cpp
  provenance.cpp)
target_sources(tumble_host PRIVATE ${io_sources})
tumble_host_only(${io_sources})
