# gaitforge_paths: the running program's folder and the installed share/gaitforge (std only).
add_library(gaitforge_paths src/installed_files.cpp)
target_include_directories(gaitforge_paths PUBLIC include)
target_compile_definitions(gaitforge_paths PRIVATE GAITFORGE_DATA_DIR_FROM_BIN="${GAITFORGE_DATA_DIR_FROM_BIN}")
