gaitforge_add_test(sim_tests
  SOURCES
    fixture.cpp
    model_test.cpp
    replay_test.cpp
    standing_test.cpp
    effector_test.cpp
    dynamics_test.cpp
    vision_test.cpp
    self_collision_test.cpp
    determinism_test.cpp
  LIBS gaitforge_sim
  SANITIZE
  TIMEOUT 120)
# The model test reads the bodies and joints back from ODE through the world's inside; the
# determinism guard hashes with tests/common's FNV-1a.
target_include_directories(sim_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../../sim/src ${CMAKE_SOURCE_DIR}/tests/common)

if(GAITFORGE_BENCHMARKS)
  add_executable(sim_bench sim_bench.cpp)
  target_link_libraries(sim_bench PRIVATE gaitforge_sim benchmark::benchmark)
  target_include_directories(sim_bench PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../../sim/src)
  set_target_properties(sim_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
endif()
