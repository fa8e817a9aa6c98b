gaitforge_add_test(protocol_tests
  SOURCES
    fixture_files.cpp
    framing_test.cpp
    sexp_test.cpp
    numbers_test.cpp
    number_format_test.cpp
    percept_test.cpp
    effector_test.cpp
    trainer_test.cpp
    monitor_test.cpp
    monitor_log_test.cpp
    fixtures_test.cpp
    bad_frames_test.cpp
  LIBS gaitforge_protocol
  SANITIZE
  LABELS protocol)

if(GAITFORGE_BENCHMARKS)
  add_executable(protocol_bench protocol_bench.cpp)
  target_link_libraries(protocol_bench PRIVATE gaitforge_protocol benchmark::benchmark)
  target_compile_definitions(protocol_bench PRIVATE GAITFORGE_FIXTURES_DIR="${GAITFORGE_FIXTURES_DIR}")
endif()
