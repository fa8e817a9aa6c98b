# The stand-in evaluator of the file loop tests: a shifted sphere read from a params file.
add_executable(ga_sphere_evaluator sphere_evaluator.cpp)
target_link_libraries(ga_sphere_evaluator PRIVATE tomlplusplus::tomlplusplus)
set_target_properties(ga_sphere_evaluator PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)

add_library(ga_test_support STATIC test_support.cpp sphere_run.cpp)
target_link_libraries(ga_test_support PUBLIC gaitforge_ga fmt::fmt)
target_compile_definitions(ga_test_support PRIVATE
  GAITFORGE_BIN_DIR="${CMAKE_BINARY_DIR}/bin"
  GA_SPHERE_EVALUATOR="$<TARGET_FILE:ga_sphere_evaluator>")

# In-process: operators, the GA, configs, files, processes.
gaitforge_add_test(ga_tests
  SOURCES operators_test.cpp paper_ga_test.cpp config_test.cpp family_test.cpp files_test.cpp process_test.cpp
          validation_test.cpp
  LIBS gaitforge_ga gaitforge_nao ga_test_support
  SANITIZE
  TIMEOUT 60)

# The programs through the file loop: gaitforge-evolve, gaitforge-trial, the plot script.
gaitforge_add_test(ga_program_tests
  SOURCES file_loop_test.cpp faults_test.cpp resume_test.cpp trial_test.cpp plot_test.cpp real_run_test.cpp
          program_copies_test.cpp kept_server_test.cpp
  LIBS gaitforge_ga ga_test_support
  TIMEOUT 120)
add_dependencies(ga_program_tests ga_sphere_evaluator gaitforge-evolve gaitforge-trial)

# The pagmo2 optimisers through the file loop: improvement, reproducibility, kill -9 and resume.
gaitforge_add_test(ga_pagmo_tests
  SOURCES pagmo_test.cpp
  LIBS gaitforge_ga ga_test_support
  TIMEOUT 300)
add_dependencies(ga_pagmo_tests ga_sphere_evaluator gaitforge-evolve)
# The short real run needs the in-repo server and agent; it skips only where they are not built.
foreach(program gaitforge-server gaitforge-agent)
  if(TARGET ${program})
    add_dependencies(ga_program_tests ${program})
  endif()
endforeach()

# --executor slurm against a real one-node cluster (tools/slurm-cluster.sh), started per program.
gaitforge_add_test(ga_slurm_tests
  SOURCES slurm_test.cpp slurm_cluster.cpp slurm_files_test.cpp
  LIBS gaitforge_ga ga_test_support
  LABELS slurm
  TIMEOUT 120)
add_dependencies(ga_slurm_tests ga_sphere_evaluator gaitforge-evolve gaitforge-slurm-worker)

# A task ended by Slurm's own time limit: slurmctld counts limits in minutes and checks them
# every 30 s (fixed in its source), so even with the limit brought forward by scontrol the two
# kills of the test (submission and resubmission) are two checks apart: about a minute, hence
# a program of its own with room for a loaded machine.
gaitforge_add_test(ga_slurm_time_limit_tests
  SOURCES slurm_time_limit_test.cpp slurm_cluster.cpp
  LIBS gaitforge_ga ga_test_support
  LABELS slurm
  TIMEOUT 300)
add_dependencies(ga_slurm_time_limit_tests ga_sphere_evaluator gaitforge-evolve gaitforge-slurm-worker)

if(GAITFORGE_BENCHMARKS)
  add_executable(ga_bench ga_bench.cpp)
  target_link_libraries(ga_bench PRIVATE gaitforge_ga ga_test_support benchmark::benchmark)
  target_compile_definitions(ga_bench PRIVATE
    GAITFORGE_SOURCE_DIR="${CMAKE_SOURCE_DIR}" GAITFORGE_BIN_DIR="${CMAKE_BINARY_DIR}/bin")
  add_dependencies(ga_bench gaitforge-trial)
endif()

# tools/bench-carry-over.py with gaitforge-server as the "other" server: ratio 1, and --min-ratio enforced.
if(TARGET gaitforge-server AND TARGET gaitforge-agent)
  add_test(NAME ga.BenchCarryOverMatchesItself
           COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/bench_carry_over_test.py ${CMAKE_SOURCE_DIR}
                   $<TARGET_FILE:gaitforge-trial> $<TARGET_FILE:gaitforge-agent> $<TARGET_FILE:gaitforge-server>)
  set_tests_properties(ga.BenchCarryOverMatchesItself PROPERTIES TIMEOUT 120)
endif()

# Its verdict per gait: a fall on the other server only fails the gait, whatever the speed ratio.
add_test(NAME ga.BenchCarryOverFallOnOtherOnly
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/bench_carry_over_verdict_test.py ${CMAKE_SOURCE_DIR})
