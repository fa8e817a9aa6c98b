gaitforge_add_test(agent_tests
  SOURCES
    fourier_gait_test.cpp
    gait_file_test.cpp
    gait_family_test.cpp
    walk_path_test.cpp
    stability_test.cpp
    gyro_feedback_test.cpp
    heading_control_test.cpp
    synthetic_walk.cpp
    turn_family_test.cpp
    motion_plan_test.cpp
    motion_player_test.cpp
    keyframe_family_test.cpp
    getup_test.cpp
    joint_controller_test.cpp
    fitness_test.cpp
    ground_truth_test.cpp
    replay_server.cpp
    replay_test.cpp
    player_test.cpp
  LIBS gaitforge_agent fmt::fmt tomlplusplus::tomlplusplus Threads::Threads
  SANITIZE
  TIMEOUT 60)

gaitforge_add_test(agent_end_to_end_tests
  SOURCES end_to_end_test.cpp child_process.cpp stop_signal_test.cpp
  LIBS tomlplusplus::tomlplusplus fmt::fmt
  TIMEOUT 120)

# The player from a start 3 m from the ball, facing it, on our server, timed by the harness's
# trainer client: within 0.5 m in 15 s of game time (8.3 s measured), then stopped there and up for 3 s.
# A run is not repeatable (the trainer's commands land in whichever cycle they reach the server), and
# about 1 run in 12 falls after stopping (docs/RESULTS.md) or loses a trainer command, so the test
# asks for one good run in three: a player that cannot reach or stop fails all three.
add_test(NAME agent.PlayerReachesTheBallFromOneStart
  COMMAND /usr/bin/python3 ${CMAKE_SOURCE_DIR}/tools/player_harness.py reach --bin ${CMAKE_BINARY_DIR}/bin
          --player ${CMAKE_SOURCE_DIR}/configs/player/default.toml --start 3,180,0 --timeout-s 15 --hold-s 3
          --retries 2 --attempts 3 --require)
set_tests_properties(agent.PlayerReachesTheBallFromOneStart PROPERTIES TIMEOUT 60 LABELS agent_end_to_end_tests)

if(GAITFORGE_BENCHMARKS)
  add_executable(agent_bench agent_bench.cpp)
  target_link_libraries(agent_bench PRIVATE gaitforge_agent fmt::fmt benchmark::benchmark)
  target_compile_definitions(agent_bench PRIVATE
    GAITFORGE_FIXTURES_DIR="${GAITFORGE_FIXTURES_DIR}"
    GAITFORGE_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
  set_target_properties(agent_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
endif()
