# The NAO agent: gait engine, joint control, fitness, trace, and the connection to a server.
add_library(gaitforge_agent
  src/fourier_gait.cpp
  src/paper_walk.cpp
  src/gait_file.cpp
  src/motion_plan.cpp
  src/joint_controller.cpp
  src/fitness.cpp
  src/ground_truth.cpp
  src/trace_writer.cpp
)
target_include_directories(gaitforge_agent PUBLIC include)
target_link_libraries(gaitforge_agent
  PUBLIC gaitforge_nao gaitforge_protocol Eigen3::Eigen Boost::boost
  PRIVATE tomlplusplus::tomlplusplus fmt::fmt)
