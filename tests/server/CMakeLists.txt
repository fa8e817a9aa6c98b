gaitforge_add_test(server_logic_tests
  SOURCES game_test.cpp roster_test.cpp beam_test.cpp config_test.cpp
  LIBS gaitforge_server
  SANITIZE TIMEOUT 60)
