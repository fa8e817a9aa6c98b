# gaitforge_ga: genomes, the paper's GA, the file loop and the processes it runs.
add_library(gaitforge_ga
  src/algorithm_factory.cpp
  src/checkpoint.cpp
  src/command_template.cpp
  src/config.cpp
  src/coordinator.cpp
  src/executor_factory.cpp
  src/family.cpp
  src/fitness_file.cpp
  src/journal.cpp
  src/kept_server.cpp
  src/local_executor.cpp
  src/number_text.cpp
  src/operators.cpp
  src/pagmo_algorithm.cpp
  src/paper_ga.cpp
  src/params_file.cpp
  src/process.cpp
  src/program_copies.cpp
  src/progress.cpp
  src/results.cpp
  src/rng.cpp
  src/run_folder.cpp
  src/slurm_executor.cpp
  src/slurm_manifest.cpp
  src/slurm_queue.cpp
  src/stop_signal.cpp
  src/trial_runner.cpp
  src/validation.cpp)
target_include_directories(gaitforge_ga PUBLIC include)
target_link_libraries(gaitforge_ga PUBLIC gaitforge_error tomlplusplus::tomlplusplus PRIVATE fmt::fmt Pagmo::pagmo)

add_executable(gaitforge-evolve app/evolve_main.cpp)
target_link_libraries(gaitforge-evolve PRIVATE gaitforge_ga gaitforge_paths CLI11::CLI11 fmt::fmt)
# --executor slurm runs this beside gaitforge-evolve on the cluster's nodes.
add_dependencies(gaitforge-evolve gaitforge-slurm-worker)

add_executable(gaitforge-slurm-worker app/slurm_worker_main.cpp)
target_link_libraries(gaitforge-slurm-worker PRIVATE gaitforge_ga CLI11::CLI11 fmt::fmt)

add_executable(gaitforge-trial app/trial_main.cpp)
target_link_libraries(gaitforge-trial PRIVATE gaitforge_ga gaitforge_paths CLI11::CLI11 fmt::fmt)

install(TARGETS gaitforge-evolve gaitforge-trial gaitforge-slurm-worker)
