# test sources of tests/geometry are added here with target_sources(tumble_tests PRIVATE ...)
