cmake_minimum_required(VERSION 3.25)
project(gaitforge VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo)
endif()

option(GAITFORGE_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(GAITFORGE_FUZZ "Build the libFuzzer targets (needs clang)" OFF)
option(GAITFORGE_BENCHMARKS "Build the Google Benchmark programs" ON)

set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

# Installed, the programs live in bin/ and their configs and scripts in share/gaitforge/; each
# program finds the latter from its own folder by this relative step (paths/), so any prefix works.
include(GNUInstallDirs)
file(RELATIVE_PATH GAITFORGE_DATA_DIR_FROM_BIN "/${CMAKE_INSTALL_BINDIR}" "/${CMAKE_INSTALL_DATADIR}/gaitforge")

# Recorded rcssserver3d byte streams and the paper live beside the repository.
set(GAITFORGE_SHARED_DIR "${CMAKE_SOURCE_DIR}/../shared" CACHE PATH "The shared reference folder (fixtures, spec, paper)")
set(GAITFORGE_FIXTURES_DIR "${GAITFORGE_SHARED_DIR}/fixtures/rcssserver3d-0.7.3")

add_compile_options(-Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion)
if(GAITFORGE_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
  # Under ASan, Eigen switches to its own aligned allocator; Debian's libpagmo was built with
  # plain malloc, and an Eigen vector allocated inside it and freed in our code must agree.
  # ASan's malloc is 16-byte aligned on x86-64, which is all Eigen asks for here.
  add_compile_definitions(EIGEN_MALLOC_ALREADY_ALIGNED=1)
endif()

find_package(Threads REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(Boost 1.74 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(tomlplusplus REQUIRED)
find_package(spdlog REQUIRED)
find_package(fmt REQUIRED)
find_package(Pagmo REQUIRED)
find_package(GTest REQUIRED)
if(GAITFORGE_BENCHMARKS)
  find_package(benchmark REQUIRED)
endif()
find_package(PkgConfig REQUIRED)
pkg_check_modules(ODE REQUIRED IMPORTED_TARGET ode)

enable_testing()

add_subdirectory(error)
add_subdirectory(paths)
add_subdirectory(nao)
add_subdirectory(protocol)
add_subdirectory(sim)
add_subdirectory(server)
add_subdirectory(agent)
add_subdirectory(ga)
add_subdirectory(view)
add_subdirectory(tests)

# The programs install from their folders; the files they read and the scripts over their output
# keep the checkout's layout under share/gaitforge (configs/..., tools/...).
install(DIRECTORY configs DESTINATION ${CMAKE_INSTALL_DATADIR}/gaitforge)
install(DIRECTORY tools/ DESTINATION ${CMAKE_INSTALL_DATADIR}/gaitforge/tools USE_SOURCE_PERMISSIONS
        FILES_MATCHING PATTERN "plot_*.py" PATTERN "compare_*.py" PATTERN "bench*" PATTERN "slurm-cluster.sh"
                       PATTERN "run_logs.py" PATTERN "multi_start_trial.py")
install(FILES README.md DESTINATION ${CMAKE_INSTALL_DOCDIR})
include(cmake/GaitforgePackage.cmake)
