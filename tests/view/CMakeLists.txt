gaitforge_add_test(view_tests
  SOURCES page_messages_test.cpp endpoints_test.cpp trial_overlay_test.cpp
  LIBS gaitforge_view gaitforge_server_testing
  SANITIZE TIMEOUT 120
  LABELS view)

# The page in Debian's headless chromium against a live server, a log and a trial with its
# overlays (browser_test.py);
# skipped only where chromium is not installed.
add_test(NAME view.BrowserDrawsALiveGameAndALog
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/browser_test.py
                 $<TARGET_FILE:gaitforge-view> $<TARGET_FILE:gaitforge-server> $<TARGET_FILE:gaitforge-trial>
                 ${GAITFORGE_FIXTURES_DIR}/monitor.txt ${CMAKE_SOURCE_DIR}/configs/gaits/walk-2h-best.toml)
set_tests_properties(view.BrowserDrawsALiveGameAndALog PROPERTIES TIMEOUT 300 SKIP_RETURN_CODE 77 LABELS "view;browser")
