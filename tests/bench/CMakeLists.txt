# Tests of the benchmark runners' libraries (workload generator, clairvoyant optimum).
foreach(dir IN ITEMS workload optimum)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
