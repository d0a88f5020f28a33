# The installed tree: no path of the source tree, data found under the prefix, and a
# program outside the project built against find_package(aquapool).
add_test(NAME InstallTreeTest
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/install_tree_test.sh ${CMAKE_BINARY_DIR} ${AQUAPOOL_SOURCE_ROOT})
set_tests_properties(InstallTreeTest PROPERTIES LABELS "integration" TIMEOUT 600)

add_test(NAME PackageTest COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/package_test.sh ${CMAKE_BINARY_DIR})
set_tests_properties(PackageTest PROPERTIES LABELS "integration" TIMEOUT 600)
