# gaitforge_server: game state, referee, sessions and the cycle loop; gaitforge-server: the program.
add_library(gaitforge_server STATIC
  src/beam.cpp
  src/command_line.cpp
  src/config_file.cpp
  src/connection.cpp
  src/fouls.cpp
  src/game.cpp
  src/match.cpp
  src/match_monitor.cpp
  src/match_percept.cpp
  src/match_trainer.cpp
  src/monitor_log_writer.cpp
  src/monitor_scene.cpp
  src/play_mode.cpp
  src/roster.cpp
  src/safe_reposition.cpp
  src/scoring_rules.cpp
  src/server.cpp
  src/warned_kinds.cpp
)
target_include_directories(gaitforge_server PUBLIC include)
target_compile_definitions(gaitforge_server PRIVATE GAITFORGE_VERSION="${PROJECT_VERSION}")
target_link_libraries(gaitforge_server
  PUBLIC gaitforge_error gaitforge_protocol gaitforge_sim gaitforge_nao Eigen3::Eigen Boost::boost spdlog::spdlog fmt::fmt
         Threads::Threads
  PRIVATE CLI11::CLI11 tomlplusplus::tomlplusplus gaitforge_paths)

add_executable(gaitforge-server app/main.cpp)
target_link_libraries(gaitforge-server PRIVATE gaitforge_server)
install(TARGETS gaitforge-server)
