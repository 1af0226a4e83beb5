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
  elseif(NOT name STREQUAL "srmesh.cxx" AND NOT name MATCHES "^peers.*\\.cxx$")
    # (peers*.cxx: the library srmesh_peers below, compiled with SRMESH_HAVE_CGAL when found;
    # a second copy in srmesh_cli would shadow it with the CGAL-less build)
    list(APPEND SRMESH_CLI_SOURCES "${src}")
  endif()
endforeach()

add_library(srmesh_cli STATIC ${SRMESH_CLI_SOURCES})
target_include_directories(srmesh_cli PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(srmesh_cli PUBLIC srmesh_core SRMesh::Filters ${VTK_LIBRARIES})

add_executable(srmesh ${SRMESH_APP_COMMANDS})
target_link_libraries(srmesh PRIVATE srmesh_cli srmesh_core SRMesh::Filters ${VTK_LIBRARIES})
vtk_module_autoinit(TARGETS srmesh MODULES ${VTK_LIBRARIES})

# ---- BEGIN comparison peers (apps/peers*.cxx; issue 6) ---------------------------------------
# Self-contained: the peers (QEM, CGAL isotropic remeshing) become the static library
# srmesh_peers, linked into srmesh and into tests/peers_test. CGAL is optional: when
# find_package(CGAL) fails the cgal_isotropic row is reported absent (cgal_available() false).
get_target_property(_srmesh_sources srmesh SOURCES)
list(FILTER _srmesh_sources EXCLUDE REGEX "/peers[^/]*\\.cxx$")
set_property(TARGET srmesh PROPERTY SOURCES ${_srmesh_sources})
add_library(srmesh_peers STATIC
  "${CMAKE_CURRENT_SOURCE_DIR}/peers.cxx" "${CMAKE_CURRENT_SOURCE_DIR}/peers_cgal.cxx")
target_include_directories(srmesh_peers PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(srmesh_peers PUBLIC ${VTK_LIBRARIES} PRIVATE srmesh_core)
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
target_link_libraries(srmesh PRIVATE srmesh_peers)
# tests/ and bench/ are configured after apps/: link the peers test and benchmark once every
# directory is read.
cmake_language(DEFER DIRECTORY "${PROJECT_SOURCE_DIR}" CALL srmesh_link_peers)
function(srmesh_link_peers)
  foreach(_t IN ITEMS peers_test peers_bench)
    if(TARGET ${_t})
      target_link_libraries(${_t} PRIVATE srmesh_peers)
    endif()
  endforeach()
endfunction()
# ---- END comparison peers --------------------------------------------------------------------
