target_sources(tumble_engine PRIVATE restitution.cpp time_step.cpp)
