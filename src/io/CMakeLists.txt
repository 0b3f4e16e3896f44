# io: every file tumble writes or reads back (snapshots + XDMF, checkpoint
# bundles, CSV tables). Host only; all writes go through atomic_file.
set(io_sources
  atomic_file.cpp
  hdf5_file.cpp
  array_bundle.cpp
  xdmf.cpp
  snapshots.cpp
  csv_writer.cpp
  csv_reader.cpp)
target_sources(tumble_host PRIVATE ${io_sources})
tumble_host_only(${io_sources})
