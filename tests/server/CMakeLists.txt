gaitforge_add_test(server_logic_tests
  SOURCES game_test.cpp roster_test.cpp beam_test.cpp config_test.cpp fouls_test.cpp safe_reposition_test.cpp
          scoring_rules_test.cpp
  LIBS gaitforge_server
  SANITIZE TIMEOUT 60)

add_library(gaitforge_server_testing STATIC tcp_client.cpp)
target_link_libraries(gaitforge_server_testing PUBLIC gaitforge_server)

gaitforge_add_test(server_tcp_tests
  SOURCES agent_port_test.cpp monitor_port_test.cpp fault_test.cpp trainer_client_test.cpp
  LIBS gaitforge_server_testing
  SANITIZE TIMEOUT 120)

gaitforge_add_test(server_program_tests
  SOURCES program_test.cpp determinism_test.cpp
  LIBS gaitforge_server_testing
  SANITIZE TIMEOUT 120)
add_dependencies(server_program_tests gaitforge-server)
# The determinism guard hashes with tests/common's FNV-1a.
target_include_directories(server_program_tests PRIVATE ${CMAKE_SOURCE_DIR}/tests/common)

gaitforge_add_test(server_match_tests
  SOURCES match_test.cpp warned_kinds_test.cpp
  LIBS gaitforge_server
  SANITIZE TIMEOUT 60)
target_include_directories(server_match_tests PRIVATE ${CMAKE_SOURCE_DIR}/server/src)

if(GAITFORGE_BENCHMARKS)
  add_executable(server_bench server_bench.cpp)
  target_link_libraries(server_bench PRIVATE gaitforge_server_testing benchmark::benchmark)
  target_include_directories(server_bench PRIVATE ${CMAKE_SOURCE_DIR}/server/src)
  target_compile_definitions(server_bench PRIVATE GAITFORGE_BIN_DIR="${CMAKE_BINARY_DIR}/bin")
  set_target_properties(server_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
  add_dependencies(server_bench gaitforge-server)
endif()
