# The laws are plain C++ (no Kokkos): the calibration and time-step limits
# live in the host library, so the case reader can use them.
set(laws_sources restitution.cpp time_step.cpp)
target_sources(tumble_host PRIVATE ${laws_sources})
tumble_host_only(${laws_sources})
