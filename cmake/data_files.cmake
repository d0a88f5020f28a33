# aquapool's data files: copied into the build tree's share/aquapool/ (binaries find
# them there from their own path, client/data_files.hpp) and installed to the same
# place under the prefix. The layout mirrors the source tree's.
set(AQUAPOOL_DATA_FILES
  deploy/aqua-room.json
  deploy/cyclonedds-lan.xml
  deploy/cyclonedds-loopback.xml
  deploy/dds-security/cyclonedds-secure.xml.in
  deploy/dds-security/governance.xml
  deploy/dds-security/make-identities.sh
)
file(GLOB AQUAPOOL_SCENE_FILES RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} CONFIGURE_DEPENDS scenes/*.json)
list(APPEND AQUAPOOL_DATA_FILES ${AQUAPOOL_SCENE_FILES})

foreach(file IN LISTS AQUAPOOL_DATA_FILES)
  configure_file(${file} ${CMAKE_BINARY_DIR}/share/aquapool/${file} COPYONLY)
  get_filename_component(dir ${file} DIRECTORY)
  if(file MATCHES "\\.sh$")
    install(PROGRAMS ${file} DESTINATION ${CMAKE_INSTALL_DATADIR}/aquapool/${dir})
  else()
    install(FILES ${file} DESTINATION ${CMAKE_INSTALL_DATADIR}/aquapool/${dir})
  endif()
endforeach()
