# test sources of tests/unit are added here with target_sources(tumble_tests PRIVATE ...)
