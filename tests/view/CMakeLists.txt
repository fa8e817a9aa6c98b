gaitforge_add_test(view_tests
  SOURCES page_messages_test.cpp endpoints_test.cpp
  LIBS gaitforge_view gaitforge_server_testing
  SANITIZE TIMEOUT 120
  LABELS view)

# The page in Debian's headless chromium against a live server and a log (browser_test.py);
# skipped only where chromium is not installed.
add_test(NAME view.BrowserDrawsALiveGameAndALog
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/browser_test.py
                 $<TARGET_FILE:gaitforge-view> $<TARGET_FILE:gaitforge-server>
                 ${GAITFORGE_FIXTURES_DIR}/monitor.txt)
set_tests_properties(view.BrowserDrawsALiveGameAndALog PROPERTIES TIMEOUT 300 SKIP_RETURN_CODE 77 LABELS "view;browser")
