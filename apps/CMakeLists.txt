# The srmesh program. srmesh.cxx (main) and every cmd_<name>.cxx (one subcommand each, registered
# through SRMESH_COMMAND) make the executable; every other .cxx here (CLI framework, mesh I/O,
# rendering, ...) goes into the static library srmesh_cli, which the tests link too.
file(GLOB SRMESH_APP_ALL CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.cxx")
set(SRMESH_APP_COMMANDS "${CMAKE_CURRENT_SOURCE_DIR}/srmesh.cxx")
set(SRMESH_CLI_SOURCES)
foreach(src IN LISTS SRMESH_APP_ALL)
  get_filename_component(name "${src}" NAME)
  if(name MATCHES "^cmd_.*\\.cxx$")
    list(APPEND SRMESH_APP_COMMANDS "${src}")
  elseif(NOT name STREQUAL "srmesh.cxx")
    list(APPEND SRMESH_CLI_SOURCES "${src}")
  endif()
endforeach()

add_library(srmesh_cli STATIC ${SRMESH_CLI_SOURCES})
target_include_directories(srmesh_cli PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(srmesh_cli PUBLIC srmesh_core SRMesh::Filters ${VTK_LIBRARIES})

add_executable(srmesh ${SRMESH_APP_COMMANDS})
target_link_libraries(srmesh PRIVATE srmesh_cli srmesh_core SRMesh::Filters ${VTK_LIBRARIES})
vtk_module_autoinit(TARGETS srmesh MODULES ${VTK_LIBRARIES})
