# The public API is in place; the implementation follows in sim/src.
add_library(gaitforge_sim INTERFACE)
target_include_directories(gaitforge_sim INTERFACE include)
target_link_libraries(gaitforge_sim INTERFACE gaitforge_nao PkgConfig::ODE Eigen3::Eigen)
