# Tests assert physics; see tests/README.md for where each expected value comes from.
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/multibody/CMakeLists.txt)
  add_subdirectory(multibody)
endif()
