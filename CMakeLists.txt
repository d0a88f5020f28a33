cmake_minimum_required(VERSION 3.25)
project(aquapool VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo)
endif()

option(AQUAPOOL_WERROR "Treat compiler warnings as errors" OFF)
set(AQUAPOOL_SANITIZER "" CACHE STRING "Sanitizers to build with, e.g. address,undefined")

include(GNUInstallDirs)
include(cmake/warnings.cmake)
include(cmake/dependencies.cmake)
include(cmake/data_files.cmake)

# Every folder's headers are included by folder name ("protocol/codec.hpp"), so a
# reader always sees which library a header belongs to.
set(AQUAPOOL_SOURCE_ROOT ${CMAKE_CURRENT_SOURCE_DIR})

add_subdirectory(protocol)
add_subdirectory(pools)
add_subdirectory(server)
add_subdirectory(client)
add_subdirectory(render)
add_subdirectory(room)
add_subdirectory(tracking)
add_subdirectory(node)
add_subdirectory(relay)
add_subdirectory(agent)
add_subdirectory(console)
add_subdirectory(bench)
include(cmake/install.cmake)

include(CTest)
if(BUILD_TESTING)
  add_subdirectory(tests)
endif()
