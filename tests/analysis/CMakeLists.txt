# test sources of tests/analysis are added here with target_sources(tumble_tests PRIVATE ...)
