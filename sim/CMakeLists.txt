add_library(gaitforge_sim
  src/ball.cpp
  src/collide.cpp
  src/ground_truth.cpp
  src/ode_math.cpp
  src/ode_runtime.cpp
  src/random.cpp
  src/robot.cpp
  src/self_collision.cpp
  src/sensors.cpp
  src/step.cpp
  src/vision.cpp
  src/world.cpp
)
target_include_directories(gaitforge_sim PUBLIC include)
target_link_libraries(gaitforge_sim PUBLIC gaitforge_nao PkgConfig::ODE Eigen3::Eigen)
