# test sources of tests/physics are added here with target_sources(tumble_tests PRIVATE ...)
