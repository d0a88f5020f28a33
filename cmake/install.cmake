# What `cmake --install` and `cpack -G DEB` put where: the programs in bin/, the data
# files in share/aquapool/ (cmake/data_files.cmake), aquapoold's systemd unit, the docs,
# and the client library with its headers and a CMake package (find_package(aquapool)
# gives aquapool::client). Nothing installed names the source tree: the programs find
# their data files from their own path (client/data_files.hpp).
include(CMakePackageConfigHelpers)

install(TARGETS aquapoold aquapool-agent aquapool-console aquapool-node aquapool-ctl aquapool-animator aquapool-tracker aquapool-relay
                aquapool-render aquapool-bench aquapool-compare-peer
        RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

# The client library is static, so the libraries it is made of are installed and
# exported with it, each under aquapool::.
set_target_properties(aquapool_client PROPERTIES EXPORT_NAME client)
set(AQUAPOOL_CLIENT_PARTS aquapool_client aquapool_pools aquapool_protocol aquapool_clock_sync aquapool_data_files
    aquapool_warnings)
if(TARGET aquapool_client_dds)
  list(APPEND AQUAPOOL_CLIENT_PARTS aquapool_client_dds aquapool_dds_types)
endif()
install(TARGETS ${AQUAPOOL_CLIENT_PARTS} EXPORT aquapoolTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
# Their debug information names the directory they were built in; --strip (and cpack)
# strip only programs, so the archives lose it here.
install(CODE "
  file(GLOB archives \"\$ENV{DESTDIR}\${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_LIBDIR}/libaquapool_*.a\")
  foreach(archive IN LISTS archives)
    execute_process(COMMAND ${CMAKE_STRIP} --strip-debug \${archive} COMMAND_ERROR_IS_FATAL ANY)
  endforeach()")
foreach(folder client protocol pools)
  install(DIRECTORY ${folder} DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/aquapool FILES_MATCHING PATTERN "*.hpp"
          PATTERN "ctl" EXCLUDE PATTERN "animator" EXCLUDE PATTERN "examples" EXCLUDE)
endforeach()
install(EXPORT aquapoolTargets NAMESPACE aquapool:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/aquapool)
configure_package_config_file(cmake/aquapoolConfig.cmake.in ${CMAKE_BINARY_DIR}/aquapoolConfig.cmake
                              INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/aquapool)
write_basic_package_version_file(${CMAKE_BINARY_DIR}/aquapoolConfigVersion.cmake VERSION ${PROJECT_VERSION}
                                 COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_BINARY_DIR}/aquapoolConfig.cmake ${CMAKE_BINARY_DIR}/aquapoolConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/aquapool)

# Written at install time, so that its paths are those of the prefix it is installed
# to (cpack installs to /usr, whatever the build was configured with).
install(CODE "
  set(AQUAPOOL_BINDIR \"\${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_BINDIR}\")
  set(AQUAPOOL_DOCDIR \"\${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_DOCDIR}\")
  foreach(unit aquapoold aquapool-agent)
    configure_file(${CMAKE_CURRENT_SOURCE_DIR}/deploy/systemd/\${unit}.service.in
                   \"\$ENV{DESTDIR}\${CMAKE_INSTALL_PREFIX}/lib/systemd/system/\${unit}.service\" @ONLY)
  endforeach()")

install(FILES README.md ARCHITECTURE.md DESTINATION ${CMAKE_INSTALL_DOCDIR})
install(DIRECTORY docs DESTINATION ${CMAKE_INSTALL_DOCDIR})

# cpack -G DEB: one package, its library dependencies found by dpkg-shlibdeps.
set(CPACK_PACKAGE_NAME aquapool)
set(CPACK_PACKAGE_VENDOR "aquapool")
set(CPACK_PACKAGE_CONTACT "aquapool developers <aquapool@localhost>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "keeps the render nodes of a multi-display room showing one world in one state")
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_STRIP_FILES ON)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION net)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
# The example scenes' meshes and panoramas, the windowed test display.
set(CPACK_DEBIAN_PACKAGE_RECOMMENDS "assimp-testmodels, blender-data, xvfb")
include(CPack)
