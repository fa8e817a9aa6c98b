# gaitforge_error: the one error type every library returns (header only, std only).
add_library(gaitforge_error INTERFACE)
target_include_directories(gaitforge_error INTERFACE include)
