# test sources of tests/io are added here with target_sources(tumble_tests PRIVATE ...)
