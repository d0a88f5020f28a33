# A lab's own program using aquapool's client library, built against an installed
# aquapool and nothing of its source or build tree (tests/deploy/install_tree_test.sh).
cmake_minimum_required(VERSION 3.25)
project(aquapool_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(aquapool 0.1 REQUIRED)
add_executable(aquapool-consumer consumer.cpp)
target_link_libraries(aquapool-consumer PRIVATE aquapool::client)
