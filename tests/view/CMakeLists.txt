gaitforge_add_test(view_tests
  SOURCES page_messages_test.cpp endpoints_test.cpp
  LIBS gaitforge_view gaitforge_server_testing
  SANITIZE TIMEOUT 120
  LABELS view)
