# io tests: bundles (checkpoints), snapshot series + XDMF, CSV tables, atomic
# writes ([io]); and an independent h5py reader of a sample series.
set(io_test_sources
  test_array_bundle.cpp
  test_snapshots.cpp
  test_csv.cpp
  test_atomic_writes.cpp
  write_sample_series.cpp)
target_sources(tumble_tests PRIVATE ${io_test_sources})
tumble_host_only(${io_test_sources})

# The h5py check reads files that a Catch2 test writes. The CTest entry "io"
# is added by tests/CMakeLists.txt after this directory, and test properties
# can only be set in the directory that adds the test, so the writer has its
# own entry, which the readers require as a fixture.
set(io_sample_dir ${CMAKE_BINARY_DIR}/test-tmp/io-sample)
add_test(NAME io_write_sample COMMAND tumble_tests "[io-sample]")
set_tests_properties(io_write_sample PROPERTIES
  FIXTURES_SETUP io_sample_files ENVIRONMENT "OMP_PROC_BIND=false")

if(Python3_FOUND)
  # h5py is Debian's python3-h5py; the interpreter CMake found first may be
  # another installation (pyenv, venv) without it, so try the system one too.
  # Without any, the test still runs and fails saying h5py is missing.
  if(NOT TUMBLE_H5PY_PYTHON)
    set(h5py_python ${Python3_EXECUTABLE})
    foreach(candidate ${Python3_EXECUTABLE} /usr/bin/python3)
      execute_process(COMMAND ${candidate} -c "import h5py, numpy"
                      RESULT_VARIABLE import_failed OUTPUT_QUIET ERROR_QUIET)
      if("${import_failed}" STREQUAL "0")
        set(h5py_python ${candidate})
        break()
      endif()
    endforeach()
    if(NOT "${import_failed}" STREQUAL "0")
      message(WARNING "tumble: no Python with h5py found; io_h5py_reader will fail "
                      "(apt-get install python3-h5py, or set TUMBLE_H5PY_PYTHON)")
    endif()
    set(TUMBLE_H5PY_PYTHON ${h5py_python} CACHE FILEPATH "Python interpreter with h5py for the io tests")
  endif()

  add_test(NAME io_h5py_reader
           COMMAND ${TUMBLE_H5PY_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/check_snapshots.py ${io_sample_dir}/good)
  # The reader must also reject a series with one value one ulp off, and say
  # where: a checker that cannot fail proves nothing.
  add_test(NAME io_h5py_reader_rejects_wrong_value
           COMMAND sh -c "out=$(\"$0\" \"$1\" \"$2\"); rc=$?; echo \"$out\"; [ $rc -eq 1 ] && echo \"$out\" | grep -q \"particles_000002.h5: dataset 'position' differs from its formula first at (7, 0)\""
                   ${TUMBLE_H5PY_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/check_snapshots.py ${io_sample_dir}/bad)
  set_tests_properties(io_h5py_reader io_h5py_reader_rejects_wrong_value PROPERTIES
    FIXTURES_REQUIRED io_sample_files)
endif()
