# The NAO agent: gait engine, joint control, fitness, trace, and the connection to a server.
add_library(gaitforge_agent
  src/fourier_gait.cpp
  src/gait_family.cpp
  src/gyro_feedback.cpp
  src/phase_reset.cpp
  src/heading_control.cpp
  src/motion_template.cpp
  src/keyframe_template.cpp
  src/motion_player.cpp
  src/posture.cpp
  src/getup_sequence.cpp
  src/gait_file.cpp
  src/motion_plan.cpp
  src/joint_controller.cpp
  src/fitness.cpp
  src/walk_path.cpp
  src/support_polygon.cpp
  src/zmp_filter.cpp
  src/foot_support.cpp
  src/ground_truth.cpp
  src/trace_writer.cpp
  src/ground_truth_tracker.cpp
  src/trial.cpp
  src/agent_program.cpp
  src/ball_sight.cpp
  src/teammate_sight.cpp
  src/head_aim.cpp
  src/body_motion.cpp
  src/player_file.cpp
  src/player.cpp
  src/agent_link.cpp
  src/stop_signal.cpp
)
target_include_directories(gaitforge_agent PUBLIC include)
target_link_libraries(gaitforge_agent
  PUBLIC gaitforge_error gaitforge_nao gaitforge_protocol Eigen3::Eigen Boost::boost
  PRIVATE tomlplusplus::tomlplusplus fmt::fmt spdlog::spdlog Threads::Threads)

add_executable(gaitforge-agent src/main.cpp)
target_link_libraries(gaitforge-agent PRIVATE gaitforge_agent gaitforge_paths CLI11::CLI11 fmt::fmt spdlog::spdlog)
install(TARGETS gaitforge-agent)

add_executable(gaitforge-watch src/watch_main.cpp)
target_link_libraries(gaitforge-watch PRIVATE gaitforge_agent CLI11::CLI11 fmt::fmt Threads::Threads)
install(TARGETS gaitforge-watch)
