# Each folder's tests live in tests/<folder>/; labels let anyone run one group:
#   ctest -L unit | ctest -L integration | ctest -L gl
foreach(dir support protocol pools server client render room tracking node integration relay agent bench fuzz dds deploy console)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
