# The srmesh program. srmesh.cxx (main) and every cmd_<name>.cxx (one subcommand each, registered
# through SRMESH_COMMAND) make the executable; the comparison peers (peers*.cxx) make the static
# library srmesh_peers; every other .cxx here (CLI framework, mesh I/O, rendering, the remesh
# pipeline, ...) goes into the static library srmesh_cli, which the tests and benchmarks link too.
file(GLOB SRMESH_APP_ALL CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.cxx")
set(SRMESH_APP_COMMANDS "${CMAKE_CURRENT_SOURCE_DIR}/srmesh.cxx")
set(SRMESH_CLI_SOURCES)
set(SRMESH_PEER_SOURCES)
foreach(src IN LISTS SRMESH_APP_ALL)
  get_filename_component(name "${src}" NAME)
  if(name MATCHES "^cmd_.*\\.cxx$")
    list(APPEND SRMESH_APP_COMMANDS "${src}")
  elseif(name MATCHES "^peers.*\\.cxx$")
    list(APPEND SRMESH_PEER_SOURCES "${src}")
  elseif(NOT name STREQUAL "srmesh.cxx")
    list(APPEND SRMESH_CLI_SOURCES "${src}")
  endif()
endforeach()

# Comparison peers (QEM, CGAL isotropic remeshing; issue 6). CGAL is optional: when
# find_package(CGAL) fails the cgal_isotropic row is reported absent (cgal_available() false).
add_library(srmesh_peers STATIC ${SRMESH_PEER_SOURCES})
target_include_directories(srmesh_peers PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(srmesh_peers PUBLIC ${VTK_LIBRARIES} PRIVATE srmesh_core SRMesh::Filters)
# CGAL's config declares option(BUILD_TESTING ... OFF), which would switch the tests off on a
# fresh configure (include(CTest) runs later): declare CTest's default first.
if(NOT DEFINED BUILD_TESTING)
  set(BUILD_TESTING ON CACHE BOOL "Build the testing tree.")
endif()
find_package(CGAL QUIET)
if(CGAL_FOUND)
  message(STATUS "CGAL ${CGAL_VERSION} found: the cgal_isotropic peer is built")
  target_compile_definitions(srmesh_peers PRIVATE SRMESH_HAVE_CGAL)
  target_link_libraries(srmesh_peers PRIVATE CGAL::CGAL)
else()
  message(STATUS "CGAL not found: the cgal_isotropic peer is absent")
endif()

add_library(srmesh_cli STATIC ${SRMESH_CLI_SOURCES})
target_include_directories(srmesh_cli PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(srmesh_cli PUBLIC srmesh_peers srmesh_core SRMesh::Filters ${VTK_LIBRARIES})

add_executable(srmesh ${SRMESH_APP_COMMANDS})
target_link_libraries(srmesh PRIVATE srmesh_cli srmesh_core SRMesh::Filters ${VTK_LIBRARIES})
vtk_module_autoinit(TARGETS srmesh MODULES ${VTK_LIBRARIES})
set_target_properties(srmesh PROPERTIES INSTALL_RPATH "$ORIGIN/${SRMESH_BIN_TO_LIB}")
install(TARGETS srmesh RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}")
