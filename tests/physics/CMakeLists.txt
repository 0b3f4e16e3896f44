target_sources(tumble_tests PRIVATE hertz_impact_test.cpp restitution_test.cpp friction_test.cpp
               conservation_test.cpp history_test.cpp bed_test.cpp threads_test.cpp)
target_include_directories(tumble_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_sources(tumble_tests PRIVATE moving_wall_test.cpp drive_torque_test.cpp neighbour_search_test.cpp launch_batch_test.cpp
               passivity_test.cpp edge_contact_test.cpp baffle_junction_test.cpp law_choice_test.cpp
               memory_estimate_test.cpp contact_log_test.cpp wall_history_slots_test.cpp cell_order_test.cpp
               touch_bits_test.cpp)
