# libFuzzer targets, built only in a clang tree with -DGAITFORGE_FUZZ=ON; tools/fuzz.sh runs every
# program in ${CMAKE_BINARY_DIR}/fuzz/ from its seed corpus in corpus/<target>/.
add_custom_target(fuzz_targets)
if(GAITFORGE_FUZZ)
  set(fuzz_flags -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined)
  add_executable(protocol_fuzz protocol_fuzz.cpp)
  target_link_libraries(protocol_fuzz PRIVATE gaitforge_protocol)
  target_compile_options(protocol_fuzz PRIVATE ${fuzz_flags})
  target_link_options(protocol_fuzz PRIVATE ${fuzz_flags})
  set_target_properties(protocol_fuzz PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/fuzz)
  add_dependencies(fuzz_targets protocol_fuzz)
endif()
