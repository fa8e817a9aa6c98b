gaitforge_add_test(agent_tests
  SOURCES
    fourier_gait_test.cpp
    gait_file_test.cpp
    motion_plan_test.cpp
    joint_controller_test.cpp
    fitness_test.cpp
  LIBS gaitforge_agent
  SANITIZE
  LABELS agent
  TIMEOUT 60)
