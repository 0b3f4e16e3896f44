# End-to-end tests of the `tumble` command line: each script runs the real
# executable on real files, as a user's workflow does, and reads back what it
# wrote (CSV, TOML, PNG, HDF5 through h5py, XDMF through xml.etree). Each
# script's docstring says what it proves; tests/cli/clitest.py holds the
# shared helpers, tests/cli/cases/ the tiny blender case (300 beads, half a
# revolution). A script deletes and recreates its own work dir under
# ${CMAKE_BINARY_DIR}/cli-work; the voxelised grids are cached once for all
# in ${CMAKE_BINARY_DIR}/cli-work/grid-cache.
#
# The interpreter is the io tests' (TUMBLE_H5PY_PYTHON, tests/io, which
# finds one with h5py and numpy); without one the tests still run and fail
# saying h5py is missing, rather than disappear.
if(TUMBLE_H5PY_PYTHON)
  set(cli_python ${TUMBLE_H5PY_PYTHON})
elseif(Python3_EXECUTABLE)
  set(cli_python ${Python3_EXECUTABLE})
else()
  set(cli_python python3)
endif()

set(cli_work ${CMAKE_BINARY_DIR}/cli-work)
string(REPLACE ";" "," cli_backends "${TUMBLE_BACKEND_NAMES}")

# name script timeout(s)
set(cli_tests
  explicit_case      explicit_case.py       300
  bad_input          bad_input.py           300
  bad_input_late_checks bad_input_late.py   300
  blender_outputs    blender_outputs.py     600
  resume_bitwise     resume_bitwise.py      600
  sweep_resume       sweep_resume.py        600
  sweep_jobs         sweep_jobs.py          900
  sweep_slurm        sweep_slurm.py         900
  analyze            analyze.py             600
  random_loading     random_loading.py      600
  info_and_calibrate info_and_calibrate.py  300
  bench              bench_command.py       300
  resume_refuses_changed_case resume_changed_case.py 600
  interrupt_resume   interrupt_resume.py    600
  paraview_readers   paraview_readers.py    600
  checkpoint_fuzz    checkpoint_fuzz.py     1800
  study_tiny         study_tiny.py          1800
  vessel_cases       vessel_cases.py        600
  mesh_bodies        mesh_bodies.py         300
  compare_runs       compare_runs.py        300)

list(LENGTH cli_tests cli_count)
math(EXPR cli_last "${cli_count} - 1")
foreach(i RANGE 0 ${cli_last} 3)
  math(EXPR j "${i} + 1")
  math(EXPR k "${i} + 2")
  list(GET cli_tests ${i} name)
  list(GET cli_tests ${j} script)
  list(GET cli_tests ${k} timeout)
  add_test(NAME cli_${name}
           COMMAND ${cli_python} ${CMAKE_CURRENT_SOURCE_DIR}/${script} $<TARGET_FILE:tumble> ${cli_work}/${name})
  set_tests_properties(cli_${name} PROPERTIES
    ENVIRONMENT "OMP_PROC_BIND=false;PYTHONDONTWRITEBYTECODE=1;TUMBLE_CLI_BACKENDS=${cli_backends}"
    TIMEOUT ${timeout}
    LABELS cli)
endforeach()

# The resume checker must be able to fail: with the contact history zeroed
# in the checkpoint before --resume (a restart that loses it), it has to
# report that the final positions differ.
add_test(NAME cli_resume_bitwise_detects_lost_history
         COMMAND ${cli_python} ${CMAKE_CURRENT_SOURCE_DIR}/resume_bitwise.py $<TARGET_FILE:tumble>
                 ${cli_work}/resume_bitwise_detects_lost_history)
set_tests_properties(cli_resume_bitwise_detects_lost_history PROPERTIES
  ENVIRONMENT "OMP_PROC_BIND=false;PYTHONDONTWRITEBYTECODE=1;TUMBLE_CLI_MUTATE=drop-history"
  PASS_REGULAR_EXPRESSION "FAIL: final checkpoint.h5: dataset x float64 [(]300, 3[)] bitwise identical, first difference"
  TIMEOUT 600
  LABELS cli)

# cli_bad_input_late_checks and cli_resume_refuses_changed_case guard two
# fixed bugs: input checks after the run directory was created, and a
# --resume that ignored a changed case.

