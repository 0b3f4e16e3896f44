# test sources of tests/unit are added here with target_sources(tumble_tests PRIVATE ...)

# --- config: case file reader and explicit model builder ([config]) -------
set(config_test_sources
  case_file_test.cpp
  case_errors_test.cpp
  case_override_test.cpp
  case_model_test.cpp
  case_examples_test.cpp
  case_vessel_test.cpp
  case_mesh_body_test.cpp
  toml_library_test.cpp)
target_sources(tumble_tests PRIVATE ${config_test_sources})
tumble_host_only(${config_test_sources})
# --- end config --------------------------------------------------------------

# --- run plumbing: event schedule, run phase, --resume case diff ([unit]) ---
set(run_test_sources
  event_schedule_test.cpp
  run_phase_test.cpp
  case_diff_test.cpp
  sweep_slots_test.cpp)
target_sources(tumble_tests PRIVATE ${run_test_sources})
tumble_host_only(${run_test_sources})

# --- the contact law on plain numbers, every file in cases/ ([unit], host) ---
set(law_test_sources contact_law_test.cpp law_choice_test.cpp law_precision_test.cpp case_files_test.cpp)
target_sources(tumble_tests PRIVATE ${law_test_sources})
tumble_host_only(${law_test_sources})
