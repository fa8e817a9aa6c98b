# gaitforge_add_test(<name> SOURCES ... LIBS ... [SANITIZE] [LABELS ...] [TIMEOUT s])
# One GoogleTest program; each TEST is its own ctest entry. SANITIZE adds the program to the
# `sanitize_tests` target that the ASan+UBSan build compiles and runs (label `sanitize`).
include(GoogleTest)
if(NOT TARGET sanitize_tests)
  add_custom_target(sanitize_tests)
endif()

function(gaitforge_add_test name)
  cmake_parse_arguments(T "SANITIZE" "TIMEOUT" "SOURCES;LIBS;LABELS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_LIBS} GTest::gtest GTest::gtest_main GTest::gmock)
  target_compile_definitions(${name} PRIVATE
    GAITFORGE_FIXTURES_DIR="${GAITFORGE_FIXTURES_DIR}"
    GAITFORGE_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
    GAITFORGE_BIN_DIR="${CMAKE_BINARY_DIR}/bin")
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
  set(labels ${name} ${T_LABELS})
  if(T_SANITIZE)
    list(APPEND labels sanitize)
    add_dependencies(sanitize_tests ${name})
  endif()
  if(NOT T_TIMEOUT)
    set(T_TIMEOUT 300)
  endif()
  gtest_discover_tests(${name}
    DISCOVERY_MODE PRE_TEST
    WORKING_DIRECTORY ${CMAKE_BINARY_DIR}
    PROPERTIES TIMEOUT ${T_TIMEOUT})
  # gtest_discover_tests keeps only the first of several labels, so they are set afterwards on
  # the test list its discovery script defines (<name>_TESTS).
  if(labels)
    set(label_script ${CMAKE_CURRENT_BINARY_DIR}/${name}_labels.cmake)
    file(WRITE ${label_script}
      "if(${name}_TESTS)\n  set_tests_properties(\${${name}_TESTS} PROPERTIES LABELS \"${labels}\")\nendif()\n")
    set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES ${label_script})
  endif()
endfunction()
