add_library(gaitforge_protocol
  src/framing.cpp
  src/sexp.cpp
  src/sexp_access.cpp
  src/number_parse.cpp
  src/number_format.cpp
  src/percept_parse.cpp
  src/percept_write.cpp
  src/effector_parse.cpp
  src/effector_write.cpp
  src/trainer_parse.cpp
  src/trainer_write.cpp
  src/monitor_parse.cpp
  src/monitor_write.cpp
  src/monitor_log.cpp
  src/monitor_scene.cpp
  src/roboviz_rules.cpp
)
target_include_directories(gaitforge_protocol PUBLIC include)
target_link_libraries(gaitforge_protocol PUBLIC gaitforge_error)

if(GAITFORGE_FUZZ)
  # Coverage feedback and sanitizers inside the library the fuzz targets exercise.
  target_compile_options(gaitforge_protocol PRIVATE -fsanitize=fuzzer-no-link,address,undefined)
endif()
