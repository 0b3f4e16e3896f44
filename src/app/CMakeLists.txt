target_sources(tumble_engine PRIVATE cmd_info.cpp dispatch.cpp)
