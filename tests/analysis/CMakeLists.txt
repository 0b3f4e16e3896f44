# Host tests of src/analysis: mixing indices on closed-form layouts, the rate
# fit on synthetic curves, file round trips, pictures and plots.
set(analysis_test_sources
  test_mixing_indices.cpp
  test_mixing_rate.cpp
  test_time_series.cpp
  test_pattern_picture.cpp
  test_pattern_figure.cpp
  test_plots.cpp)
target_sources(tumble_tests PRIVATE ${analysis_test_sources})
tumble_host_only(${analysis_test_sources})
