include(${CMAKE_SOURCE_DIR}/cmake/GaitforgeTesting.cmake)

# tests/ mirrors the library folders; each subfolder registers its own programs.
foreach(dir nao protocol sim server agent ga view install fuzz)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
