add_library(gaitforge_nao
  src/bodies.cpp
  src/joints.cpp
)
target_include_directories(gaitforge_nao PUBLIC include)
